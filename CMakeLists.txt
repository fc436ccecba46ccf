cmake_minimum_required(VERSION 3.16)
# C is enabled because ParaView's FindHDF5 try-compiles C code.
project(IsoTet VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ISOTET_CORE_ONLY "Build only the core mesher library (needs CGAL and Eigen, not VTK)" OFF)
option(BUILD_TESTING "Build the tests" ON)
# The plugin's VTK module must be a shared library, or ParaView cannot load the plugin.
set(BUILD_SHARED_LIBS ON)

set(ISOTET_SANITIZE "" CACHE STRING "Sanitizers to instrument every target with, e.g. address,undefined")
if(ISOTET_SANITIZE)
  add_compile_options(-fsanitize=${ISOTET_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ISOTET_SANITIZE})
endif()
option(ISOTET_FUZZ "Build the libFuzzer target testing/fuzz (clang only; instruments every target)" OFF)
if(ISOTET_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# Programs land in build/bin so that README's commands can name them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(CTest)

add_subdirectory(core)

if(NOT ISOTET_CORE_ONLY)
  find_package(ParaView REQUIRED)
  include(cmake/IsoTetParaView.cmake)
endif()

if(BUILD_TESTING)
  add_subdirectory(testing)
endif()
