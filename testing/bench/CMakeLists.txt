# isotet-bench: IsoTet (refinement alone, with Lloyd or Natural ODT, the full pipeline)
# against CGAL's make_mesh_3 (refinement alone, with ODT, with ODT, perturbation and
# exudation) on the shared models. A measurement program, not a test; CGAL Mesh_3 is
# linked here only as the peer, never by the product.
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
