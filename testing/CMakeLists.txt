find_package(GTest REQUIRED)
include(GoogleTest)

# Every surface a test reads ships in testing/data (provenance in its README.md): a clone
# needs nothing beside it, and repo.self_contained keeps it so.
get_filename_component(ISOTET_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data" ABSOLUTE)
set(ISOTET_DATA_DIR "${ISOTET_DATA_DIR}" CACHE PATH "Folder with fandisk.off, elephant.off, part.off")

# Generated shapes (sphere, cube, cylinder, nested spheres) for fast tests.
add_library(IsoTetTestShapes STATIC shapes/TestShapes.cpp)
target_include_directories(IsoTetTestShapes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/shapes)
target_link_libraries(IsoTetTestShapes PUBLIC IsoTet::Core)
set_target_properties(IsoTetTestShapes PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(core)
# The refinement benchmark against CGAL's make_mesh_3 (a program that prints figures, not
# a test); off by default because the CGAL Mesh_3 translation unit is slow to compile.
option(ISOTET_BUILD_BENCHMARKS "Build isotet-bench (IsoTet against CGAL make_mesh_3)" OFF)
if(ISOTET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ISOTET_FUZZ)
  add_subdirectory(fuzz)
endif()
if(NOT ISOTET_CORE_ONLY)
  add_subdirectory(filters)
  add_subdirectory(robustness)
  add_subdirectory(python)
  add_subdirectory(install)
endif()

# A clone stands on its own: nothing may read the developers' folder beside the project.
add_test(NAME repo.self_contained
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/CheckSelfContained.cmake)
set_tests_properties(repo.self_contained PROPERTIES LABELS repo)
