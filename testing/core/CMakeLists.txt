# One GoogleTest executable per test_*.cpp file. Some reach into the core's internals
# (InternalMeshHarness.h), which are CGAL types.
find_package(CGAL REQUIRED)
file(GLOB ISOTET_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(test_source IN LISTS ISOTET_CORE_TESTS)
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE IsoTetTestShapes IsoTet::Core CGAL::CGAL GTest::gtest_main)
  target_compile_definitions(${test_name} PRIVATE
    ISOTET_DATA_DIR="${ISOTET_DATA_DIR}"
    ISOTET_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
  # The estimate's runs at 2% and 1% of the diagonal take minutes: not for the ASan stage,
  # which runs the "core" label.
  set(label core)
  if(test_name STREQUAL "test_size_estimate")
    set(label estimate)
  endif()
  gtest_discover_tests(${test_name} TEST_PREFIX "core." DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS ${label})
endforeach()
