# The VTK/ParaView half of IsoTet: the IsoTet::Filters module, the IsoTet plugin and the
# isotet-mesh program. Included from the top-level CMakeLists.txt after find_package(ParaView).

# Build-tree plugin layout: ${CMAKE_BINARY_DIR}/lib/paraview-5.11/plugins/IsoTet/IsoTet.so,
# with libIsoTetFilters.so beside it.
set(ISOTET_PLUGIN_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_LIST_DIR}/../plugin/paraview.plugin"
  PROVIDES_PLUGINS isotet_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${ISOTET_PLUGIN_SUBDIRECTORY}"
  PLUGINS_FILE_NAME "isotet.paraview.plugins.xml"
  PLUGINS ${isotet_plugins})

set(ISOTET_PLUGIN_FILE
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${ISOTET_PLUGIN_SUBDIRECTORY}/IsoTet/IsoTet${CMAKE_SHARED_MODULE_SUFFIX}"
  CACHE INTERNAL "The built ParaView plugin, for tests and users")
message(STATUS "IsoTet ParaView plugin: ${ISOTET_PLUGIN_FILE}")

add_subdirectory("${CMAKE_CURRENT_LIST_DIR}/../apps" "${CMAKE_BINARY_DIR}/apps")
