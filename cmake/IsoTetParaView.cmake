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

# Installed, the plugin and libIsoTetFilters.so live in lib/<subdirectory>/IsoTet and find
# each other through $ORIGIN (added by paraview_add_plugin); this finds libIsoTetCore.so in lib/.
file(RELATIVE_PATH isotet_plugin_to_lib
  "/${CMAKE_INSTALL_LIBDIR}/${ISOTET_PLUGIN_SUBDIRECTORY}/IsoTet" "/${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/${isotet_plugin_to_lib}")

# INSTALL_EXPORT: the plugin goes into the export set IsoTetPlugins and its module
# IsoTet::Filters into the set IsoTet (named after the plugin), both written with their
# module properties and find_package calls to ISOTET_INSTALL_CMAKEDIR, where
# IsoTetConfig.cmake includes them. Module headers go to include/IsoTet_paraview_plugins.
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${ISOTET_PLUGIN_SUBDIRECTORY}"
  PLUGINS_FILE_NAME "isotet.paraview.plugins.xml"
  TARGET IsoTet::paraview_plugins
  INSTALL_EXPORT IsoTetPlugins
  CMAKE_DESTINATION "${ISOTET_INSTALL_CMAKEDIR}"
  PLUGINS ${isotet_plugins})

set(ISOTET_PLUGIN_FILE
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${ISOTET_PLUGIN_SUBDIRECTORY}/IsoTet/IsoTet${CMAKE_SHARED_MODULE_SUFFIX}"
  CACHE INTERNAL "The built ParaView plugin, for tests and users")
message(STATUS "IsoTet ParaView plugin: ${ISOTET_PLUGIN_FILE}")
set(ISOTET_PLUGIN_INSTALL_FILE
  "${CMAKE_INSTALL_LIBDIR}/${ISOTET_PLUGIN_SUBDIRECTORY}/IsoTet/IsoTet${CMAKE_SHARED_MODULE_SUFFIX}")

add_subdirectory("${CMAKE_CURRENT_LIST_DIR}/../apps" "${CMAKE_BINARY_DIR}/apps")
