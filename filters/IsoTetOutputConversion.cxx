#include "IsoTetOutputConversion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkLongLongArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>

namespace isotet_vtk
{
namespace
{

vtkNew<vtkPoints> MakePoints(const std::vector<isotet::Vec3>& points)
{
  vtkNew<vtkPoints> result;
  result->SetDataTypeToDouble();
  result->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
    result->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  return result;
}

vtkNew<vtkIntArray> MakeIntArray(const char* name, vtkIdType size, int fill)
{
  vtkNew<vtkIntArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(size);
  array->FillValue(fill);
  return array;
}

vtkNew<vtkIntArray> MakeIntArray(const char* name, const std::vector<int>& values)
{
  auto array = MakeIntArray(name, static_cast<vtkIdType>(values.size()), 0);
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

void AddFieldValue(vtkFieldData* fields, const char* name, int value)
{
  auto array = MakeIntArray(name, 1, value);
  fields->AddArray(array);
}

void AddFieldValue(vtkFieldData* fields, const char* name, long long value)
{
  vtkNew<vtkLongLongArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->AddArray(array);
}

void AddFieldValue(vtkFieldData* fields, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->AddArray(array);
}

int FeatureKindCode(isotet::FeatureKind kind)
{
  switch (kind)
  {
    case isotet::FeatureKind::Corner:
      return 0;
    case isotet::FeatureKind::Dart:
      return 1;
    case isotet::FeatureKind::Tip:
      return 2;
    case isotet::FeatureKind::Cusp:
      return 3;
  }
  return -1;
}

void AddSurfaceCounts(const isotet::InputComplex& complex, vtkFieldData* fields)
{
  int counts[4] = { 0, 0, 0, 0 };
  for (const auto& feature : complex.featureVertices())
    ++counts[FeatureKindCode(feature.kind)];
  int cavities = 0;
  for (const auto& component : complex.components())
    cavities += component.boundsCavity ? 1 : 0;
  AddFieldValue(fields, "Points", static_cast<int>(complex.points().size()));
  AddFieldValue(fields, "Triangles", static_cast<int>(complex.triangles().size()));
  AddFieldValue(fields, "Patches", complex.patchCount());
  AddFieldValue(fields, "Creases", static_cast<int>(complex.creases().size()));
  AddFieldValue(fields, "Corners", counts[0]);
  AddFieldValue(fields, "Darts", counts[1]);
  AddFieldValue(fields, "Tips", counts[2]);
  AddFieldValue(fields, "Cusps", counts[3]);
  AddFieldValue(fields, "Components", static_cast<int>(complex.components().size()));
  AddFieldValue(fields, "Cavities", cavities);
  AddFieldValue(fields, "Subdomains", complex.subdomainCount());
}

void AddEstimateValues(const isotet::SizeEstimate& estimate, vtkFieldData* fields)
{
  AddFieldValue(fields, "EstimatedVertices", estimate.vertices);
  AddFieldValue(fields, "EstimatedTets", estimate.tets);
  AddFieldValue(fields, "EstimatedSeconds", estimate.seconds);
  AddFieldValue(fields, "EstimatedMegabytes", estimate.megabytes);
}

void AddRunStatistics(const isotet::MeshStatistics& stats, vtkFieldData* fields)
{
  AddEstimateValues(stats.estimate, fields);
  AddFieldValue(fields, "Rounds", stats.rounds);
  AddFieldValue(fields, "RelaxedRounds", stats.relaxedRounds);
  AddFieldValue(fields, "InitialVertices", stats.initialVertices);
  AddFieldValue(fields, "InsertedOnCreases", stats.insertedOnCreases);
  AddFieldValue(fields, "InsertedOnSurface", stats.insertedOnSurface);
  AddFieldValue(fields, "InsertedInVolume", stats.insertedInVolume);
  AddFieldValue(fields, "SecondsInitialization", stats.secondsInitialization);
  AddFieldValue(fields, "SecondsRefinement", stats.secondsRefinement);
  AddFieldValue(fields, "SecondsOptimization", stats.secondsOptimization);
  AddFieldValue(fields, "SecondsPerturbation", stats.secondsPerturbation);
  AddFieldValue(fields, "SecondsUpdate", stats.secondsUpdate);
  AddFieldValue(fields, "SecondsBadElements", stats.secondsBadElements);
  AddFieldValue(fields, "SecondsIndependentSet", stats.secondsIndependentSet);
  AddFieldValue(fields, "SecondsInsertion", stats.secondsInsertion);
  AddFieldValue(fields, "HitVertexLimit", stats.hitVertexLimit ? 1 : 0);
  AddFieldValue(fields, "HitRoundLimit", stats.hitRoundLimit ? 1 : 0);
  AddFieldValue(fields, "Aborted", stats.aborted ? 1 : 0);
  AddFieldValue(fields, "RemainingBadElements", stats.remainingBadElements);
  AddFieldValue(fields, "OptimizationPasses", stats.optimizationPasses);
  AddFieldValue(fields, "VerticesMoved", static_cast<long long>(stats.verticesMoved));
  AddFieldValue(fields, "LockedFraction", stats.lockedFraction);
  AddFieldValue(fields, "SliversFound", stats.slivers);
  AddFieldValue(fields, "SliversRemoved", stats.sliversRemoved);
  AddFieldValue(fields, "SliversLeft", stats.sliversLeft);
  AddFieldValue(fields, "PerturbationMoves", stats.perturbationMoves);
  AddFieldValue(fields, "DroppedTets", stats.droppedTets);
  AddFieldValue(fields, "BoundaryFacetsNotRestricted", stats.boundaryFacetsNotRestricted);
  AddFieldValue(fields, "RestrictedFacetsInside", stats.restrictedFacetsInside);
}

/// Fixed-size cells as one connectivity array, without per-cell insertion.
template <size_t N>
vtkNew<vtkCellArray> MakeCells(const std::vector<std::array<int, N>>& cells)
{
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(cells.size() + 1));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(N * cells.size()));
  for (size_t c = 0; c <= cells.size(); ++c)
    offsets->SetValue(static_cast<vtkIdType>(c), static_cast<vtkIdType>(N * c));
  for (size_t c = 0; c < cells.size(); ++c)
    for (size_t k = 0; k < N; ++k)
      connectivity->SetValue(static_cast<vtkIdType>(N * c + k), cells[c][k]);
  vtkNew<vtkCellArray> result;
  result->SetData(offsets, connectivity);
  return result;
}

} // namespace

