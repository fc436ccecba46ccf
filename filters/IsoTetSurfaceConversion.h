// vtkPolyData -> isotet::SurfaceInput: what the core needs from a VTK surface.
#ifndef IsoTetSurfaceConversion_h
#define IsoTetSurfaceConversion_h

#include "isotet/InputComplex.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

class vtkDataArray;
class vtkPolyData;

namespace isotet_vtk
{

/// What the conversion changed or dropped, so the filter can warn about it.
struct SurfaceConversionReport
{
  vtkIdType triangulatedPolygons = 0; ///< polygons with more than three points
  vtkIdType triangulatedStrips = 0;
  vtkIdType skippedDegenerateCells = 0; ///< polygons with fewer than three distinct points
  vtkIdType ignoredVertexCells = 0;
  vtkIdType sharpEdgesFromLines = 0; ///< line segments taken as tagged sharp edges
  bool sharpEdgesDetected = false;   ///< no lines: sharp edges came from the feature angle
};

/// Converts the polygons, strips and lines of `surface`. Every input point is kept, in
/// order, so point indices in the core match the input's. `featureVertexFlags` (point
/// data, nonzero = tip or cusp) and `patchIds` (cell data) may be null.
isotet::SurfaceInput SurfaceInputFromPolyData(vtkPolyData* surface,
  vtkDataArray* featureVertexFlags, vtkDataArray* patchIds, double featureAngleDegrees,
  SurfaceConversionReport& report);

/// The inverse, for surfaces read by the core (OFF, ...): triangles as polygons, sharp
/// edges as lines, user feature vertices as the point array "FeatureVertex" (1 = tip or
/// cusp) and patch ids as the cell array "PatchId". Indices are copied unchecked: the
/// filter's validation reports bad ones.
vtkSmartPointer<vtkPolyData> PolyDataFromSurfaceInput(const isotet::SurfaceInput& surface);

} // namespace isotet_vtk

#endif
