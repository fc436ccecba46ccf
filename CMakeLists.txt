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

# Where the CMake package (IsoTetConfig.cmake and the exported targets) is installed.
set(ISOTET_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/IsoTet")

if(NOT ISOTET_CORE_ONLY)
  find_package(ParaView REQUIRED)
  include(cmake/IsoTetParaView.cmake)
endif()

# CMake package for C++ users: find_package(IsoTet) gives IsoTet::Core and, unless built
# with ISOTET_CORE_ONLY, IsoTet::Filters with the VTK modules it needs.
install(EXPORT IsoTetTargets
  NAMESPACE IsoTet::
  FILE IsoTetCore-targets.cmake
  DESTINATION "${ISOTET_INSTALL_CMAKEDIR}")
# The build tree's export of IsoTet::Filters refers to the core: export it there too.
export(EXPORT IsoTetTargets
  NAMESPACE IsoTet::
  FILE "${CMAKE_BINARY_DIR}/${ISOTET_INSTALL_CMAKEDIR}/IsoTetCore-targets.cmake")
if(ISOTET_CORE_ONLY)
  set(ISOTET_PACKAGE_WITH_VTK OFF)
else()
  set(ISOTET_PACKAGE_WITH_VTK ON)
endif()
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/IsoTetConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/IsoTetConfig.cmake"
  INSTALL_DESTINATION "${ISOTET_INSTALL_CMAKEDIR}"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/IsoTetConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/IsoTetConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/IsoTetConfigVersion.cmake"
  DESTINATION "${ISOTET_INSTALL_CMAKEDIR}")

if(BUILD_TESTING)
  add_subdirectory(testing)
endif()
