# C++ tests of the vtkIsoTetMesher filter (GoogleTest) and of the isotet-mesh program.
add_executable(TestIsoTetMesher TestIsoTetMesher.cxx)
target_link_libraries(TestIsoTetMesher PRIVATE
  IsoTet::Filters
  IsoTet::Core
  IsoTetTestShapes
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::FiltersSources
  GTest::gtest_main)
# The filter's defaults are checked against the plugin's XML.
target_compile_definitions(TestIsoTetMesher PRIVATE
  ISOTET_XML_FILE="${PROJECT_SOURCE_DIR}/xml/IsoTetMesher.xml")
gtest_discover_tests(TestIsoTetMesher TEST_PREFIX "filters." DISCOVERY_TIMEOUT 120
  PROPERTIES LABELS filters)

# isotet-mesh: success on a shared model, clean failure ("error: ..." + non-zero exit) on
# bad input. RunCommand.cmake checks exit code and output together.
set(run_command "${CMAKE_CURRENT_SOURCE_DIR}/RunCommand.cmake")
function(isotet_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXIT;STDOUT;STDERR;FILE;NO_FILE" "ARGS")
  add_test(NAME "cli.${name}" COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=$<TARGET_FILE:isotet-mesh>;${arg_ARGS}"
    "-DEXPECT_EXIT=${arg_EXIT}"
    "-DEXPECT_STDOUT=${arg_STDOUT}"
    "-DEXPECT_STDERR=${arg_STDERR}"
    "-DEXPECT_FILE=${arg_FILE}"
    "-DEXPECT_NO_FILE=${arg_NO_FILE}"
    -P "${run_command}")
  set_tests_properties("cli.${name}" PROPERTIES LABELS cli)
endfunction()

set(cli_out "${CMAKE_CURRENT_BINARY_DIR}/cli")
set(part_off "${ISOTET_DATA_DIR}/part.off")
file(MAKE_DIRECTORY "${cli_out}")

isotet_cli_test(analyze_part
  ARGS "${part_off}" --analyze-only --features "${cli_out}/part-features.vtp"
  EXIT 0
  STDOUT "^surface: points 175, triangles 346, patches [1-9][0-9]*, creases [1-9][0-9]*, corners [0-9]+, darts [0-9]+, tips 0, cusps 0, components 1, cavities 0, subdomains 1$")
isotet_cli_test(analyze_vtp_written_by_analysis
  ARGS "${cli_out}/part-features.vtp" --analyze-only
  EXIT 0
  STDOUT "^surface: points 175, triangles 346, ")
set_tests_properties(cli.analyze_vtp_written_by_analysis PROPERTIES DEPENDS cli.analyze_part)
isotet_cli_test(mesh_part
  ARGS "${part_off}" -o "${cli_out}/part.vtu" --quiet --optimizer none --no-perturb
  EXIT 0
  STDOUT "mesh: vertices [1-9][0-9]*, tets [1-9][0-9]*, min dihedral [0-9.]+, max dihedral [0-9.]+, tets under 10 deg [0-9]+, under 15 deg [0-9]+, seconds [0-9.]+$")
# The shared bad-input corpus: every file must fail with its expected message. Exception:
# quads.off, whose polygons the filter triangulates (with a warning) instead.
set(bad_dir "${CMAKE_CURRENT_SOURCE_DIR}/../data/bad")
file(STRINGS "${bad_dir}/expected.txt" bad_cases REGEX "^[^#]")
foreach(bad_case IN LISTS bad_cases)
  string(REGEX MATCH "^([^\t]+)\t(.+)$" _ "${bad_case}")
  set(bad_file "${CMAKE_MATCH_1}")
  set(bad_text "${CMAKE_MATCH_2}")
  if(bad_file STREQUAL "quads.off")
    continue()
  endif()
  isotet_cli_test("bad.${bad_file}"
    ARGS "${bad_dir}/${bad_file}" --analyze-only
    EXIT 1 STDERR "error: .*${bad_text}")
endforeach()
# Without --repair, every error about a problem the repair fixes ends with the hint; with
# it, those files mesh (or, for an open sheet, fail with the repair's own message).
set(repair_hint "turn on Repair Input \\(isotet-mesh --repair\\) to let IsoTet fix this")
foreach(bad_file degenerate.off duplicated.off inconsistent.off missing_face.off open.off
    nonmanifold_edge.off self_intersecting.off zero_area.off)
  isotet_cli_test("hint.${bad_file}"
    ARGS "${bad_dir}/${bad_file}" --analyze-only
    EXIT 1 STDERR "^error: Invalid input surface: [^\n]*; ${repair_hint}$")
endforeach()
foreach(bad_file index_out_of_range.vtk nan.vtk sharp_edge_off_surface.vtk)
  isotet_cli_test("no_hint.${bad_file}"
    ARGS "${bad_dir}/${bad_file}" --analyze-only
    EXIT 1 STDERR "^error: Invalid input surface: [^\n]*[a-z0-9)]$")
endforeach()
# (Analysis only: the repaired octahedra are meshed badly, or not at all, by today's
# refinement, as is the plain octahedron: see the report of issue 12.)
foreach(bad_file degenerate.off duplicated.off inconsistent.off missing_face.off zero_area.off
    self_intersecting.off)
  isotet_cli_test("repair.${bad_file}"
    ARGS "${bad_dir}/${bad_file}" --repair --analyze-only --features "${cli_out}/repaired-${bad_file}.vtp"
    EXIT 0
    STDOUT "^surface: points [0-9]+, triangles [0-9]+, [^\n]*components 1, cavities 0, subdomains 1$"
    STDERR "^warning: Repair Input changed the surface"
    FILE "${cli_out}/repaired-${bad_file}.vtp")
endforeach()
isotet_cli_test(repair_then_mesh
  ARGS "${bad_dir}/self_intersecting.off" --repair -o "${cli_out}/repaired-self-intersecting.vtu"
    --quiet --optimizer none --no-perturb
  EXIT 0
  STDOUT "^surface: points [0-9]+, triangles [0-9]+, [^\n]*components 1, [^\n]*\n.*mesh: vertices [1-9]"
  FILE "${cli_out}/repaired-self-intersecting.vtu")
isotet_cli_test(repair_warning_lists_the_counts
  ARGS "${bad_dir}/missing_face.off" --repair --analyze-only
  EXIT 0
  STDERR "^warning: Repair Input changed the surface \\(7 triangles in, 8 out\\): holes filled 1, triangles added in holes 1 \\(merge tolerance [0-9.e-]+\\)$")
isotet_cli_test(repair_refuses_a_large_hole
  ARGS "${bad_dir}/missing_face.off" --repair --max-hole-edges 2 --analyze-only
  EXIT 1
  STDERR "error: Invalid input surface, which Repair Input cannot fix: open surface: the hole along edge \\([0-9]+, [0-9]+\\) has 3 boundary edges, more than the 2 that Max Hole Edges")
isotet_cli_test(repair_bad_tolerance
  ARGS "${part_off}" --repair --repair-tolerance -1 --analyze-only
  EXIT 1 STDERR "^error: --repair-tolerance expects a number in")
isotet_cli_test(quads_are_triangulated
  ARGS "${bad_dir}/quads.off" --analyze-only
  EXIT 0
  STDOUT "^surface: points 8, triangles 12, patches 6, creases 12, corners 8, "
  STDERR "warning: Triangulated 6 non-triangle polygon")
isotet_cli_test(missing_file
  ARGS "${cli_out}/does-not-exist.stl" -o "${cli_out}/x.vtu"
  EXIT 1 STDERR "^error: cannot read .*does-not-exist.stl")
isotet_cli_test(bad_option
  ARGS "${part_off}" --size big -o "${cli_out}/x.vtu"
  EXIT 1 STDERR "^error: --size expects a number, got 'big'")
isotet_cli_test(no_output
  ARGS "${part_off}"
  EXIT 1 STDERR "^error: no output file")
isotet_cli_test(help
  ARGS --help
  EXIT 0 STDOUT "^usage: isotet-mesh INPUT -o OUTPUT.vtu")
isotet_cli_test(help_lists_optimization_defaults
  ARGS --help
  EXIT 0
  STDOUT "--locking MIN MAX.*defaults: --optimizer nodt --opt-iterations [0-9]+ --final-opt-iterations [0-9]+.*--perturb --sliver-bound [0-9.]+.*--max-perturbation-rounds [0-9]+$")
# Each optimization and perturbation flag refuses values outside the filter's range
# ("." stands for the brackets of the range in the expected message).
function(isotet_cli_bad_flag flag flag_value expected)
  isotet_cli_test("bad_${flag}_${flag_value}"
    ARGS "${part_off}" -o "${cli_out}/x.vtu" "--${flag}" "${flag_value}"
    EXIT 1 STDERR "^error: --${flag} ${expected}, got '${flag_value}'$")
endfunction()
isotet_cli_bad_flag(opt-iterations 101 "expects an integer in .0, 100.")
isotet_cli_bad_flag(opt-iterations 1.5 "expects an integer in .0, 100.")
isotet_cli_bad_flag(final-opt-iterations -1 "expects an integer in .0, 1000.")
isotet_cli_bad_flag(sizing-gradation 0 "expects a number in .0.1, 10.")
isotet_cli_bad_flag(sliver-bound 61 "expects a number in .0, 60.")
isotet_cli_bad_flag(max-perturbation-rounds 1001 "expects an integer in .0, 1000.")
isotet_cli_test(bad_locking_order
  ARGS "${part_off}" -o "${cli_out}/x.vtu" --locking 95 45
  EXIT 1 STDERR "^error: --locking expects MIN MAX with 0 <= MIN < MAX <= 180 degrees, got '95 45'$")
isotet_cli_test(bad_locking_range
  ARGS "${part_off}" -o "${cli_out}/x.vtu" --locking 45 200
  EXIT 1 STDERR "^error: --locking expects MIN MAX with 0 <= MIN < MAX <= 180 degrees, got '45 200'$")
isotet_cli_test(bad_locking_one_value
  ARGS "${part_off}" -o "${cli_out}/x.vtu" --locking 45
  EXIT 1 STDERR "^error: --locking expects two values")
# Every flag accepted; with neither optimizer nor perturbation, the mesh: line ends the
# output.
isotet_cli_test(mesh_part_refinement_only_with_every_flag
  ARGS "${part_off}" -o "${cli_out}/part-flags.vtu" --quiet --optimizer none --no-perturb
    --opt-iterations 0 --final-opt-iterations 5 --locking 40 100 --sizing-gradation 2
    --sliver-bound 10 --max-perturbation-rounds 3
  EXIT 0
  STDOUT "mesh: vertices [1-9][0-9]*, tets [1-9][0-9]*, min dihedral [0-9.]+, max dihedral [0-9.]+, tets under 10 deg [0-9]+, under 15 deg [0-9]+, seconds [0-9.]+$")
# The defaults (Natural ODT, sliver perturbation): the mesh: line gains the slivers left,
# and one line each reports the optimization and the perturbation.
isotet_cli_test(mesh_part_defaults
  ARGS "${part_off}" -o "${cli_out}/part-defaults.vtu" --quiet
  EXIT 0
  STDOUT "mesh: vertices [1-9][0-9]*, tets [1-9][0-9]*, min dihedral [0-9.]+, max dihedral [0-9.]+, tets under 10 deg [0-9]+, under 15 deg [0-9]+, seconds [0-9.]+, slivers left [0-9]+.optimization: passes [1-9][0-9]*, moved [0-9]+, locked [0-9.]+, seconds [0-9.]+.perturbation: slivers [0-9]+, removed [0-9]+, left [0-9]+, seconds [0-9.]+$")

# The estimate: printed before meshing (with the analysis), alone with --estimate-only,
# which exits 0 and writes no mesh even when given -o; progress on stderr unless --quiet.
isotet_cli_test(estimate_only_writes_no_mesh
  ARGS "${part_off}" --estimate-only -o "${cli_out}/estimate-only.vtu"
  EXIT 0
  STDOUT "^surface: points 175, triangles 346, [^\n]*\nestimate: ~[1-9][0-9]* vertices, ~[1-9][0-9]* tets, ~[0-9.]+ s, ~[0-9.]+ MB[^\n]*$"
  NO_FILE "${cli_out}/estimate-only.vtu")
isotet_cli_test(mesh_prints_estimate_then_progress
  ARGS "${part_off}" -o "${cli_out}/part-progress.vtu" --optimizer none --no-perturb
  EXIT 0
  STDOUT "^surface: [^\n]*\nestimate: ~[1-9][0-9]* vertices, ~[1-9][0-9]* tets[^\n]*\nmesh: vertices "
  STDERR "progress: +[0-9]+% initialization.*progress: +[0-9]+% refinement, round [0-9]+.*progress: 100% ")
isotet_cli_test(over_limit_estimate_warns
  ARGS "${part_off}" -o "${cli_out}/part-limited.vtu" --optimizer none --no-perturb --max-vertices 300
  EXIT 0
  STDERR "^warning: the criteria call for ~[0-9]+ vertices [^\n]*MaxVertices 300[^\n]*would fit\nprogress: ")

add_test(NAME cli.sizing_field COMMAND ${CMAKE_COMMAND}
  "-DMESH=$<TARGET_FILE:isotet-mesh>"
  "-DINPUT=${ISOTET_DATA_DIR}/part.off"
  "-DFIELD=${CMAKE_CURRENT_SOURCE_DIR}/../data/sizing/uniform-0.05.vtk"
  "-DOUT=${cli_out}"
  -P "${CMAKE_CURRENT_SOURCE_DIR}/CompareSizing.cmake")
set_tests_properties(cli.sizing_field PROPERTIES LABELS cli)
isotet_cli_test(sizing_field_without_array
  ARGS "${part_off}" -o "${cli_out}/x.vtu"
    --sizing-field "${CMAKE_CURRENT_SOURCE_DIR}/../data/sizing/uniform-0.05.vtk"
  EXIT 1 STDERR "error: --sizing-field needs --sizing-array")
# Meshing fails, but the analysis is still reported and written.
isotet_cli_test(sizing_field_unknown_array
  ARGS "${part_off}" -o "${cli_out}/x.vtu" --optimizer none --no-perturb
    --sizing-field "${CMAKE_CURRENT_SOURCE_DIR}/../data/sizing/uniform-0.05.vtk" --sizing-array nope
    --features "${cli_out}/features-of-failed-run.vtp"
  EXIT 1
  STDOUT "^surface: points 175, triangles 346, "
  STDERR "error: Meshing failed: Sizing field has no point or cell array named 'nope'"
  FILE "${cli_out}/features-of-failed-run.vtp")
