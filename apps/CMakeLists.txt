# isotet-mesh: the command-line mesher, built on the IsoTet::Filters VTK module.
add_executable(isotet-mesh isotet-mesh.cxx)
target_link_libraries(isotet-mesh PRIVATE
  IsoTet::Filters
  IsoTet::Core
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML)
# Installed, it finds the core in lib/ and the filter module beside the plugin.
file(RELATIVE_PATH isotet_bin_to_lib "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(isotet-mesh PROPERTIES INSTALL_RPATH
  "$ORIGIN/${isotet_bin_to_lib};$ORIGIN/${isotet_bin_to_lib}/${ISOTET_PLUGIN_SUBDIRECTORY}/IsoTet")
target_compile_options(isotet-mesh PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
install(TARGETS isotet-mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
