# The installed IsoTet package: install to a temporary prefix, build an external VTK
# application with find_package(IsoTet), run it.
add_test(NAME install.external_app
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/external-app-work"
    "-DAPP_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/external-app"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DPARAVIEW_DIR=${ParaView_DIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunInstallTest.cmake")
# The external build compiles one VTK translation unit; the install copies the libraries.
set_tests_properties(install.external_app PROPERTIES
  LABELS install
  TIMEOUT 600
  PASS_REGULAR_EXPRESSION "IsoTet install test passed")
