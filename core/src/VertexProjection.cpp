#include "VertexProjection.h"

#include "RestrictedDelaunay.h"
#include "StarWalk.h"
#include "isotet/InputComplex.h"
#include "isotet/SurfaceOracle.h"

#include <vector>

namespace isotet::detail {

VertexSupport VertexProjection::supportOf(VertexHandle v) const
{
  const VertexInfo& info = v->info();
  if (info.kind == VertexKind::Feature || info.kind == VertexKind::Far)
    return {info.kind, info.index};
  std::vector<CellHandle> star;
  Rdt.triangulation().incident_cells(v, std::back_inserter(star));
  return supportOf(v, star);
}

VertexSupport VertexProjection::supportOf(VertexHandle v, const std::vector<CellHandle>& star) const
{
  const VertexInfo& info = v->info();
  if (info.kind == VertexKind::Feature || info.kind == VertexKind::Far)
    return {info.kind, info.index};
  const Delaunay& tr = Rdt.triangulation();
  if (info.restrictedEdges > 0)
  {
    // From the star, not finite_adjacent_vertices (same order): the optimizer plans its
    // moves in parallel, and CGAL's walk marks the vertices it meets.
    thread_local StarWalk walk;
    thread_local std::vector<VertexHandle> adjacent;
    walk.adjacentVertices(tr, v, star, adjacent);
    int crease = -1;
    for (VertexHandle u : adjacent)
      if (const EdgeRecord* e = Rdt.restrictedEdge(v, u))
        if (crease < 0 || (info.kind == VertexKind::Crease && e->crease == info.index))
          crease = e->crease;
    if (crease >= 0)
      return {VertexKind::Crease, crease};
  }
  int patch = -1;
  for (CellHandle c : star)
    for (int i = 0; i < 4; ++i)
    {
      const FacetRecord& r = c->info().facets[i];
      if (c->vertex(i) == v || !r.restricted)
        continue;
      const int facetPatch = Rdt.surfacePoint(r).patch;
      if (patch < 0 || (info.kind == VertexKind::Surface && facetPatch == info.index))
        patch = facetPatch;
    }
  if (patch >= 0)
    return {VertexKind::Surface, patch};
  return {VertexKind::Interior, -1};
}

ProjectedPoint VertexProjection::project(const VertexSupport& support, const Vec3& x) const
{
  const SurfaceOracle& oracle = Rdt.oracle();
  switch (support.kind)
  {
  case VertexKind::Crease:
  {
    const ClosestPoint cp = oracle.closestOnCrease(x, support.index);
    return {toPoint(cp.point), VertexKind::Crease, support.index};
  }
  case VertexKind::Surface:
  {
    const ClosestPoint cp = PreserveTopology ? oracle.closestOnPatch(x, support.index) : oracle.closestOnSurface(x);
    return {toPoint(cp.point), VertexKind::Surface, cp.feature};
  }
  default: return {toPoint(x), support.kind, support.index};
  }
}

Vec3 VertexProjection::tangential(const VertexSupport& support, const Vec3& x, const Vec3& d) const
{
  const SurfaceOracle& oracle = Rdt.oracle();
  const InputComplex& complex = oracle.complex();
  const auto& points = complex.points();
  if (support.kind == VertexKind::Crease)
  {
    const ClosestPoint cp = oracle.closestOnCrease(x, support.index);
    const auto s = complex.creases()[support.index].segment(cp.primitive);
    const Vec3 t = points[s[1]] - points[s[0]];
    const double tt = dot(t, t);
    return tt > 0 ? (dot(d, t) / tt) * t : Vec3{0, 0, 0};
  }
  if (support.kind == VertexKind::Surface)
  {
    const ClosestPoint cp = PreserveTopology ? oracle.closestOnPatch(x, support.index) : oracle.closestOnSurface(x);
    const auto& t = complex.triangles()[cp.primitive];
    const Vec3 n = cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    const double nn = dot(n, n);
    return nn > 0 ? d - (dot(d, n) / nn) * n : d;
  }
  if (support.kind == VertexKind::Interior)
    return d;
  return {0, 0, 0};
}

} // namespace isotet::detail
