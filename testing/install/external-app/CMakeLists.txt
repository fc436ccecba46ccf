# A C++ application outside the IsoTet tree, built against an installed IsoTet:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<IsoTet install prefix>
cmake_minimum_required(VERSION 3.16)
project(IsoTetExternalApp LANGUAGES C CXX)

find_package(IsoTet REQUIRED)
# IsoTet's package finds ParaView, whose bundled VTK provides the other VTK modules.
if(NOT TARGET VTK::FiltersSources)
  message(FATAL_ERROR "find_package(IsoTet) did not bring the VTK targets")
endif()
if(NOT EXISTS "${IsoTet_PARAVIEW_PLUGIN}")
  message(FATAL_ERROR "IsoTet_PARAVIEW_PLUGIN '${IsoTet_PARAVIEW_PLUGIN}' does not exist")
endif()
message(STATUS "IsoTet ${IsoTet_VERSION}, plugin ${IsoTet_PARAVIEW_PLUGIN}")

add_executable(isotet-external-app main.cxx)
target_compile_features(isotet-external-app PRIVATE cxx_std_17)
target_link_libraries(isotet-external-app PRIVATE IsoTet::Filters VTK::FiltersSources)
vtk_module_autoinit(TARGETS isotet-external-app MODULES IsoTet::Filters VTK::FiltersSources)
