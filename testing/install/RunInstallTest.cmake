# Installs the IsoTet build to a fresh prefix, builds external-app/ against the installed
# package, runs it, and checks that the installed binaries resolve IsoTet's libraries
# inside the prefix (install RPATHs), never in the build tree.
#
# cmake -DBUILD_DIR=... -DWORK_DIR=... -DAPP_SOURCE_DIR=... -DGENERATOR=... [-DCXX_COMPILER=...]
#       -DPARAVIEW_DIR=... -P RunInstallTest.cmake
foreach(var BUILD_DIR WORK_DIR APP_SOURCE_DIR GENERATOR PARAVIEW_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is not set")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  message("${out}")
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${result}): ${command}")
  endif()
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(app_build "${WORK_DIR}/app-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

set(compiler_args)
if(CXX_COMPILER)
  list(APPEND compiler_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run("${CMAKE_COMMAND}" -S "${APP_SOURCE_DIR}" -B "${app_build}" -G "${GENERATOR}"
  "-DCMAKE_PREFIX_PATH=${prefix}" "-DParaView_DIR=${PARAVIEW_DIR}" ${compiler_args})
run("${CMAKE_COMMAND}" --build "${app_build}")

# A clean environment: the libraries must come from RPATHs alone.
set(app "${app_build}/isotet-external-app")
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH "${app}"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT result EQUAL 0 OR NOT out MATCHES "isotet-external-app: [1-9][0-9]* tets")
  message(FATAL_ERROR "the external application failed (${result})")
endif()

# Where each installed binary finds libIsoTetCore and libIsoTetFilters.
file(GLOB_RECURSE plugin "${prefix}/*/IsoTet.so")
foreach(binary "${app}" "${prefix}/bin/isotet-mesh" ${plugin})
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH ldd "${binary}"
    OUTPUT_VARIABLE libraries RESULT_VARIABLE result)
  if(NOT result EQUAL 0 OR libraries MATCHES "not found")
    message(FATAL_ERROR "unresolved libraries for ${binary}:\n${libraries}")
  endif()
  foreach(library IsoTetCore IsoTetFilters)
    if(NOT libraries MATCHES "lib${library}\\.so => ${prefix}/")
      message(FATAL_ERROR "${binary} does not load lib${library}.so from ${prefix}:\n${libraries}")
    endif()
  endforeach()
endforeach()
run("${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH "${prefix}/bin/isotet-mesh" --help)
message("IsoTet install test passed")
