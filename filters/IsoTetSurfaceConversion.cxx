#include "IsoTetSurfaceConversion.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPointData.h"
#include "vtkIntArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSmartPointer.h"

#include <cmath>

namespace isotet_vtk
{
namespace
{

/// Appends the triangles of one polygon. Ear clipping (vtkPolygon::Triangulate, as
/// vtkTriangleFilter does) handles non-convex polygons; a fan is the fallback.
void TriangulatePolygon(vtkPolyData* surface, vtkIdType npts, const vtkIdType* pts,
  std::vector<std::vector<int>>& faces, std::vector<int>& facePatch, int patch)
{
  vtkNew<vtkPolygon> polygon;
  polygon->Initialize(static_cast<int>(npts), pts, surface->GetPoints());
  vtkNew<vtkIdList> local;
  if (polygon->Triangulate(local) && local->GetNumberOfIds() == 3 * (npts - 2))
  {
    for (vtkIdType i = 0; i < local->GetNumberOfIds(); i += 3)
    {
      faces.push_back({ static_cast<int>(pts[local->GetId(i)]),
        static_cast<int>(pts[local->GetId(i + 1)]), static_cast<int>(pts[local->GetId(i + 2)]) });
      facePatch.push_back(patch);
    }
    return;
  }
  for (vtkIdType i = 1; i + 1 < npts; ++i)
  {
    faces.push_back(
      { static_cast<int>(pts[0]), static_cast<int>(pts[i]), static_cast<int>(pts[i + 1]) });
    facePatch.push_back(patch);
  }
}

/// Strip triangle i alternates orientation; flipping odd ones keeps them consistent.
void TriangulateStrip(vtkIdType npts, const vtkIdType* pts,
  std::vector<std::vector<int>>& faces, std::vector<int>& facePatch, int patch)
{
  for (vtkIdType i = 0; i + 2 < npts; ++i)
  {
    int a = static_cast<int>(pts[i]), b = static_cast<int>(pts[i + 1]);
    const int c = static_cast<int>(pts[i + 2]);
    if (i % 2 == 1)
      std::swap(a, b);
    if (a == b || b == c || a == c)
      continue; // strips use repeated points as joints
    faces.push_back({ a, b, c });
    facePatch.push_back(patch);
  }
}

int PatchOf(vtkDataArray* patchIds, vtkIdType cellId)
{
  return patchIds ? static_cast<int>(patchIds->GetComponent(cellId, 0)) : 0;
}

} // namespace

isotet::SurfaceInput SurfaceInputFromPolyData(vtkPolyData* surface,
  vtkDataArray* featureVertexFlags, vtkDataArray* patchIds, double featureAngleDegrees,
  SurfaceConversionReport& report)
{
  report = SurfaceConversionReport();
  isotet::SurfaceInput input;
  const vtkIdType numPoints = surface->GetNumberOfPoints();
  input.points.reserve(numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    input.points.push_back({ p[0], p[1], p[2] });
  }

  // Cell data is ordered verts, lines, polys, strips: patch ids are looked up by that id.
  report.ignoredVertexCells = surface->GetNumberOfVerts();
  const vtkIdType firstPoly = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
  const vtkIdType firstStrip = firstPoly + surface->GetNumberOfPolys();

  std::vector<int> facePatch;
  vtkIdType npts;
  const vtkIdType* pts;
  auto polys = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(npts, pts);
    const int patch = PatchOf(patchIds, firstPoly + polys->GetCurrentCellId());
    if (npts < 3)
    {
      ++report.skippedDegenerateCells;
    }
    else if (npts == 3)
    {
      input.faces.push_back(
        { static_cast<int>(pts[0]), static_cast<int>(pts[1]), static_cast<int>(pts[2]) });
      facePatch.push_back(patch);
    }
    else
    {
      TriangulatePolygon(surface, npts, pts, input.faces, facePatch, patch);
      ++report.triangulatedPolygons;
    }
  }
  auto strips = vtk::TakeSmartPointer(surface->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    strips->GetCurrentCell(npts, pts);
    TriangulateStrip(
      npts, pts, input.faces, facePatch, PatchOf(patchIds, firstStrip + strips->GetCurrentCellId()));
    ++report.triangulatedStrips;
  }
  if (patchIds)
    input.patchIds = std::move(facePatch);

  auto lines = vtk::TakeSmartPointer(surface->GetLines()->NewIterator());
  for (lines->GoToFirstCell(); !lines->IsDoneWithTraversal(); lines->GoToNextCell())
  {
    lines->GetCurrentCell(npts, pts);
    for (vtkIdType i = 0; i + 1 < npts; ++i)
    {
      if (pts[i] == pts[i + 1])
        continue;
      input.sharpEdges.push_back({ static_cast<int>(pts[i]), static_cast<int>(pts[i + 1]) });
      ++report.sharpEdgesFromLines;
    }
  }
  if (surface->GetNumberOfLines() == 0)
  {
    input.sharpEdges = isotet::detectSharpEdges(input.points, input.faces, featureAngleDegrees);
    report.sharpEdgesDetected = true;
  }

  if (featureVertexFlags)
  {
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      if (featureVertexFlags->GetComponent(i, 0) != 0)
        input.userFeatureVertices.push_back(static_cast<int>(i));
    }
  }
  return input;
}

vtkSmartPointer<vtkPolyData> PolyDataFromSurfaceInput(const isotet::SurfaceInput& surface)
{
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : surface.points)
    points->InsertNextPoint(p.data());
  polyData->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  for (const auto& face : surface.faces)
  {
    polys->InsertNextCell(static_cast<int>(face.size()));
    for (int v : face)
      polys->InsertCellPoint(v);
  }
  vtkNew<vtkCellArray> lines;
  for (const auto& edge : surface.sharpEdges)
  {
    const vtkIdType ids[2] = { edge[0], edge[1] };
    lines->InsertNextCell(2, ids);
  }
  polyData->SetPolys(polys);
  polyData->SetLines(lines);
  if (!surface.userFeatureVertices.empty())
  {
    vtkNew<vtkIntArray> flags;
    flags->SetName("FeatureVertex");
    flags->SetNumberOfTuples(points->GetNumberOfPoints());
    flags->FillValue(0);
    for (int v : surface.userFeatureVertices)
      flags->SetValue(v, 1);
    polyData->GetPointData()->AddArray(flags);
  }
  if (!surface.patchIds.empty())
  {
    // Cell ids run over lines first, then polygons.
    vtkNew<vtkIntArray> patches;
    patches->SetName("PatchId");
    patches->SetNumberOfTuples(polyData->GetNumberOfCells());
    patches->FillValue(-1);
    const vtkIdType firstPoly = lines->GetNumberOfCells();
    for (size_t i = 0; i < surface.patchIds.size(); ++i)
      patches->SetValue(firstPoly + static_cast<vtkIdType>(i), surface.patchIds[i]);
    polyData->GetCellData()->AddArray(patches);
  }
  return polyData;
}

} // namespace isotet_vtk
