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

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace isotet_vtk
{
namespace
{

/// Ear clipping in the polygon's plane: each step cuts off, of the corners that are
/// convex and hold no other corner, the one whose triangle has the largest smallest
/// angle (the first such corner for polygons of over 64 corners, to bound the cost). The
/// plane is the Newell normal's, so the triangles keep the polygon's orientation and
/// cover it once. False when there is no plane or no ear (a self-touching polygon).
bool EarClip(const std::vector<std::array<double, 3>>& corners, std::vector<std::array<int, 3>>& triangles)
{
  const size_t n = corners.size();
  double normal[3] = { 0, 0, 0 };
  for (size_t i = 0; i < n; ++i)
  {
    const auto& a = corners[i];
    const auto& b = corners[(i + 1) % n];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  const double length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  if (!(length > 0))
    return false;
  for (double& x : normal)
    x /= length;
  // u: the axis least aligned with the normal, made perpendicular; v = normal x u.
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(normal[k]) < std::abs(normal[axis]))
      axis = k;
  double u[3] = { 0, 0, 0 };
  u[axis] = 1;
  const double along = normal[axis];
  for (int k = 0; k < 3; ++k)
    u[k] -= along * normal[k];
  const double uLength = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& x : u)
    x /= uLength;
  const double v[3] = { normal[1] * u[2] - normal[2] * u[1], normal[2] * u[0] - normal[0] * u[2],
    normal[0] * u[1] - normal[1] * u[0] };
  std::vector<std::array<double, 2>> q(n);
  for (size_t i = 0; i < n; ++i)
  {
    const auto& c = corners[i];
    q[i] = { c[0] * u[0] + c[1] * u[1] + c[2] * u[2], c[0] * v[0] + c[1] * v[1] + c[2] * v[2] };
  }
  auto turn = [&](int a, int b, int c) { // twice the signed area of triangle abc
    return (q[b][0] - q[a][0]) * (q[c][1] - q[a][1]) - (q[b][1] - q[a][1]) * (q[c][0] - q[a][0]);
  };
  auto smallestAngle = [&](int a, int b, int c) {
    const int t[3] = { a, b, c };
    double worst = M_PI;
    for (int k = 0; k < 3; ++k)
    {
      const auto& o = q[t[k]];
      const auto& p1 = q[t[(k + 1) % 3]];
      const auto& p2 = q[t[(k + 2) % 3]];
      const double x1 = p1[0] - o[0], y1 = p1[1] - o[1], x2 = p2[0] - o[0], y2 = p2[1] - o[1];
      worst = std::min(worst, std::atan2(std::abs(x1 * y2 - y1 * x2), x1 * x2 + y1 * y2));
    }
    return worst;
  };
  std::vector<int> left(n);
  for (size_t i = 0; i < n; ++i)
    left[i] = static_cast<int>(i);
  const bool best = n <= 64;
  while (left.size() > 3)
  {
    const size_t m = left.size();
    size_t chosen = m;
    double chosenAngle = -1;
    for (size_t k = 0; k < m && (best || chosen == m); ++k)
    {
      const int a = left[(k + m - 1) % m], b = left[k], c = left[(k + 1) % m];
      if (!(turn(a, b, c) > 0))
        continue; // reflex or straight
      bool empty = true;
      for (size_t j = 0; j < m && empty; ++j)
      {
        const int x = left[j];
        if (x == a || x == b || x == c)
          continue;
        empty = !(turn(a, b, x) >= 0 && turn(b, c, x) >= 0 && turn(c, a, x) >= 0);
      }
      if (!empty)
        continue;
      const double angle = smallestAngle(a, b, c);
      if (angle > chosenAngle)
      {
        chosenAngle = angle;
        chosen = k;
      }
    }
    if (chosen == m)
      return false;
    triangles.push_back({ left[(chosen + m - 1) % m], left[chosen], left[(chosen + 1) % m] });
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(chosen));
  }
  if (!(turn(left[0], left[1], left[2]) > 0))
    return false;
  triangles.push_back({ left[0], left[1], left[2] });
  return true;
}

/// Appends the triangles of one polygon: ear clipping in its plane; VTK's ear cut
/// (vtkPolygon::Triangulate, as vtkTriangleFilter does) when that finds no ear, and a
/// fan as the last resort. VTK's cut alone can turn a triangle over where a reflex
/// corner is nearly straight, folding the polygon onto itself.
void TriangulatePolygon(vtkPolyData* surface, vtkIdType npts, const vtkIdType* pts,
  std::vector<std::vector<int>>& faces, std::vector<int>& facePatch, int patch)
{
  std::vector<std::array<double, 3>> corners(static_cast<size_t>(npts));
  for (vtkIdType i = 0; i < npts; ++i)
    surface->GetPoint(pts[i], corners[static_cast<size_t>(i)].data());
  std::vector<std::array<int, 3>> ears;
  if (EarClip(corners, ears))
  {
    for (const auto& t : ears)
    {
      faces.push_back({ static_cast<int>(pts[t[0]]), static_cast<int>(pts[t[1]]), static_cast<int>(pts[t[2]]) });
      facePatch.push_back(patch);
    }
    return;
  }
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
