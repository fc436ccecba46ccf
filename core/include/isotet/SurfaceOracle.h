// Geometric queries on the input complex (paper 2.7): AABB trees over the surface
// triangles and over the crease segments. The refinement only probes the boundary
// through these calls, which keeps it independent of the surface representation.
#pragma once

#include "isotet/Geometry.h"

#include <memory>
#include <optional>
#include <vector>

namespace isotet {

class InputComplex;

struct SurfaceHit
{
  Vec3 point;
  int triangle;
  int patch;
  double parameter; ///< position along the query: a + t (b - a) for segments, o + t d for rays
};

struct CreaseHit
{
  Vec3 point;
  int crease;
  int segment; ///< index of the segment within its crease
};

struct ClosestPoint
{
  Vec3 point;
  int primitive; ///< triangle index (surface, patch) or segment index within the crease
  int feature;   ///< patch index (surface, patch) or crease index (crease)
  double distance;
};

class SurfaceOracle
{
public:
  /// Builds the trees. The complex must outlive the oracle.
  explicit SurfaceOracle(const InputComplex& complex);
  ~SurfaceOracle();
  SurfaceOracle(const SurfaceOracle&) = delete;
  SurfaceOracle& operator=(const SurfaceOracle&) = delete;

  const InputComplex& complex() const { return Complex; }

  /// Every intersection of segment [a, b] with the surface, sorted by parameter.
  /// A segment lying in a triangle's plane reports its entry point into that triangle.
  std::vector<SurfaceHit> segmentIntersections(const Vec3& a, const Vec3& b) const;
  /// Every intersection of the ray from origin along direction, sorted by parameter.
  std::vector<SurfaceHit> rayIntersections(const Vec3& origin, const Vec3& direction) const;
  /// Fast test without constructing the points.
  bool segmentIntersectsSurface(const Vec3& a, const Vec3& b) const;

  /// Intersections of a planar polygon (for example a Voronoi face, vertices in order)
  /// with the crease segments.
  std::vector<CreaseHit> polygonCreaseIntersections(const std::vector<Vec3>& polygon) const;

  ClosestPoint closestOnSurface(const Vec3& p) const;
  ClosestPoint closestOnPatch(const Vec3& p, int patch) const;
  ClosestPoint closestOnCrease(const Vec3& p, int crease) const;

  /// Sub-domain containing p: 0 outside the domain or in a cavity, else 1..subdomainCount().
  /// Robust: decided per component with exact-predicate ray parity.
  int subdomainAt(const Vec3& p) const;
  bool isInside(const Vec3& p) const { return subdomainAt(p) > 0; }

private:
  struct Trees;
  const InputComplex& Complex;
  std::unique_ptr<Trees> T;
};

} // namespace isotet
