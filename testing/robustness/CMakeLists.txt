# Robustness of the filter and of isotet-mesh (issue: robustness): the bad-input corpus
# through the filter, the input left untouched, bit-identical results.
add_executable(TestFilterRobustness TestFilterRobustness.cxx)
target_link_libraries(TestFilterRobustness PRIVATE
  IsoTet::Filters
  IsoTet::Core
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersSources
  VTK::IOLegacy
  VTK::IOXML
  GTest::gtest_main)
target_compile_definitions(TestFilterRobustness PRIVATE
  ISOTET_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
gtest_discover_tests(TestFilterRobustness TEST_PREFIX "filters." DISCOVERY_TIMEOUT 120
  PROPERTIES LABELS filters)

# The same input, criteria and seed give a bit-identical file across two processes:
# refinement alone, and the defaults (Natural ODT, seeded sliver perturbation).
set(det_dir "${CMAKE_CURRENT_BINARY_DIR}/determinism")
file(MAKE_DIRECTORY "${det_dir}")
foreach(run 1 2)
  add_test(NAME cli.determinism.run${run}
    COMMAND isotet-mesh "${CMAKE_CURRENT_SOURCE_DIR}/../data/part.off" -o "${det_dir}/run${run}.vtu"
      --optimizer none --no-perturb --seed 5 --no-timings --quiet)
  set_tests_properties(cli.determinism.run${run} PROPERTIES LABELS cli FIXTURES_SETUP determinism)
  add_test(NAME cli.determinism.defaults_run${run}
    COMMAND isotet-mesh "${CMAKE_CURRENT_SOURCE_DIR}/../data/part.off"
      -o "${det_dir}/defaults-run${run}.vtu" --seed 5 --no-timings --quiet)
  set_tests_properties(cli.determinism.defaults_run${run} PROPERTIES
    LABELS cli FIXTURES_SETUP determinism_defaults)
endforeach()
add_test(NAME cli.determinism.identical_files
  COMMAND ${CMAKE_COMMAND} -E compare_files "${det_dir}/run1.vtu" "${det_dir}/run2.vtu")
set_tests_properties(cli.determinism.identical_files PROPERTIES LABELS cli FIXTURES_REQUIRED determinism)
add_test(NAME cli.determinism.defaults_identical_files
  COMMAND ${CMAKE_COMMAND} -E compare_files
    "${det_dir}/defaults-run1.vtu" "${det_dir}/defaults-run2.vtu")
set_tests_properties(cli.determinism.defaults_identical_files PROPERTIES
  LABELS cli FIXTURES_REQUIRED determinism_defaults)
