// Core results -> VTK data objects, with the arrays that tell a user what they got.
#ifndef IsoTetOutputConversion_h
#define IsoTetOutputConversion_h

#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceRepair.h"

class vtkPolyData;
class vtkUnstructuredGrid;

namespace isotet_vtk
{

/// Triangles with PatchId, one polyline per crease with CreaseId, one vertex cell per
/// feature vertex with FeatureKind (0 corner, 1 dart, 2 tip, 3 cusp); each array is -1 on
/// the other cell types. Field data: Points, Triangles, Patches, Creases, Corners, Darts,
/// Tips, Cusps, Components, Cavities, Subdomains (one value each).
void SurfaceFeaturesToPolyData(const isotet::InputComplex& complex, vtkPolyData* output);

/// What Repair Input changed, as field data (one value each): RepairVerticesMerged,
/// RepairDegenerateTrianglesRemoved, RepairDuplicateTrianglesRemoved,
/// RepairTrianglesReoriented, RepairVerticesSplit, RepairBordersStitched,
/// RepairHolesFilled, RepairHoleTrianglesAdded, RepairIntersectionsResolved,
/// RepairIntersectionsLeft, RepairSharpEdgesDropped, RepairFeatureVerticesDropped,
/// RepairTolerance.
void AddRepairReport(const isotet::RepairReport& report, vtkPolyData* output);

/// A repaired surface that failed the input checks, for the user to inspect: its
/// triangles with PatchId, CreaseId and FeatureKind all -1 (no analysis was made).
void RepairedSurfaceToPolyData(const isotet::SurfaceInput& surface, vtkPolyData* output);

/// The estimate of a run as field data: EstimatedVertices, EstimatedTets,
/// EstimatedSeconds, EstimatedMegabytes.
void AddEstimate(const isotet::SizeEstimate& estimate, vtkPolyData* output);

/// VTK_TETRA cells with SubdomainId, MinDihedralAngle, MaxDihedralAngle, RadiusEdgeRatio; points with
/// Dimension and FeatureIndex; the run statistics as field data.
void TetMeshToUnstructuredGrid(const isotet::TetMesh& mesh, vtkUnstructuredGrid* output);

/// The restricted boundary triangles with PatchId, on the mesh's points.
void BoundaryToPolyData(const isotet::TetMesh& mesh, vtkPolyData* output);

} // namespace isotet_vtk

#endif
