# The VTK module IsoTet::Filters: vtkIsoTetMesher and the VTK <-> core conversions.
# Built through paraview_add_plugin (plugin/CMakeLists.txt), which scans vtk.module.
set(classes
  vtkIsoTetMesher)

# Plain C++ helpers, not vtkObjects: kept out of client-server wrapping.
set(private_sources
  IsoTetSurfaceConversion.cxx
  IsoTetOutputConversion.cxx
  IsoTetFieldProbe.cxx
  IsoTetGather.cxx)
set(private_headers
  IsoTetSurfaceConversion.h
  IsoTetOutputConversion.h
  IsoTetFieldProbe.h
  IsoTetGather.h)

vtk_module_add_module(IsoTet::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(IsoTet::Filters PRIVATE IsoTet::Core)
vtk_module_compile_options(IsoTet::Filters PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
