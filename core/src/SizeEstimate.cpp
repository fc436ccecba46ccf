#include "SizeEstimate.h"

#include "isotet/InputComplex.h"
#include "isotet/SurfaceOracle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace isotet::detail {

namespace {

constexpr double Infinity = std::numeric_limits<double>::infinity();

// Vertices per unit measure at edge length bound h, for each dimension: count =
// measure / (cell * h^dim). The cells are the measure one vertex accounts for in meshes
// this mesher makes; the edge bound is a maximum, so the mean edge is shorter than h.
// Least-squares fit to refinement alone on the shared models at 5%, 2% and 1% of the
// diagonal: every count within 4% (test_size_estimate.cpp prints the comparison).
constexpr double VolumeCell = 0.194;  // h^3
constexpr double SurfaceCell = 0.584; // h^2
constexpr double CreaseCell = 0.848;  // h
// The full pipeline's optimization shapes tets well, so fewer are refined for their
// ratio; measured 0.82-1.09 times refinement alone at 5% and 2% on the shared models.
constexpr double OptimizedVertexFactor = 0.87;
// Tets per vertex, fitted likewise (within 11%): in volume, and on the boundary.
constexpr double TetsPerVolumeVertex = 5.94;
constexpr double TetsPerSurfaceVertex = 2.40;
// Time on the reference machine (2 cores, both meshing), measured 2026-12-23 (issue 10's
// speed work had made the older constants 5-8 times too long): seconds for a thousand
// vertices. Refinement alone grows like n^1.1 (fandisk: 3.1 s for 34.6 K vertices at 2%,
// 29 s for 258 K at 1%); the full pipeline, whose optimization dominates, about linearly
// (0.36-0.48 s per thousand on fandisk from 5% to 1,147,655 tets; the elephant at 5%,
// whose perturbation tries many moves, 0.94).
constexpr double SecondsPerKiloVertexOptimized = 0.45;
constexpr double SecondsPerKiloVertexRefinement = 0.065;
constexpr double RefinementTimeExponent = 1.1;
// Peak memory: a base (VTK, CGAL, the input's trees) and a slope, both measured.
constexpr double MegabytesPerKiloVertex = 2.2;
constexpr double BaseMegabytes = 50;

/// Length of edges whose sagitta over a curve of curvature kappa is `error`:
/// s = l^2 kappa / 8, for creases; for a facet of circumradius r, s = r^2 kappa / 2 and
/// its edges are sqrt(3) r, so l = sqrt(6 error / kappa).
double chordLength(double error, double kappa, double factor)
{
  return kappa > 0 && error > 0 ? std::sqrt(factor * error / kappa) : Infinity;
}

Vec3 triangleNormal(const std::vector<Vec3>& p, const std::array<int, 3>& t)
{
  const Vec3 n = cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
  const double length = norm(n);
  return length > 0 ? (1.0 / length) * n : Vec3{0, 0, 0};
}

Vec3 centroid(const std::vector<Vec3>& p, const std::array<int, 3>& t)
{
  return (1.0 / 3.0) * (p[t[0]] + p[t[1]] + p[t[2]]);
}

/// Mean normal curvature across each triangle's smooth edges: the angle between the
/// normals over the distance between the centroids. Sharp edges are creases, not curvature.
std::vector<double> triangleCurvatures(const InputComplex& complex)
{
  const auto& p = complex.points();
  const auto& tris = complex.triangles();
  auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::map<std::pair<int, int>, std::vector<int>> edgeTriangles;
  for (int t = 0; t < static_cast<int>(tris.size()); ++t)
    for (int i = 0; i < 3; ++i)
      edgeTriangles[key(tris[t][i], tris[t][(i + 1) % 3])].push_back(t);
  for (const SharpEdge& e : complex.sharpEdges())
    edgeTriangles.erase(key(e.vertices[0], e.vertices[1]));

  std::vector<double> sum(tris.size(), 0.0);
  std::vector<int> count(tris.size(), 0);
  for (const auto& [edge, ts] : edgeTriangles)
  {
    if (ts.size() != 2)
      continue;
    const double d = distance(centroid(p, tris[ts[0]]), centroid(p, tris[ts[1]]));
    if (!(d > 0))
      continue;
    const double cosine = std::clamp(dot(triangleNormal(p, tris[ts[0]]), triangleNormal(p, tris[ts[1]])), -1.0, 1.0);
    const double kappa = std::acos(cosine) / d;
    for (int t : ts)
    {
      sum[t] += kappa;
      ++count[t];
    }
  }
  std::vector<double> kappa(tris.size(), 0.0);
  for (size_t t = 0; t < tris.size(); ++t)
    kappa[t] = count[t] > 0 ? sum[t] / count[t] : 0.0;
  return kappa;
}

/// Curvature of a crease at its inner vertices: turning angle over the mean segment length.
double creaseCurvature(const std::vector<Vec3>& p, int a, int b, int c)
{
  const Vec3 u = p[b] - p[a], v = p[c] - p[b];
  const double lu = norm(u), lv = norm(v);
  if (!(lu > 0 && lv > 0))
    return 0;
  const double turn = std::acos(std::clamp(dot(u, v) / (lu * lv), -1.0, 1.0));
  return turn / (0.5 * (lu + lv));
}

/// Volume of the meshed region: each sheet adds the volume inside it when that side is
/// meshed and removes it from its parent's region when that one is.
double meshedVolume(const InputComplex& complex)
{
  const auto& components = complex.components();
  double volume = 0;
  for (const SurfaceComponent& c : components)
  {
    const double v = std::abs(c.enclosedVolume);
    if (c.insideSubdomain > 0)
      volume += v;
    if (c.parent >= 0 && components[c.parent].insideSubdomain > 0)
      volume -= v;
  }
  return std::max(volume, 0.0);
}

/// Scales beyond this are not searched for a fitting size (the budget is then absurd).
constexpr double MaxScale = 1e6;

/// The number of volume samples per axis when the sizing is a field.
constexpr int FieldGrid = 24;

} // namespace

