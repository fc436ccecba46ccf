# The benchmarks: measurement programs, not tests; CGAL Mesh_3 is linked here only as
# the peer, never by the product.
# - isotet-bench: IsoTet (refinement alone, with Lloyd or Natural ODT, the full pipeline)
#   against CGAL's make_mesh_3 (refinement alone, with ODT, with ODT, perturbation and
#   exudation) in one process, on the shared models.
# - isotet-cgal-mesh and isotet-quality: the peer as a program of its own, and the one
#   quality routine on mesh files, for compare.sh (IsoTet, CGAL, TetGen, Gmsh).
# - isotet-move-bench: one vertex move, IsoTet's relocateVertex against CGAL's
#   move_if_no_collision, on the same triangulation and moves.
#
# Inside the IsoTet build: -DISOTET_BUILD_BENCHMARKS=ON (testing/CMakeLists.txt adds this folder).
# Standalone:  cmake -S testing/bench -B build-bench -G Ninja && cmake --build build-bench
cmake_minimum_required(VERSION 3.16)
if(NOT TARGET IsoTet::Core)
  project(IsoTetBench LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  include(GNUInstallDirs)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../core ${CMAKE_CURRENT_BINARY_DIR}/core)
  get_filename_component(ISOTET_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../data" ABSOLUTE)
endif()

find_package(CGAL REQUIRED)
add_executable(isotet-bench isotet-bench.cpp)
target_link_libraries(isotet-bench PRIVATE IsoTet::Core CGAL::CGAL)
target_compile_definitions(isotet-bench PRIVATE ISOTET_DATA_DIR="${ISOTET_DATA_DIR}")

add_executable(isotet-cgal-mesh isotet-cgal-mesh.cpp)
target_link_libraries(isotet-cgal-mesh PRIVATE IsoTet::Core CGAL::CGAL)

add_executable(isotet-move-bench isotet-move-bench.cpp)
target_link_libraries(isotet-move-bench PRIVATE IsoTet::Core CGAL::CGAL)

# The quality routine and its readers, checked on tets whose figures are known.
find_package(GTest)
if(GTest_FOUND)
  add_executable(test_quality test_quality.cpp)
  target_link_libraries(test_quality PRIVATE IsoTet::Core CGAL::CGAL GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(test_quality TEST_PREFIX "bench." PROPERTIES LABELS bench)
endif()

# isotet-quality reads IsoTet's .vtu with VTK: in the full build only.
if(TARGET VTK::IOXML)
  add_executable(isotet-quality isotet-quality.cpp)
  target_link_libraries(isotet-quality PRIVATE IsoTet::Core CGAL::CGAL VTK::IOXML VTK::CommonDataModel)
  # The comparison command itself, on one small model at one size: every tool runs,
  # every figure comes out of the quality routine, the table is complete.
  if(NOT ISOTET_CORE_ONLY) # isotet-mesh is built
    add_test(NAME bench.compare_part
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh --no-build --build-dir ${CMAKE_BINARY_DIR}
        --out ${CMAKE_CURRENT_BINARY_DIR}/compare-ci --figures ${CMAKE_CURRENT_BINARY_DIR}/compare-ci/figures
        --size 0.08 --check ${ISOTET_DATA_DIR}/part.off)
    # Its figures render through X, like the GUI tests. Its pvbatch aborts under load were
    # the X server resetting between two connections (fixed by -noreset in render_figures.py),
    # not the GUI tests; the lock only keeps the X-heavy tests from competing for the 2 cores.
    set_tests_properties(bench.compare_part PROPERTIES LABELS bench TIMEOUT 900 RESOURCE_LOCK x_display)
  endif()
endif()
