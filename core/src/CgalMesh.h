// Internal: the CGAL kernel and surface-mesh type the core uses, and the conversion of
// a subset of the input triangles into a CGAL::Surface_mesh.
#pragma once

#include "isotet/Geometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <stdexcept>
#include <vector>

namespace isotet::detail {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalSurfaceMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

inline CgalKernel::Point_3 toCgal(const Vec3& p) { return {p[0], p[1], p[2]}; }
inline Vec3 fromCgal(const CgalKernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }

/// Surface_mesh of the given triangles; face i of the mesh is triangles[subset[i]].
inline CgalSurfaceMesh makeMesh(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles,
                                const std::vector<int>& subset)
{
  std::vector<CgalKernel::Point_3> pts;
  std::vector<std::vector<std::size_t>> polys;
  std::vector<int> localIndex(points.size(), -1);
  for (int f : subset)
  {
    std::vector<std::size_t> poly;
    for (int v : triangles[f])
    {
      if (localIndex[v] < 0)
      {
        localIndex[v] = static_cast<int>(pts.size());
        pts.push_back(toCgal(points[v]));
      }
      poly.push_back(static_cast<std::size_t>(localIndex[v]));
    }
    polys.push_back(poly);
  }
  CgalSurfaceMesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, mesh);
  if (mesh.number_of_faces() != subset.size())
    throw std::logic_error("surface could not be converted to a polygon mesh");
  return mesh;
}

} // namespace isotet::detail
