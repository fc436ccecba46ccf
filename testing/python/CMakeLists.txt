# pvpython tests of the IsoTet plugin. Python exceptions give a non-zero exit; VTK/ParaView
# error messages fail the test too.
find_program(ISOTET_PVPYTHON NAMES pvpython pvpython3.11 HINTS "${ParaView_PREFIX_PATH}/bin"
  DOC "pvpython used by the plugin tests")
if(NOT ISOTET_PVPYTHON)
  message(WARNING "pvpython not found: the pvpython tests are not added")
  return()
endif()

set(fail_on_errors "ERROR:|ERR\\||Traceback")

add_test(NAME python.plugin
  COMMAND "${ISOTET_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestIsoTetPlugin.py" "${ISOTET_PLUGIN_FILE}")
set_tests_properties(python.plugin PROPERTIES
  LABELS python
  FAIL_REGULAR_EXPRESSION "${fail_on_errors}")

# Reads back what isotet-mesh wrote in the cli.mesh_part test.
add_test(NAME python.read_cli_mesh
  COMMAND "${ISOTET_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestReadMeshFile.py"
    "${CMAKE_BINARY_DIR}/testing/filters/cli/part.vtu")
set_tests_properties(python.read_cli_mesh PROPERTIES
  LABELS python
  DEPENDS cli.mesh_part
  FAIL_REGULAR_EXPRESSION "${fail_on_errors}")

# The same filter under MPI: pieces are gathered on rank 0 (DESIGN: no parallel Delaunay).
find_program(ISOTET_PVBATCH NAMES pvbatch HINTS "${ParaView_PREFIX_PATH}/bin"
  DOC "pvbatch used by the MPI test")
if(ISOTET_PVBATCH AND MPIEXEC_EXECUTABLE)
  # Open MPI refuses root and more ranks than cores without these; set to "" elsewhere.
  set(ISOTET_MPIEXEC_PREFLAGS "--allow-run-as-root;--oversubscribe" CACHE STRING
    "mpiexec flags placed before -n for the MPI test")
  set(parallel_reference "${CMAKE_CURRENT_BINARY_DIR}/parallel-serial-counts.txt")
  add_test(NAME python.parallel_serial_reference
    COMMAND "${ISOTET_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestIsoTetParallel.py" "${ISOTET_PLUGIN_FILE}"
      --write-reference "${parallel_reference}")
  set_tests_properties(python.parallel_serial_reference PROPERTIES
    LABELS "python;mpi"
    FIXTURES_SETUP parallel_reference
    FAIL_REGULAR_EXPRESSION "${fail_on_errors}")
  add_test(NAME python.parallel_gather
    COMMAND "${MPIEXEC_EXECUTABLE}" ${ISOTET_MPIEXEC_PREFLAGS} ${MPIEXEC_NUMPROC_FLAG} 3
      "${ISOTET_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestIsoTetParallel.py" "${ISOTET_PLUGIN_FILE}"
      --expect-reference "${parallel_reference}")
  set_tests_properties(python.parallel_gather PROPERTIES
    LABELS "python;mpi"
    FIXTURES_REQUIRED parallel_reference
    FAIL_REGULAR_EXPRESSION "${fail_on_errors}")
endif()

# The user example: example_mesh_surface.py on an STL sphere; the .vtu it writes must read
# back with the counts it printed.
add_test(NAME python.example_mesh_surface
  COMMAND "${ISOTET_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestExampleMeshSurface.py"
    "${ISOTET_PVPYTHON}" "${ISOTET_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/example_mesh_surface")
set_tests_properties(python.example_mesh_surface PROPERTIES
  LABELS python
  TIMEOUT 300
  PASS_REGULAR_EXPRESSION "IsoTet example: .* reads back with [1-9][0-9]* tets"
  FAIL_REGULAR_EXPRESSION "${fail_on_errors}")

# Client-server: pvserver on loopback at a free port, the plugin loaded on the server from
# a pvpython client, the mesh fetched back. The driver always kills the server.
find_program(ISOTET_PVSERVER NAMES pvserver HINTS "${ParaView_PREFIX_PATH}/bin"
  DOC "pvserver used by the client-server test")
if(ISOTET_PVSERVER)
  add_test(NAME python.client_server
    COMMAND "${ISOTET_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestIsoTetClientServer.py"
      "${ISOTET_PVSERVER}" "${ISOTET_PVPYTHON}" "${ISOTET_PLUGIN_FILE}")
  set_tests_properties(python.client_server PROPERTIES
    LABELS "python;client-server"
    TIMEOUT 300
    PASS_REGULAR_EXPRESSION "IsoTet client-server test passed"
    FAIL_REGULAR_EXPRESSION "${fail_on_errors}")
endif()

# The GUI: panel built from the XML, meshing and rendering, under a virtual X server.
find_program(ISOTET_PARAVIEW NAMES paraview HINTS "${ParaView_PREFIX_PATH}/bin"
  DOC "paraview GUI used by the GUI test")
find_program(ISOTET_XVFB_RUN NAMES xvfb-run DOC "xvfb-run (Debian package xvfb) for the GUI test")
if(ISOTET_PARAVIEW AND ISOTET_XVFB_RUN)
  add_test(NAME python.gui
    COMMAND "${ISOTET_XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
      "${ISOTET_PARAVIEW}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/TestIsoTetGui.py" --exit)
  set_tests_properties(python.gui PROPERTIES
    LABELS "python;gui"
    RESOURCE_LOCK x_display
    ENVIRONMENT "ISOTET_PLUGIN=${ISOTET_PLUGIN_FILE};ISOTET_SCREENSHOT=${CMAKE_CURRENT_BINARY_DIR}/isotet-gui.png"
    PASS_REGULAR_EXPRESSION "IsoTet GUI: [1-9][0-9]* tets rendered"
    FAIL_REGULAR_EXPRESSION "${fail_on_errors}")
  # The same session with the "IsoTet Quality" dock tracing what it shows: its histogram
  # (fetched from ParaView's histogram filter) must bin every tet.
  add_test(NAME python.gui_quality_dock
    COMMAND "${ISOTET_XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
      "${ISOTET_PARAVIEW}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/TestIsoTetGui.py" --exit)
  set_tests_properties(python.gui_quality_dock PROPERTIES
    LABELS "python;gui"
    RESOURCE_LOCK x_display
    TIMEOUT 300
    ENVIRONMENT "ISOTET_PLUGIN=${ISOTET_PLUGIN_FILE};ISOTET_SCREENSHOT=${CMAKE_CURRENT_BINARY_DIR}/isotet-gui-dock.png;ISOTET_QUALITY_DOCK_TRACE=1"
    PASS_REGULAR_EXPRESSION "IsoTet Quality dock: all [1-9][0-9]* tets binned, [1-9][0-9]* statistics"
    FAIL_REGULAR_EXPRESSION "${fail_on_errors};IsoTet Quality dock: only")
endif()
