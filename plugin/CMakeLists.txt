# The ParaView plugin IsoTet: the IsoTet::Filters module plus its server-manager XML.
# paraview_add_plugin scans and builds the module (filters/vtk.module) itself.
# A static module cannot be loaded by ParaView with the plugin: force shared here, whatever
# the parent project chose.
set(BUILD_SHARED_LIBS ON)
paraview_add_plugin(IsoTet
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES IsoTet::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/filters/vtk.module"
  SERVER_MANAGER_XML "${PROJECT_SOURCE_DIR}/xml/IsoTetMesher.xml")
