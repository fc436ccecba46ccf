// The one quality routine of the benchmarks: every figure of every mesher's row comes
// from here, computed on the tets alone (the boundary is their once-used facets), never
// from a mesher's own report. Header-only; needs CGAL (AABB tree) and the core's
// Geometry.h and dihedralAngleRange.
#pragma once

#include "isotet/Geometry.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace isotet::bench {

/// A mesh as every reader and mesher hands it over: points and tets (any orientation).
struct PlainMesh
{
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
};

struct QualityFigures
{
  long vertices = 0; ///< points used by a tet
  long tets = 0;
  long boundaryTriangles = 0;
  /// Tets of zero volume or of the orientation opposite to most (the file's convention
  /// is whatever most tets have): an inverted tet is a broken mesh, whatever its angles.
  long inverted = 0;
  long under5 = 0, under10 = 0, under15 = 0; ///< by smallest dihedral angle, degrees
  double minDihedral = 180, maxDihedral = 0;
  double maxEdgeOverL = 0, p99EdgeOverL = 0; ///< tet edges over the sizing L
  /// Two-sided distance between the input triangles and the boundary triangles, over the
  /// bbox diagonal, sampled at vertices and centroids; infinity when either is empty.
  double hausdorff = std::numeric_limits<double>::infinity();
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

inline std::vector<Kernel::Triangle_3> cgalTriangles(const std::vector<Vec3>& points,
                                                     const std::vector<std::array<int, 3>>& faces)
{
  auto point = [&](int i) { return Kernel::Point_3(points[i][0], points[i][1], points[i][2]); };
  std::vector<Kernel::Triangle_3> out;
  out.reserve(faces.size());
  for (const auto& f : faces)
    out.emplace_back(point(f[0]), point(f[1]), point(f[2]));
  return out;
}

/// The input surface's triangles, for the Hausdorff distance (faces are triangles: the
/// input checks refuse anything else).
inline std::vector<Kernel::Triangle_3> inputTriangles(const SurfaceInput& surface)
{
  std::vector<std::array<int, 3>> faces;
  faces.reserve(surface.faces.size());
  for (const auto& f : surface.faces)
    faces.push_back({f[0], f[1], f[2]});
  return cgalTriangles(surface.points, faces);
}

/// The diagonal of the points' bounding box, the unit of every relative criterion.
inline double boundingDiagonal(const std::vector<Vec3>& points)
{
  if (points.empty())
    return 0;
  Vec3 lo = points.front(), hi = lo;
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  return distance(lo, hi);
}

/// Largest distance from the vertices and centroids of `from` to the triangles of `to`.
inline double oneSidedDistance(const std::vector<Kernel::Triangle_3>& from, const std::vector<Kernel::Triangle_3>& to)
{
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Kernel::Triangle_3>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  if (from.empty() || to.empty())
    return std::numeric_limits<double>::infinity();
  Tree tree(to.begin(), to.end());
  tree.accelerate_distance_queries();
  double worst = 0;
  for (const Kernel::Triangle_3& t : from)
  {
    for (int i = 0; i < 3; ++i)
      worst = std::max(worst, tree.squared_distance(t[i]));
    worst = std::max(worst, tree.squared_distance(CGAL::centroid(t[0], t[1], t[2])));
  }
  return std::sqrt(worst);
}

/// The facets used by exactly one tet.
inline std::vector<std::array<int, 3>> boundaryOf(const std::vector<std::array<int, 4>>& tets)
{
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> uses; // sorted -> count, as met
  for (const auto& t : tets)
    for (int i = 0; i < 4; ++i)
    {
      std::array<int, 3> f{t[(i + 1) % 4], t[(i + 2) % 4], t[(i + 3) % 4]};
      std::array<int, 3> key = f;
      std::sort(key.begin(), key.end());
      auto& u = uses[key];
      ++u.first;
      u.second = f;
    }
  std::vector<std::array<int, 3>> boundary;
  for (const auto& [key, u] : uses)
    if (u.first == 1)
      boundary.push_back(u.second);
  return boundary;
}

inline double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return dot(cross(b - a, c - a), d - a) / 6.0;
}

/// Every figure of a row. `input`: the input surface's triangles (for the Hausdorff
/// distance; empty: not measured); `diagonal`: its bbox diagonal; `size`: the sizing L.
inline QualityFigures measureQuality(const PlainMesh& m, const std::vector<Kernel::Triangle_3>& input, double diagonal,
                                     double size)
{
  QualityFigures q;
  std::vector<char> used(m.points.size(), 0);
  long positive = 0, negative = 0, flat = 0;
  std::vector<std::pair<int, int>> edges;
  edges.reserve(6 * m.tets.size());
  for (const auto& t : m.tets)
  {
    const Vec3 p[4] = {m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]};
    const double volume = signedVolume(p[0], p[1], p[2], p[3]);
    (volume > 0 ? positive : volume < 0 ? negative : flat) += 1;
    const auto range = dihedralAngleRange(p[0], p[1], p[2], p[3]);
    q.minDihedral = std::min(q.minDihedral, range[0]);
    q.maxDihedral = std::max(q.maxDihedral, range[1]);
    q.under5 += range[0] < 5;
    q.under10 += range[0] < 10;
    q.under15 += range[0] < 15;
    for (int i = 0; i < 4; ++i)
    {
      used[t[i]] = 1;
      for (int j = i + 1; j < 4; ++j)
        edges.emplace_back(std::min(t[i], t[j]), std::max(t[i], t[j]));
    }
  }
  q.tets = static_cast<long>(m.tets.size());
  q.vertices = static_cast<long>(std::count(used.begin(), used.end(), 1));
  q.inverted = std::min(positive, negative) + flat;

  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<double> lengths;
  lengths.reserve(edges.size());
  for (const auto& [a, b] : edges)
    lengths.push_back(distance(m.points[a], m.points[b]) / size);
  if (!lengths.empty())
  {
    const size_t k = std::min(lengths.size() - 1, static_cast<size_t>(0.99 * static_cast<double>(lengths.size())));
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<long>(k), lengths.end());
    q.p99EdgeOverL = lengths[k];
    q.maxEdgeOverL = *std::max_element(lengths.begin(), lengths.end());
  }

  const auto boundary = boundaryOf(m.tets);
  q.boundaryTriangles = static_cast<long>(boundary.size());
  if (!input.empty())
  {
    const auto output = cgalTriangles(m.points, boundary);
    q.hausdorff = std::max(oneSidedDistance(input, output), oneSidedDistance(output, input)) / diagonal;
  }
  return q;
}

} // namespace isotet::bench
