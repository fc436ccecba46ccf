// The dynamic sizing of paper 2.5 ("Variable Sizing", after Antani et al. 2007): a
// K-Lipschitz function stored at the mesh vertices, in which NODT takes its measures so
// that optimization keeps the local refinement that the criteria asked for.
#pragma once

#include "MesherTriangulation.h"
#include "RefinementCriteria.h"

namespace isotet::detail {

class SizingField
{
public:
  explicit SizingField(double gradation)
    : K(gradation)
  {
  }

  /// Recomputes the sizing at every vertex of a restricted tet: the mean length of its
  /// edges in restricted tets, capped by the user's sizing there, then lowered until
  /// s(v) <= s(u) + K |u - v| along every such edge (a Dijkstra sweep from the smallest
  /// values). Vertices of no restricted tet get the user's sizing.
  void update(const Delaunay& tr, const ResolvedCriteria& criteria);

  double gradation() const { return K; }
  static double at(VertexHandle v) { return v->info().sizing; }
  /// Linear interpolation at the centroid of a tet (the mean of its vertices' values).
  static double inTet(CellHandle c)
  {
    return 0.25 * (at(c->vertex(0)) + at(c->vertex(1)) + at(c->vertex(2)) + at(c->vertex(3)));
  }

private:
  double K;
};

/// A cell with one of the 8 far bounding corners among its vertices: never output.
inline bool hasFarCorner(CellHandle c)
{
  for (int i = 0; i < 4; ++i)
    if (c->vertex(i)->info().kind == VertexKind::Far)
      return true;
  return false;
}

/// A restricted tet that is output: circumcenter in a sub-domain, no far corner.
inline bool isMeshTet(CellHandle c) { return c->info().subdomain > 0 && !hasFarCorner(c); }

} // namespace isotet::detail
