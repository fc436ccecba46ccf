// Where a moving vertex belongs (paper 2.5, "Restriction and Projection"): a vertex with
// an incident restricted crease edge lives on that crease, else one with an incident
// restricted facet lives on the surface (its patch when topology is preserved), else it
// is interior. Decided by restricted incidence, not by the kind a vertex was inserted
// with, so an interior vertex that optimization brings to the boundary becomes a
// surface vertex. Shared by the optimizer and the sliver perturbation.
#pragma once

#include "MesherTriangulation.h"

#include <vector>

namespace isotet::detail {

class RestrictedDelaunay;

struct VertexSupport
{
  VertexKind kind = VertexKind::Interior; ///< Feature: never moves
  int index = -1;                         ///< crease or patch
};

struct ProjectedPoint
{
  Point point;
  VertexKind kind;
  int index;
};

class VertexProjection
{
public:
  VertexProjection(const RestrictedDelaunay& rdt, bool preserveTopology)
    : Rdt(rdt)
    , PreserveTopology(preserveTopology)
  {
  }

  VertexSupport supportOf(VertexHandle v) const;
  /// The same, from v's star (every incident cell) when the caller has walked it.
  VertexSupport supportOf(VertexHandle v, const std::vector<CellHandle>& star) const;
  /// The closest point of the support to x (x itself for interior vertices).
  ProjectedPoint project(const VertexSupport& support, const Vec3& x) const;
  /// The part of a displacement d at x that stays on the support: its component along
  /// the crease, or in the tangent plane of the surface; d itself in the interior.
  Vec3 tangential(const VertexSupport& support, const Vec3& x, const Vec3& d) const;

private:
  const RestrictedDelaunay& Rdt;
  bool PreserveTopology;
};

} // namespace isotet::detail
