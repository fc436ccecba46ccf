# The ParaView plugin IsoTet: the IsoTet::Filters module plus its server-manager XML and,
# in Qt builds of ParaView, the "IsoTet Quality" dock.
# paraview_add_plugin scans and builds the module (filters/vtk.module) itself.
# A static module cannot be loaded by ParaView with the plugin: force shared here, whatever
# the parent project chose.
set(BUILD_SHARED_LIBS ON)

set(isotet_ui_interfaces)
set(isotet_ui_sources)
if(PARAVIEW_USE_QT)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_dock_window(
    CLASS_NAME pqIsoTetQualityDock
    DOCK_AREA Right
    INTERFACES isotet_dock_interfaces
    SOURCES isotet_dock_sources)
  list(APPEND isotet_ui_interfaces ${isotet_dock_interfaces})
  list(APPEND isotet_ui_sources ${isotet_dock_sources}
    pqIsoTetQualityDock.cxx
    pqIsoTetQualityDock.h)
endif()

paraview_add_plugin(IsoTet
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES IsoTet::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/filters/vtk.module"
  SERVER_MANAGER_XML "${PROJECT_SOURCE_DIR}/xml/IsoTetMesher.xml"
  UI_INTERFACES ${isotet_ui_interfaces}
  SOURCES ${isotet_ui_sources})

if(PARAVIEW_USE_QT)
  target_link_libraries(IsoTet PRIVATE ParaView::pqApplicationComponents ParaView::RemotingViews)
endif()
