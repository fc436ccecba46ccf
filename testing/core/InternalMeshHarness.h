// A restricted Delaunay triangulation built directly from samples (no refinement), for
// tests of the optimizer and the perturbation at the level of the core's internals, and
// a checker that compares every cached restricted record with a fresh computation.
#pragma once

#include "../../core/src/CreaseDistance.h"
#include "../../core/src/IndependentSet.h"
#include "../../core/src/InitialSamples.h"
#include "../../core/src/RefinementCriteria.h"
#include "../../core/src/Optimizer.h"
#include "../../core/src/RestrictedDelaunay.h"
#include "../../core/src/RobustCircumcenter.h"
#include "../../core/src/SizingField.h"
#include "isotet/InputComplex.h"
#include "isotet/SurfaceOracle.h"

#include <algorithm>
#include <array>
#include <limits>
#include <random>
#include <vector>

namespace isotet::testing {

using namespace isotet::detail;

struct InternalMesh
{
  InputComplex complex;
  SurfaceOracle oracle;
  Delaunay tr;
  RestrictedDelaunay rdt;
  ResolvedCriteria criteria;
  int nextId = 0;

  /// The far corners and the complex's initial samples, `surfacePoints` random points
  /// projected onto the surface and a jittered grid of interior points of spacing `h`.
  InternalMesh(const SurfaceInput& input, int surfacePoints, double h, unsigned seed = 1,
               const Criteria& userCriteria = Criteria{})
    : complex(InputComplex::build(input))
    , oracle(complex)
    , rdt(tr, oracle, complex)
    , criteria(resolveCriteria(userCriteria, complex))
  {
    std::vector<SteinerInsertion> batch;
    for (const auto& s : farCorners(complex))
      batch.push_back({toPoint(s.point), s.kind, s.index});
    for (const auto& s : complexSamples(complex))
      batch.push_back({toPoint(s.point), s.kind, s.index});
    std::mt19937 random(seed);
    const Box3 box = complex.bounds();
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto inBox = [&] {
      Vec3 p;
      for (int k = 0; k < 3; ++k)
        p[k] = box.min[k] + unit(random) * (box.max[k] - box.min[k]);
      return p;
    };
    for (int i = 0; i < surfacePoints; ++i)
    {
      const ClosestPoint cp = oracle.closestOnSurface(inBox());
      batch.push_back({toPoint(cp.point), VertexKind::Surface, cp.feature});
    }
    for (double x = box.min[0] + h / 2; x < box.max[0]; x += h)
      for (double y = box.min[1] + h / 2; y < box.max[1]; y += h)
        for (double z = box.min[2] + h / 2; z < box.max[2]; z += h)
        {
          const Vec3 p{x + 0.2 * h * (unit(random) - 0.5), y + 0.2 * h * (unit(random) - 0.5),
                       z + 0.2 * h * (unit(random) - 0.5)};
          if (oracle.isInside(p) && oracle.closestOnSurface(p).distance > 0.3 * h)
            batch.push_back({toPoint(p), VertexKind::Interior, -1});
        }
    insertBatch(tr, batch, nextId);
    rdt.update();
    SizingField(1.0).update(tr, criteria);
  }
};

/// Cached restricted state that differs from a fresh computation, by kind.
struct Mismatches
{
  int circumcenters = 0, subdomains = 0, facets = 0, surfacePoints = 0, edges = 0, vertexCaches = 0;
  int total() const { return circumcenters + subdomains + facets + surfacePoints + edges + vertexCaches; }
};

inline Mismatches compareWithFreshComputation(InternalMesh& m)
{
  Mismatches out;
  const Delaunay& tr = m.tr;
  // The records are checked against the cached circumcenters, and those against the
  // mesher's (CGAL's, exact where that is not finite) for some order of the cell's
  // vertices: the result depends on the order in its last bits, and an undone trial move
  // restores a cell's records, circumcenter included, as they were computed for the same
  // vertices in another cell.
  auto cachedCenter = [](CellHandle c) { return c->info().circumcenter; };
  auto isCircumcenterOf = [](const Point& center, CellHandle c) {
    std::array<int, 4> order{0, 1, 2, 3};
    do
      if (robustCircumcenter(c->vertex(order[0])->point(), c->vertex(order[1])->point(),
                             c->vertex(order[2])->point(), c->vertex(order[3])->point()) == center)
        return true;
    while (std::next_permutation(order.begin(), order.end()));
    return false;
  };
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
  {
    if (!c->info().valid || !isCircumcenterOf(cachedCenter(c), c))
      ++out.circumcenters;
    if (m.oracle.subdomainAt(toVec(cachedCenter(c))) != c->info().subdomain)
      ++out.subdomains;
  }
  for (auto f = tr.finite_facets_begin(); f != tr.finite_facets_end(); ++f)
  {
    const CellHandle c = f->first, n = c->neighbor(f->second);
    if (tr.is_infinite(c) || tr.is_infinite(n))
      continue;
    const Point cc = cachedCenter(c), nc = cachedCenter(n);
    const std::vector<SurfaceHit> crossings = m.oracle.segmentIntersections(toVec(cc), toVec(nc));
    const bool hits = !crossings.empty();
    const bool separates = m.oracle.subdomainAt(toVec(cc)) != m.oracle.subdomainAt(toVec(nc));
    const FacetRecord& r = c->info().facets[f->second];
    const FacetRecord& s = n->info().facets[n->index(c)];
    if (r.restricted != (hits || separates) || s.restricted != r.restricted)
      ++out.facets;
    else if (r.restricted)
    {
      // Both sides name one surface point: a crossing (with its patch) farthest from the
      // facet's circumcenter, or where the dual edge crosses none, the surface point
      // nearest that. The mesher queried the dual segment from the side it computed the
      // facet from, and what a crossing reports depends on the segment's direction (in
      // its last bits, and which point of an overlap when the segment lies in the
      // surface): either direction's answer is right.
      constexpr double Tolerance = 1e-9;
      const auto v = facetVertices(c, f->second);
      const Vec3 center = toVec(robustCircumcenter(v[0]->point(), v[1]->point(), v[2]->point()));
      const FacetSurfacePoint& kept = m.rdt.surfacePoint(r);
      const Vec3 point = toVec(kept.point);
      auto farthestIs = [&](const std::vector<SurfaceHit>& found) {
        double farthest = 0;
        bool crossing = false;
        for (const SurfaceHit& h : found)
        {
          farthest = std::max(farthest, distance(h.point, center));
          crossing = crossing || (distance(h.point, point) <= Tolerance && h.patch == kept.patch);
        }
        return crossing && distance(point, center) >= farthest - Tolerance;
      };
      bool right = s.surface == r.surface;
      if (hits)
        right = right && (farthestIs(crossings) || farthestIs(m.oracle.segmentIntersections(toVec(nc), toVec(cc))));
      else if (std::isfinite(center[0] + center[1] + center[2]))
        right = right && distance(m.oracle.closestOnSurface(center).point, point) <= Tolerance;
      if (!right)
        ++out.surfacePoints;
    }
  }
  const CreaseDistance fresh(m.complex);
  std::map<int, int> incident;
  for (const auto& [key, e] : m.rdt.restrictedEdges())
  {
    ++incident[key.first];
    ++incident[key.second];
    CellHandle c;
    int i, j;
    if (!tr.is_edge(e.a, e.b, c, i, j))
      ++out.edges;
  }
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
  {
    const VertexInfo& info = v->info();
    if (info.restrictedEdges != incident[info.id])
      ++out.vertexCaches;
    // Whether a mesh tet touches the vertex, once known, holds until a cell around it changes.
    if (info.meshTet >= 0 && (info.meshTet == 1) != hasMeshTetUncached(tr, v))
      ++out.vertexCaches;
    // A cached distance may be a lower bound (after a short move), never more than the
    // distance: it decides which oracle queries are skipped.
    auto exceeds = [](double cached, double exact) { return cached > exact * (1 + 1e-12) + 1e-15; };
    if (info.creaseDistance >= 0)
    {
      const double expected = info.kind == VertexKind::Feature || info.kind == VertexKind::Crease
                                ? 0.0
                                : fresh(toVec(v->point()));
      if (exceeds(info.creaseDistance, expected))
        ++out.vertexCaches;
    }
    if (fresh.hasCreases())
    {
      // The star radius bounds the distance to every incident circumcenter.
      std::vector<CellHandle> star;
      tr.incident_cells(v, std::back_inserter(star));
      double farthest = 0;
      for (CellHandle c : star)
        farthest = std::max(farthest, tr.is_infinite(c) ? std::numeric_limits<double>::infinity()
                                                        : distance(toVec(cachedCenter(c)), toVec(v->point())));
      if (info.starRadius * (1 + 1e-12) < farthest)
        ++out.vertexCaches;
    }
    if (info.surfaceDistance >= 0)
    {
      const double expected =
        info.kind == VertexKind::Interior ? m.oracle.closestOnSurface(toVec(v->point())).distance : 0.0;
      if (exceeds(info.surfaceDistance, expected))
        ++out.vertexCaches;
    }
  }
  if (fresh.hasCreases())
    for (auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e)
    {
      const VertexHandle a = e->first->vertex(e->second), b = e->first->vertex(e->third);
      bool nearInfinite = false;
      auto circulator = tr.incident_cells(*e);
      const auto done = circulator;
      do
        nearInfinite |= tr.is_infinite(circulator);
      while (++circulator != done);
      if (nearInfinite)
        continue;
      EdgeRecord r;
      const bool restricted = m.rdt.dualCreaseHit(*e, r);
      if (restricted != (m.rdt.restrictedEdge(a, b) != nullptr))
        ++out.edges;
    }
  return out;
}

} // namespace isotet::testing