void SurfaceFeaturesToPolyData(const isotet::InputComplex& complex, vtkPolyData* output)
{
  output->Initialize();
  output->SetPoints(MakePoints(complex.points()));

  const auto& features = complex.featureVertices();
  const auto& creases = complex.creases();
  const auto& triangles = complex.triangles();
  vtkNew<vtkCellArray> verts;
  for (const auto& feature : features)
  {
    const vtkIdType id = feature.vertex;
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkCellArray> lines;
  for (const auto& crease : creases)
  {
    lines->InsertNextCell(static_cast<int>(crease.vertices.size() + (crease.closed ? 1 : 0)));
    for (int v : crease.vertices)
      lines->InsertCellPoint(v);
    if (crease.closed)
      lines->InsertCellPoint(crease.vertices.front());
  }
  output->SetVerts(verts);
  output->SetLines(lines);
  output->SetPolys(MakeCells(triangles));

  // Cell order in vtkPolyData: verts, then lines, then polys.
  const vtkIdType numVerts = static_cast<vtkIdType>(features.size());
  const vtkIdType numLines = static_cast<vtkIdType>(creases.size());
  const vtkIdType numCells = numVerts + numLines + static_cast<vtkIdType>(triangles.size());
  auto featureKind = MakeIntArray("FeatureKind", numCells, -1);
  auto creaseId = MakeIntArray("CreaseId", numCells, -1);
  auto patchId = MakeIntArray("PatchId", numCells, -1);
  for (vtkIdType i = 0; i < numVerts; ++i)
    featureKind->SetValue(i, FeatureKindCode(features[i].kind));
  for (vtkIdType i = 0; i < numLines; ++i)
    creaseId->SetValue(numVerts + i, static_cast<int>(i));
  const auto& patches = complex.trianglePatches();
  for (size_t i = 0; i < patches.size(); ++i)
    patchId->SetValue(numVerts + numLines + static_cast<vtkIdType>(i), patches[i]);
  output->GetCellData()->AddArray(patchId);
  output->GetCellData()->AddArray(creaseId);
  output->GetCellData()->AddArray(featureKind);

  vtkNew<vtkFieldData> fields;
  AddSurfaceCounts(complex, fields);
  output->SetFieldData(fields);
}

void TetMeshToUnstructuredGrid(const isotet::TetMesh& mesh, vtkUnstructuredGrid* output)
{
  output->Initialize();
  output->SetPoints(MakePoints(mesh.points));
  output->SetCells(VTK_TETRA, MakeCells(mesh.tets));

  const vtkIdType numTets = static_cast<vtkIdType>(mesh.tets.size());
  vtkNew<vtkDoubleArray> minDihedral;
  minDihedral->SetName("MinDihedralAngle");
  minDihedral->SetNumberOfTuples(numTets);
  vtkNew<vtkDoubleArray> maxDihedral;
  maxDihedral->SetName("MaxDihedralAngle");
  maxDihedral->SetNumberOfTuples(numTets);
  vtkNew<vtkDoubleArray> radiusEdge;
  radiusEdge->SetName("RadiusEdgeRatio");
  radiusEdge->SetNumberOfTuples(numTets);
  for (vtkIdType t = 0; t < numTets; ++t)
  {
    const auto& tet = mesh.tets[t];
    const auto& a = mesh.points[tet[0]];
    const auto& b = mesh.points[tet[1]];
    const auto& c = mesh.points[tet[2]];
    const auto& d = mesh.points[tet[3]];
    const auto dihedrals = isotet::dihedralAngleRange(a, b, c, d);
    minDihedral->SetValue(t, dihedrals[0]);
    maxDihedral->SetValue(t, dihedrals[1]);
    radiusEdge->SetValue(t, isotet::radiusEdgeRatio(a, b, c, d));
  }
  output->GetCellData()->AddArray(MakeIntArray("SubdomainId", mesh.tetSubdomain));
  output->GetCellData()->AddArray(minDihedral);
  output->GetCellData()->AddArray(maxDihedral);
  output->GetCellData()->AddArray(radiusEdge);
  output->GetPointData()->AddArray(MakeIntArray("Dimension", mesh.pointDimension));
  output->GetPointData()->AddArray(MakeIntArray("FeatureIndex", mesh.pointFeatureIndex));

  vtkNew<vtkFieldData> fields;
  AddRunStatistics(mesh.stats, fields);
  output->SetFieldData(fields);
}

void AddEstimate(const isotet::SizeEstimate& estimate, vtkPolyData* output)
{
  AddEstimateValues(estimate, output->GetFieldData());
}

void AddRepairReport(const isotet::RepairReport& report, vtkPolyData* output)
{
  vtkFieldData* fields = output->GetFieldData();
  AddFieldValue(fields, "RepairVerticesMerged", report.verticesMerged);
  AddFieldValue(fields, "RepairDegenerateTrianglesRemoved", report.degenerateTrianglesRemoved);
  AddFieldValue(fields, "RepairDuplicateTrianglesRemoved", report.duplicateTrianglesRemoved);
  AddFieldValue(fields, "RepairTrianglesReoriented", report.trianglesReoriented);
  AddFieldValue(fields, "RepairVerticesSplit", report.verticesSplit);
  AddFieldValue(fields, "RepairBordersStitched", report.bordersStitched);
  AddFieldValue(fields, "RepairHolesFilled", report.holesFilled);
  AddFieldValue(fields, "RepairHoleTrianglesAdded", report.holeTrianglesAdded);
  AddFieldValue(fields, "RepairIntersectionsResolved", report.intersectionsResolved);
  AddFieldValue(fields, "RepairIntersectionsLeft", report.intersectionsLeft);
  AddFieldValue(fields, "RepairSharpEdgesDropped", report.sharpEdgesDropped);
  AddFieldValue(fields, "RepairFeatureVerticesDropped", report.featureVerticesDropped);
  AddFieldValue(fields, "RepairTolerance", report.toleranceUsed);
}

void RepairedSurfaceToPolyData(const isotet::SurfaceInput& surface, vtkPolyData* output)
{
  output->Initialize();
  output->SetPoints(MakePoints(surface.points));
  vtkNew<vtkCellArray> polys;
  for (const auto& face : surface.faces)
  {
    polys->InsertNextCell(static_cast<int>(face.size()));
    for (int v : face)
      polys->InsertCellPoint(v);
  }
  output->SetPolys(polys);
  const vtkIdType numCells = polys->GetNumberOfCells();
  output->GetCellData()->AddArray(MakeIntArray("PatchId", numCells, -1));
  output->GetCellData()->AddArray(MakeIntArray("CreaseId", numCells, -1));
  output->GetCellData()->AddArray(MakeIntArray("FeatureKind", numCells, -1));
}

void BoundaryToPolyData(const isotet::TetMesh& mesh, vtkPolyData* output)
{
  output->Initialize();
  output->SetPoints(MakePoints(mesh.points));
  output->SetPolys(MakeCells(mesh.boundaryTriangles));
  output->GetCellData()->AddArray(MakeIntArray("PatchId", mesh.boundaryPatch));
}

} // namespace isotet_vtk