SizeModel::SizeModel(const InputComplex& complex, const ResolvedCriteria& criteria, const SurfaceOracle* oracle,
                     const MeshOptions& options)
  : Options(options)
{
  const auto& p = complex.points();
  const auto& tris = complex.triangles();
  const std::vector<double> kappa = triangleCurvatures(complex);
  for (size_t t = 0; t < tris.size(); ++t)
  {
    const Vec3 c = centroid(p, tris[t]);
    const double area = 0.5 * norm(cross(p[tris[t][1]] - p[tris[t][0]], p[tris[t][2]] - p[tris[t][0]]));
    Surface.push_back({area, criteria.sizeAt(c), chordLength(criteria.approximationAt(c), kappa[t], 6.0)});
  }
  for (const Crease& crease : complex.creases())
  {
    const int n = static_cast<int>(crease.vertices.size());
    for (int i = 0; i < crease.segmentCount(); ++i)
    {
      const auto [a, b] = crease.segment(i);
      const Vec3 mid = 0.5 * (p[a] + p[b]);
      // Curvature from the turning at both ends where the crease continues there.
      double k = 0;
      int ends = 0;
      if (crease.closed || i > 0)
      {
        k += creaseCurvature(p, crease.vertices[(i - 1 + n) % n], a, b);
        ++ends;
      }
      if (crease.closed || i + 2 < n)
      {
        k += creaseCurvature(p, a, b, crease.vertices[(i + 2) % n]);
        ++ends;
      }
      Creases.push_back({distance(p[a], p[b]), criteria.sizeAt(mid),
                         chordLength(criteria.approximationAt(mid), ends > 0 ? k / ends : 0.0, 8.0)});
    }
  }

  const double volume = meshedVolume(complex);
  if (!criteria.sizeField)
  {
    Volume.push_back({volume, criteria.sizeAt(complex.bounds().min), Infinity});
    return;
  }
  // A field: its mean of 1/h^3 over a grid of the box, inside samples only, scaled to the
  // meshed volume (the grid's inside fraction is noisy on thin parts, the volume is exact).
  const Box3& box = complex.bounds();
  std::vector<Sample> inside;
  for (int i = 0; i < FieldGrid; ++i)
    for (int j = 0; j < FieldGrid; ++j)
      for (int k = 0; k < FieldGrid; ++k)
      {
        const Vec3 x{box.min[0] + (i + 0.5) / FieldGrid * (box.max[0] - box.min[0]),
                     box.min[1] + (j + 0.5) / FieldGrid * (box.max[1] - box.min[1]),
                     box.min[2] + (k + 0.5) / FieldGrid * (box.max[2] - box.min[2])};
        if (oracle && oracle->isInside(x))
          inside.push_back({1.0, criteria.sizeAt(x), Infinity});
      }
  if (inside.empty()) // thinner than the grid: the surface's mean sizing stands for it
    inside.push_back({1.0, criteria.sizeAt(0.5 * (box.min + box.max)), Infinity});
  for (Sample& s : inside)
    s.measure = volume / static_cast<double>(inside.size());
  Volume = std::move(inside);
}

