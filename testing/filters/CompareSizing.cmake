# isotet-mesh with a uniform sizing field must mesh like the same constant --size, and
# unlike the (much coarser) constant the field overrides.
# Usage: cmake -DMESH=isotet-mesh -DINPUT=part.off -DFIELD=uniform-0.05.vtk -DOUT=dir -P CompareSizing.cmake
function(mesh_vertices result)
  execute_process(COMMAND "${MESH}" "${INPUT}" -o "${OUT}/sizing.vtu" --quiet
      --optimizer none --no-perturb ${ARGN}
    RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT exit_code EQUAL 0 OR NOT out MATCHES "mesh: vertices ([0-9]+),")
    message(FATAL_ERROR "isotet-mesh ${ARGN} failed (${exit_code}):\n${out}\n${err}")
  endif()
  set(${result} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()

mesh_vertices(constant --size 0.05)
mesh_vertices(coarse --size 0.5)
mesh_vertices(field --size 0.5 --sizing-field "${FIELD}" --sizing-array size)
message("vertices: constant 0.05: ${constant}, constant 0.5: ${coarse}, field 0.05: ${field}")
math(EXPR low "${constant} * 9 / 10")
math(EXPR high "${constant} * 11 / 10")
if(field LESS low OR field GREATER high)
  message(FATAL_ERROR "the sizing field does not mesh like the same constant")
endif()
if(NOT field GREATER coarse)
  message(FATAL_ERROR "the sizing field did not override the coarse constant")
endif()