SizeEstimate SizeModel::estimate(double sizeScale, double approximationScale) const
{
  // The approximation's edge length grows like the square root of its bound.
  const double chordScale = std::sqrt(approximationScale);
  auto length = [&](const Sample& s) { return std::min(sizeScale * s.size, chordScale * s.approximationLength); };
  SizeEstimate e;
  for (const Sample& s : Volume)
    e.volumeVertices += s.measure / (VolumeCell * std::pow(sizeScale * s.size, 3));
  for (const Sample& s : Surface)
    e.surfaceVertices += s.measure / (SurfaceCell * std::pow(length(s), 2));
  for (const Sample& s : Creases)
    e.surfaceVertices += s.measure / (CreaseCell * length(s));
  const bool optimized = Options.optimizer != Optimizer::None || Options.perturbSlivers;
  const double factor = optimized ? OptimizedVertexFactor : 1.0;
  e.volumeVertices *= factor;
  e.surfaceVertices *= factor;
  e.vertices = e.volumeVertices + e.surfaceVertices;
  e.tets = TetsPerVolumeVertex * e.volumeVertices + TetsPerSurfaceVertex * e.surfaceVertices;
  const double kiloVertices = e.vertices / 1000.0;
  e.seconds = Options.optimizer != Optimizer::None
                ? SecondsPerKiloVertexOptimized * kiloVertices
                : SecondsPerKiloVertexRefinement * std::pow(kiloVertices, RefinementTimeExponent);
  e.megabytes = BaseMegabytes + e.vertices / 1000.0 * MegabytesPerKiloVertex;
  return e;
}

void SizeModel::findScaleToFit(SizeEstimate& e, double vertices) const
{
  e.sizeScaleToFit = e.approximationScaleToFit = 1.0;
  if (estimate().vertices <= vertices)
    return;
  // Bisection on a scale that brings the count (decreasing in it) within `vertices`.
  auto smallestFitting = [&](auto countAt) {
    double lo = 1.0, hi = 2.0;
    while (countAt(hi) > vertices && hi < MaxScale)
      hi *= 2;
    if (countAt(hi) > vertices)
      return Infinity;
    for (int i = 0; i < 60; ++i)
    {
      const double mid = 0.5 * (lo + hi);
      (countAt(mid) > vertices ? lo : hi) = mid;
    }
    return hi;
  };
  const double sizes = smallestFitting([&](double s) { return estimate(s, 1.0).vertices; });
  if (sizes < Infinity)
  {
    e.sizeScaleToFit = sizes;
    return;
  }
  // The approximation bound alone calls for more: scale both.
  const double both = smallestFitting([&](double s) { return estimate(s, s).vertices; });
  e.sizeScaleToFit = e.approximationScaleToFit = both;
}

} // namespace isotet::detail
