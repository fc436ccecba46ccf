#include "RestrictedDelaunay.h"
#include "VertexRelocation.h"

#include "CachedSphere.h"
#include "ContainerOrder.h"
#include "RobustCircumcenter.h"

#include "isotet/SurfaceOracle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

namespace isotet::detail {

namespace {
/// The six edges of a cell, as pairs of its vertex indices.
constexpr int EdgeEnds[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

/// Bits of a fresh cell's summary (RestrictedDelaunay::summarizeFreshCells).
namespace CellFlags {
constexpr std::uint16_t Infinite = 1u << 10;
/// Edge e (EdgeEnds) stays unrestricted (staysUnrestricted).
constexpr std::uint16_t stays(int e) { return std::uint16_t(1u << e); }
/// Vertex i has restricted edges: a corner.
constexpr std::uint16_t corner(int i) { return std::uint16_t(1u << (6 + i)); }
} // namespace CellFlags

/// Edge e (EdgeEnds) of a fresh cell as edgeKey gives it, from the ids its summary keeps.
EdgeKey summaryEdgeKey(const std::array<int, 4>& ids, int e)
{
  return std::minmax(ids[EdgeEnds[e][0]], ids[EdgeEnds[e][1]]);
}

/// The corners of c (from its flags), appended to `corners`.
void addCorners(CellHandle c, std::uint16_t flags, std::vector<VertexHandle>& corners)
{
  for (int i = 0; i < 4; ++i)
    if (flags & CellFlags::corner(i))
      corners.push_back(c->vertex(i));
}

/// Each vertex once, by id.
void sortUniqueById(std::vector<VertexHandle>& vertices)
{
  std::sort(vertices.begin(), vertices.end(),
            [](VertexHandle a, VertexHandle b) { return a->info().id < b->info().id; });
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
}
} // namespace

RestrictedDelaunay::RestrictedDelaunay(Delaunay& tr, const SurfaceOracle& oracle, const InputComplex& complex)
  : Tr(tr)
  , Oracle(oracle)
  , DistanceToCreases(complex)
{
}

double RestrictedDelaunay::creaseDistance(VertexHandle v) const
{
  double& d = v->info().creaseDistance;
  if (d < 0)
    d = v->info().kind == VertexKind::Feature || v->info().kind == VertexKind::Crease
          ? 0.0
          : DistanceToCreases(toVec(v->point()));
  return d;
}

double RestrictedDelaunay::surfaceDistance(VertexHandle v) const
{
  double& d = v->info().surfaceDistance;
  if (d < 0)
    d = v->info().kind == VertexKind::Interior ? Oracle.closestOnSurface(toVec(v->point())).distance : 0.0;
  return d;
}

double RestrictedDelaunay::surfaceFreeRadius(CellHandle c, bool* unknown) const
{
  // The surface is at least d(v) from each vertex v, and the circumcenter is R from
  // them all: no surface point is nearer to it than max(d(v)) - R.
  const Vec3 center = toVec(c->info().circumcenter);
  const double radius = distance(center, toVec(c->vertex(0)->point()));
  double free = 0;
  for (int i = 0; i < 4; ++i)
    if (c->vertex(i)->info().kind == VertexKind::Interior)
    {
      const double known = c->vertex(i)->info().surfaceDistance;
      if (unknown && known < 0)
        *unknown = true;
      else
        free = std::max(free, (unknown ? known : surfaceDistance(c->vertex(i))) - radius);
    }
  return free;
}

void RestrictedDelaunay::computeCell(CellHandle c)
{
  CellInfo& info = c->info();
  info.valid = true;
  info.badnessToken = 0;
  if (Tr.is_infinite(c))
  {
    info.subdomain = 0;
    info.sphereSlackExp = NoSphereCertificate;
    return;
  }
  const Point &x0 = c->vertex(0)->point(), &x1 = c->vertex(1)->point(), &x2 = c->vertex(2)->point(),
              &x3 = c->vertex(3)->point();
  info.circumcenter = robustCircumcenter(x0, x1, x2, x3);
  certifySphere(info, x0, x1, x2, x3, info.circumcenter);
  info.subdomain = UnknownSubdomain; // resolveSubdomains decides, after the facets
}

void RestrictedDelaunay::resolveSubdomains(const std::vector<CellHandle>& fresh)
{
  // Across a facet whose dual segment (or ray) meets no surface both circumcenters lie
  // in the same sub-domain: the oracle's test is exact, any touching counts as a hit.
  // So most new cells inherit their sub-domain instead of casting a ray of their own.
  std::vector<CellHandle> stack;
  auto spreadFrom = [&](CellHandle seed) {
    stack.push_back(seed);
    while (!stack.empty())
    {
      const CellHandle c = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i)
      {
        const CellHandle n = c->neighbor(i);
        if (n->info().subdomain == UnknownSubdomain && !c->info().facets[i].restricted && !Tr.is_infinite(Facet(c, i)))
        {
          n->info().subdomain = c->info().subdomain;
          stack.push_back(n);
        }
      }
    }
  };
  for (CellHandle c : fresh)
    if (c->info().subdomain != UnknownSubdomain)
      spreadFrom(c);
  for (CellHandle c : fresh)
  {
    if (c->info().subdomain != UnknownSubdomain)
      continue;
    for (int i = 0; i < 4 && c->info().subdomain == UnknownSubdomain; ++i)
    {
      const CellHandle n = c->neighbor(i);
      if (n->info().subdomain != UnknownSubdomain && !c->info().facets[i].restricted && !Tr.is_infinite(Facet(c, i)))
        c->info().subdomain = n->info().subdomain;
    }
    if (c->info().subdomain == UnknownSubdomain)
      c->info().subdomain = Oracle.subdomainAt(toVec(c->info().circumcenter));
    spreadFrom(c);
  }
}

void RestrictedDelaunay::restrictSeparatingFacets(const std::vector<CellHandle>& fresh)
{
  for (CellHandle c : fresh)
    for (int i = 0; i < 4; ++i)
    {
      const CellHandle n = c->neighbor(i);
      FacetRecord& r = c->info().facets[i];
      if (r.restricted || c->info().subdomain == n->info().subdomain || Tr.is_infinite(Facet(c, i)))
        continue;
      // The circumcenters lie on different sides but no crossing was reported (two
      // sub-domains decided by separate ray casts around a grazing dual edge): the facet
      // still separates them.
      const auto v = facetVertices(c, i);
      Vec3 center = toVec(robustCircumcenter(v[0]->point(), v[1]->point(), v[2]->point()));
      // Three (nearly) collinear vertices, as moves on thin plates make: no circumcenter.
      if (!std::isfinite(center[0] + center[1] + center[2]))
        center = (1.0 / 3.0) * (toVec(v[0]->point()) + toVec(v[1]->point()) + toVec(v[2]->point()));
      const ClosestPoint cp = Oracle.closestOnSurface(center);
      r.restricted = true;
      r.surface = static_cast<int>(SurfacePoints.size());
      SurfacePoints.push_back({toPoint(cp.point), cp.feature});
      n->info().facets[n->index(c)] = r;
    }
}

std::optional<FacetSurfacePoint> RestrictedDelaunay::dualSurfacePoint(CellHandle c, int i) const
{
  if (Tr.is_infinite(Facet(c, i)))
    return std::nullopt;
  const CellHandle n = c->neighbor(i);
  const auto v = facetVertices(c, i);
  const Point& a = v[0]->point();
  const Point& b = v[1]->point();
  const Point& d = v[2]->point();
  std::vector<SurfaceHit> hits;
  const bool cInfinite = Tr.is_infinite(c), nInfinite = Tr.is_infinite(n);
  if (!cInfinite && !nInfinite)
  {
    // Deep inside (or outside), the surface-free balls around both circumcenters
    // cover the dual segment, which then meets nothing: most segments of a move's
    // cells are decided without a query. The margin keeps grazing cases exact.
    // The cached distances decide first: a new vertex's distance (a closest-point
    // query) is asked for only when they leave the segment uncovered.
    const Vec3 from = toVec(c->info().circumcenter), to = toVec(n->info().circumcenter);
    const double length = distance(from, to) * (1 + 1e-6) + 1e-12;
    bool unknown = false;
    double free = surfaceFreeRadius(c, &unknown) + surfaceFreeRadius(n, &unknown);
    if (free <= length && unknown)
      free = surfaceFreeRadius(c) + surfaceFreeRadius(n);
    if (free <= length)
      hits = Oracle.segmentIntersections(from, to);
  }
  else
  {
    // On the convex hull the dual is a ray leaving the finite cell through the facet.
    const CellHandle inside = cInfinite ? n : c;
    const int opposite = cInfinite ? n->index(c) : i;
    Vec3 normal = cross(toVec(b) - toVec(a), toVec(d) - toVec(a));
    if (dot(normal, toVec(inside->vertex(opposite)->point()) - toVec(a)) > 0)
      normal = -1.0 * normal;
    hits = Oracle.rayIntersections(toVec(inside->info().circumcenter), normal);
  }
  // Farthest intersection from the facet's circumcenter (= from its plane, as the
  // dual edge is perpendicular to it): the one realizing the approximation error.
  // Most dual edges meet no surface: no circumcenter needed.
  if (hits.empty())
    return std::nullopt;
  const Vec3 center = toVec(robustCircumcenter(a, b, d));
  const SurfaceHit* best = nullptr;
  double bestDistance = -1;
  for (const SurfaceHit& h : hits)
  {
    const double dd = distance(h.point, center);
    if (dd > bestDistance)
    {
      bestDistance = dd;
      best = &h;
    }
  }
  return FacetSurfacePoint{toPoint(best->point), best->patch};
}

void RestrictedDelaunay::storeFacet(CellHandle c, int i, const std::optional<FacetSurfacePoint>& hit)
{
  FacetRecord r;
  r.epoch = Epoch;
  if (hit)
  {
    r.restricted = true;
    r.surface = static_cast<int>(SurfacePoints.size());
    SurfacePoints.push_back(*hit);
  }
  const CellHandle n = c->neighbor(i);
  c->info().facets[i] = r;
  n->info().facets[n->index(c)] = r;
}

void RestrictedDelaunay::compactSurfacePoints()
{
  if (Trial || SurfacePoints.size() <= 2 * SurfacePointsKept + 4096)
    return;
  // Both records of a facet name the same entry: the first one met moves it.
  std::vector<int> moved(SurfacePoints.size(), -1);
  std::vector<FacetSurfacePoint> kept;
  for (auto c = Tr.all_cells_begin(); c != Tr.all_cells_end(); ++c)
    for (FacetRecord& r : c->info().facets)
      if (r.restricted)
      {
        int& to = moved[r.surface];
        if (to < 0)
        {
          to = static_cast<int>(kept.size());
          kept.push_back(SurfacePoints[r.surface]);
        }
        r.surface = to;
      }
  SurfacePoints = std::move(kept);
  SurfacePointsKept = SurfacePoints.size();
  ++SurfacePointCompactions;
}

bool RestrictedDelaunay::dualCreaseHit(const Edge& e, EdgeRecord& out) const
{
  const VertexHandle a = e.first->vertex(e.second), b = e.first->vertex(e.third);
  const Vec3 pa = toVec(a->point());
  // Called for every dirty edge, from each worker thread: keep one buffer per thread.
  thread_local std::vector<Vec3> polygon;
  polygon.clear();
  double farthest = 0; // largest circumradius of the incident cells
  auto circulator = Tr.incident_cells(e);
  const auto done = circulator;
  do
  {
    if (Tr.is_infinite(circulator))
      return false;
    polygon.push_back(toVec(circulator->info().circumcenter));
    farthest = std::max(farthest, distance(polygon.back(), pa));
  } while (++circulator != done);

  // A crease point x on the dual face is as far from a and b as from its nearest
  // vertices, and |x - a| is convex over the face, so at most the largest circumradius:
  // endpoints farther than that from every crease rule the edge out without a query.
  if (creaseDistance(a) > farthest || creaseDistance(b) > farthest)
    return false;
  const std::vector<CreaseHit> hits = Oracle.polygonCreaseIntersections(polygon);
  if (hits.empty())
    return false;
  const Vec3 midpoint = 0.5 * (toVec(a->point()) + toVec(b->point()));
  const CreaseHit* best = &hits.front();
  for (const CreaseHit& h : hits)
    if (distance(h.point, midpoint) > distance(best->point, midpoint))
      best = &h;
  out.a = a;
  out.b = b;
  out.creasePoint = toPoint(best->point);
  out.crease = best->crease;
  return true;
}

void RestrictedDelaunay::raiseStarRadii(const std::vector<CellHandle>& fresh)
{
  // Every new cell passes through here once (from recompute or completeTrialMove), and
  // an undone trial's cells come back with the records they had: raising the bound
  // here keeps it a bound for every cell that exists.
  for (CellHandle c : fresh)
  {
    const bool infinite = Tr.is_infinite(c);
    const Vec3 center = toVec(c->info().circumcenter);
    for (int i = 0; i < 4; ++i)
    {
      const VertexHandle v = c->vertex(i);
      if (Tr.is_infinite(v))
        continue;
      // The same expression as dualCreaseHit's, so that the bound holds to the last bit.
      const double r = infinite ? std::numeric_limits<double>::infinity() : distance(center, toVec(v->point()));
      double& bound = v->info().starRadius;
      bound = std::isnan(r) ? std::numeric_limits<double>::infinity() : std::max(bound, r);
    }
  }
}

namespace {
// b's distances to the circumcenters round apart from a's (dualCreaseHit measures from a).
constexpr double StarRadiusMargin = 1 + 1e-9;
} // namespace

bool RestrictedDelaunay::creaseOutOfReach(const Edge& e) const
{
  // dualCreaseHit's first test with each endpoint's star radius for the edge's largest
  // circumradius (its cells are in both stars): decided without touching those cells.
  auto outOfReach = [&](VertexHandle v) {
    const double radius = v->info().starRadius;
    return radius < std::numeric_limits<double>::infinity() && creaseDistance(v) > radius * StarRadiusMargin;
  };
  return outOfReach(e.first->vertex(e.second)) || outOfReach(e.first->vertex(e.third));
}

bool RestrictedDelaunay::staysUnrestricted(VertexHandle a, VertexHandle b) const
{
  // Read-only: a distance not yet known counts as near (the parallel test asks for it).
  auto outOfReach = [](VertexHandle v) {
    const VertexInfo& info = v->info();
    return info.creaseDistance >= 0 && info.starRadius < std::numeric_limits<double>::infinity() &&
           info.creaseDistance > info.starRadius * StarRadiusMargin;
  };
  return (a->info().restrictedEdges == 0 || b->info().restrictedEdges == 0) && (outOfReach(a) || outOfReach(b));
}

void RestrictedDelaunay::countIncident(const EdgeRecord& e, int change)
{
  e.a->info().restrictedEdges += change;
  e.b->info().restrictedEdges += change;
}

std::map<EdgeKey, EdgeRecord>::iterator RestrictedDelaunay::forget(std::map<EdgeKey, EdgeRecord>::iterator it)
{
  if (it == Edges.end())
    return it;
  if (Trial)
    Trial->edges.push_back({it->first, it->second});
  countIncident(it->second, -1);
  return Edges.erase(it);
}

void RestrictedDelaunay::keepEdge(const EdgeKey& key, const EdgeRecord& record)
{
  const auto [it, added] = Edges.emplace(key, record);
  if (Trial)
    Trial->edges.push_back({key, added ? std::optional<EdgeRecord>() : std::optional<EdgeRecord>(it->second)});
  if (added)
    countIncident(record, +1);
  else
    it->second = record;
}

void RestrictedDelaunay::update()
{
  std::vector<CellHandle> fresh;
  if (KnownVertices > 0 && Tr.number_of_vertices() == KnownVertices + NotedInsertions)
  {
    fresh = pendingCells();
    ++IncrementalUpdates;
  }
  else
  {
    for (auto c = Tr.all_cells_begin(); c != Tr.all_cells_end(); ++c)
      if (!c->info().valid)
        fresh.push_back(c);
    ++ScanningUpdates;
  }
  Pending.clear();
  NotedInsertions = 0;
  KnownVertices = Tr.number_of_vertices();
  recompute(fresh);
}

std::vector<CellHandle> RestrictedDelaunay::pendingCells() const
{
  std::vector<CellHandle> cells, star;
  for (VertexHandle v : Pending)
  {
    star.clear();
    Tr.incident_cells(v, std::back_inserter(star));
    for (CellHandle c : star)
      if (!c->info().valid)
        cells.push_back(c);
  }
  sortInContainerOrder(Tr.tds().cells(), cells);
  return cells;
}

void RestrictedDelaunay::setThreads(int threads)
{
  if (threads != Pool.threads() || threads <= 0)
    Pool = WorkerPool(threads);
}

void RestrictedDelaunay::cacheVertexDistances(const std::vector<CellHandle>& fresh, bool creases)
{
  // The parallel loops below read these caches; filling them first (each vertex once)
  // keeps the loops free of writes to shared vertices.
  // A facet's test reads the vertices of the cells on both its sides.
  std::vector<VertexHandle> vertices;
  auto add = [&](CellHandle c) {
    for (int i = 0; i < 4; ++i)
    {
      const VertexHandle v = c->vertex(i);
      if (Tr.is_infinite(v))
        continue;
      const VertexInfo& info = v->info();
      if ((info.kind == VertexKind::Interior && info.surfaceDistance < 0) || (creases && info.creaseDistance < 0))
        vertices.push_back(v);
    }
  };
  for (CellHandle c : fresh)
  {
    add(c);
    for (int i = 0; i < 4; ++i)
      add(c->neighbor(i));
  }
  std::sort(vertices.begin(), vertices.end(), [](VertexHandle a, VertexHandle b) { return a->info().id < b->info().id; });
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  Pool.forEach(vertices.size(), [&](size_t k) {
    surfaceDistance(vertices[k]);
    if (creases)
      creaseDistance(vertices[k]);
  });
}

void RestrictedDelaunay::recompute(const std::vector<CellHandle>& fresh)
{
  if (fresh.empty())
    return;
  compactSurfacePoints();
  beginRound();
  Pool.forEach(fresh.size(), [&](size_t k) { computeCell(fresh[k]); });
  recomputeFacetsAndEdges(fresh);
}

void RestrictedDelaunay::forgetMeshTetFlags(const std::vector<CellHandle>& cells)
{
  for (CellHandle c : cells)
    for (int i = 0; i < 4; ++i)
      c->vertex(i)->info().meshTet = -1;
}

void RestrictedDelaunay::recomputeFacetsAndEdges(const std::vector<CellHandle>& fresh)
{
  forgetMeshTetFlags(fresh); // their sub-domains are decided below
  // Each facet once, from the first fresh cell that has it (as a serial loop would).
  std::vector<Facet>& facets = Scratch.facets;
  facets.clear();
  for (CellHandle c : fresh)
    for (int i = 0; i < 4; ++i)
      if (claimFacet(c, i))
        facets.emplace_back(c, i);
  // A cell has 4 facets and 6 edges: no loop below runs in parallel unless this one could.
  if (Pool.parallel(6 * fresh.size()))
    cacheVertexDistances(fresh, DistanceToCreases.hasCreases());
  std::vector<std::optional<FacetSurfacePoint>>& hits = Scratch.facetHits;
  hits.assign(facets.size(), std::nullopt);
  Pool.forEach(facets.size(), [&](size_t k) { hits[k] = dualSurfacePoint(facets[k].first, facets[k].second); });
  for (size_t k = 0; k < facets.size(); ++k)
    storeFacet(facets[k].first, facets[k].second, hits[k]);
  resolveSubdomains(fresh);
  restrictSeparatingFacets(fresh);
  if (!DistanceToCreases.hasCreases())
    return;

  raiseStarRadii(fresh);
  if (DeferringEdges)
  {
    ++EdgeMoves;
    for (size_t k = 0; k < fresh.size(); ++k)
    {
      fresh[k]->info().edgeMove = EdgeMoves;
      fresh[k]->info().edgeMoveOrder = static_cast<unsigned>(k);
      EdgesPending.push_back({fresh[k], fresh[k]->time_stamp()});
    }
    return;
  }
  updateCreaseEdges(fresh);
}

void RestrictedDelaunay::deferCreaseEdges()
{
  if (DeferringEdges)
    throw std::logic_error("RestrictedDelaunay::deferCreaseEdges while already deferring");
  DeferringEdges = true;
  EdgesPending.clear();
  FirstDeferredMove = EdgeMoves + 1;
}

void RestrictedDelaunay::updateDeferredCreaseEdges()
{
  if (!DeferringEdges)
    throw std::logic_error("RestrictedDelaunay::updateDeferredCreaseEdges without deferCreaseEdges");
  if (Trial)
    throw std::logic_error("RestrictedDelaunay::updateDeferredCreaseEdges during a trial move");
  DeferringEdges = false;
  // The cells made since that are still alive, each once. They cover every cell made
  // and destroyed in between, so their edges are all the edges whose Voronoi faces
  // changed, and their vertices the ends of every edge that went. A cell an undone
  // trial rewrote in place is back as it was before: unless a kept move made it, its
  // edges did not change (and recomputing them from another cell could change a bit).
  std::vector<CellHandle> cells;
  cells.reserve(EdgesPending.size());
  const auto& container = Tr.tds().cells();
  for (const auto& [c, stamp] : EdgesPending)
    if (container.is_used(c) && c->time_stamp() == stamp && c->info().edgeMove >= FirstDeferredMove)
      cells.push_back(c);
  // Its memory too (a pass's cells, 16 bytes each): the update below holds its own
  // summaries of them, and a pass refills the list at a fraction of its cost.
  std::vector<std::pair<CellHandle, std::size_t>>().swap(EdgesPending);
  // The last move first, each move's cells in its order: an edge is then met first in
  // the cell that the last move around it would have circulated it from, and its crease
  // point comes out to the bit as that move would have left it (the point of a fan
  // triangle through the first cell's circumcenter). The time stamp settles the rest, so
  // that a cell noted twice sorts next to itself.
  std::sort(cells.begin(), cells.end(), [](CellHandle a, CellHandle b) {
    const CellInfo &x = a->info(), &y = b->info();
    if (x.edgeMove != y.edgeMove)
      return x.edgeMove > y.edgeMove;
    if (x.edgeMoveOrder != y.edgeMoveOrder)
      return x.edgeMoveOrder < y.edgeMoveOrder;
    return a->time_stamp() < b->time_stamp();
  });
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  // Only a mesh with creases notes cells (recomputeFacetsAndEdges returns before).
  if (!cells.empty())
    updateCreaseEdges(cells);
}

RestrictedDelaunay::FreshCellSummary RestrictedDelaunay::summarizeFreshCells(const std::vector<CellHandle>& fresh) const
{
  FreshCellSummary summary;
  std::vector<std::array<int, 4>>& ids = summary.ids;
  std::vector<std::uint16_t>& flags = summary.flags;
  ids.resize(fresh.size());
  flags.resize(fresh.size());
  // Read-only on the mesh (staysUnrestricted takes unknown distances as near): each
  // index writes its own entries.
  Pool.forEach(fresh.size(), [&](size_t k) {
    const CellHandle c = fresh[k];
    if (Tr.is_infinite(c))
    {
      flags[k] = CellFlags::Infinite;
      return;
    }
    std::uint16_t f = 0;
    for (int i = 0; i < 4; ++i)
    {
      const VertexInfo& info = c->vertex(i)->info();
      ids[k][i] = info.id;
      if (info.restrictedEdges > 0)
        f |= CellFlags::corner(i);
    }
    for (int e = 0; e < 6; ++e)
      if (staysUnrestricted(c->vertex(EdgeEnds[e][0]), c->vertex(EdgeEnds[e][1])))
        f |= CellFlags::stays(e);
    flags[k] = f;
  });
  return summary;
}

std::vector<std::pair<int, int>> RestrictedDelaunay::edgeKeyRanges(const FreshCellSummary& summary) const
{
  const std::vector<std::array<int, 4>>& ids = summary.ids;
  const std::vector<std::uint16_t>& flags = summary.flags;
  const std::pair<int, int> everything{std::numeric_limits<int>::min(), std::numeric_limits<int>::max()};
  if (6 * ids.size() <= MostEdgeOccurrences)
    return {everything};
  // A histogram of the edges' lower ids, in at most 65536 buckets of ids, split where a
  // range would pass the bound (a bucket holds the edges of a few vertices).
  int lowest = std::numeric_limits<int>::max(), highest = std::numeric_limits<int>::min();
  for (size_t k = 0; k < ids.size(); ++k)
    if (!(flags[k] & CellFlags::Infinite))
      for (int i = 0; i < 4; ++i)
      {
        lowest = std::min(lowest, ids[k][i]);
        highest = std::max(highest, ids[k][i]);
      }
  if (lowest > highest)
    return {everything};
  int shift = 0;
  while (((static_cast<std::int64_t>(highest) - lowest) >> shift) >= 65536)
    ++shift;
  std::vector<size_t> counts(((static_cast<std::int64_t>(highest) - lowest) >> shift) + 1, 0);
  for (size_t k = 0; k < ids.size(); ++k)
    if (!(flags[k] & CellFlags::Infinite))
      for (int e = 0; e < 6; ++e)
        ++counts[(static_cast<std::int64_t>(summaryEdgeKey(ids[k], e).first) - lowest) >> shift];
  std::vector<std::pair<int, int>> ranges;
  int from = std::numeric_limits<int>::min();
  size_t inRange = 0;
  for (size_t b = 0; b < counts.size(); ++b)
  {
    if (inRange > 0 && inRange + counts[b] > MostEdgeOccurrences)
    {
      const int to = static_cast<int>(lowest + (static_cast<std::int64_t>(b) << shift));
      ranges.push_back({from, to});
      from = to;
      inRange = 0;
    }
    inRange += counts[b];
  }
  ranges.push_back({from, std::numeric_limits<int>::max()});
  return ranges;
}

void RestrictedDelaunay::updateCreaseEdges(const std::vector<CellHandle>& fresh)
{
  // A Voronoi face changes only when one of the edge's incident cells is new, so the
  // new cells' edges are the dirty ones. Any edge may be restricted (a surface vertex
  // next to a crease often owns part of it); the star radii and dualCreaseHit rule most
  // out cheaply.
  // After an optimizer pass the fresh cells are most of the mesh, and sorting their
  // edges at once held 192 bytes per cell, the full pipeline's peak: the edges are then
  // taken by ranges of their lower vertex id. An edge's outcome depends on the mesh
  // alone, and the edges that went are found among those of the same lower id, so the
  // ranges one after the other leave what the whole at once would.
  std::vector<VertexHandle>& corners = Scratch.corners; // vertices of fresh cells with restricted edges
  corners.clear();
  const FreshCellSummary summary = summarizeFreshCells(fresh);
  const std::vector<std::array<int, 4>>& ids = summary.ids;
  const std::vector<std::uint16_t>& flags = summary.flags;
  const std::vector<std::pair<int, int>> ranges = edgeKeyRanges(summary);
  if (ranges.size() == 1)
  {
    updateCreaseEdgesFrom(fresh, summary, nullptr, ranges[0].first, ranges[0].second, true);
    return;
  }
  ++SplitEdgeUpdates;
  // One pass lists each range's cells (in the fresh order), so that a range visits its
  // own cells only: a pass over all of them per range, at random places in memory, made
  // the full pipeline at 1.15 M tets 1.18x slower. The same pass collects the corners.
  std::vector<std::vector<std::uint32_t>> members(ranges.size());
  for (size_t k = 0; k < fresh.size(); ++k)
  {
    if (flags[k] & CellFlags::Infinite)
      continue;
    addCorners(fresh[k], flags[k], corners);
    for (int e = 0; e < 6; ++e)
    {
      const int lower = summaryEdgeKey(ids[k], e).first;
      const size_t r = std::upper_bound(ranges.begin(), ranges.end(), lower,
                                        [](int id, const std::pair<int, int>& range) { return id < range.first; }) -
                       ranges.begin() - 1;
      if (members[r].empty() || members[r].back() != k)
        members[r].push_back(static_cast<std::uint32_t>(k));
    }
  }
  sortUniqueById(corners);
  for (size_t r = 0; r < ranges.size(); ++r)
    updateCreaseEdgesFrom(fresh, summary, &members[r], ranges[r].first, ranges[r].second, false);
}

void RestrictedDelaunay::updateCreaseEdgesFrom(const std::vector<CellHandle>& fresh, const FreshCellSummary& summary,
                                               const std::vector<std::uint32_t>* cells, int from, int to,
                                               bool collectCorners)
{
  // Each edge once, as met first in the fresh cells' order (its circulation starts
  // there), sorted by key: the keys packed in 64 bits with the meeting order to break
  // ties sort like a stable sort of the edges, at a fraction of its cost.
  auto ordered = [](int id) { return static_cast<std::uint32_t>(id) ^ 0x80000000u; }; // keeps int order
  auto unpacked = [](std::uint64_t packed) { // the key back, without loading the cell's vertices again
    return EdgeKey(static_cast<int>(static_cast<std::uint32_t>(packed >> 32) ^ 0x80000000u),
                   static_cast<int>(static_cast<std::uint32_t>(packed) ^ 0x80000000u));
  };
  const bool everything = from == std::numeric_limits<int>::min() && to == std::numeric_limits<int>::max();
  auto& occurrences = Scratch.occurrences; // {packed key, fresh cell index * 6 + edge index}
  occurrences.clear();
  occurrences.reserve(everything ? 6 * fresh.size() : MostEdgeOccurrences);
  std::vector<VertexHandle>& corners = Scratch.corners;
  const std::vector<std::array<int, 4>>& ids = summary.ids;
  const std::vector<std::uint16_t>& flags = summary.flags;
  const size_t visited = cells ? cells->size() : fresh.size();
  for (size_t m = 0; m < visited; ++m)
  {
    const size_t k = cells ? (*cells)[m] : m;
    if (flags[k] & CellFlags::Infinite)
      continue;
    if (collectCorners)
      addCorners(fresh[k], flags[k], corners);
    for (int e = 0; e < 6; ++e)
    {
      // Most edges (three in four, on fandisk): the same for all its occurrences, so an
      // edge kept is met first where it was before. Judged before the first range
      // changes any count: an edge it leaves out is not restricted, and would be found
      // not to be (its dual face out of reach), so a later judgement changes nothing.
      if (flags[k] & CellFlags::stays(e))
        continue;
      const EdgeKey key = summaryEdgeKey(ids[k], e);
      if (everything || (key.first >= from && key.first < to))
        occurrences.push_back({(std::uint64_t(ordered(key.first)) << 32) | ordered(key.second),
                               static_cast<std::uint32_t>(6 * k + e)});
    }
  }
  sortByKeyThenPosition(occurrences, Scratch.sortBuffer);
  std::vector<std::pair<EdgeKey, Edge>>& dirty = Scratch.dirty;
  dirty.clear();
  dirty.reserve(occurrences.size() / 3);
  for (size_t k = 0; k < occurrences.size(); ++k)
  {
    if (k > 0 && occurrences[k].first == occurrences[k - 1].first)
      continue;
    const int* ends = EdgeEnds[occurrences[k].second % 6];
    dirty.emplace_back(unpacked(occurrences[k].first), Edge(fresh[occurrences[k].second / 6], ends[0], ends[1]));
  }
  auto byKey = [](const std::pair<EdgeKey, Edge>& x, const std::pair<EdgeKey, Edge>& y) { return x.first < y.first; };

  // An edge that disappeared belonged to a destroyed cell, whose place new cells took:
  // both its endpoints are vertices of fresh cells. Checking the restricted edges
  // between those vertices (before the dirty ones change the counts) finds them all.
  if (collectCorners)
    sortUniqueById(corners);
  // Each such edge is found once, from its endpoint of the lower id, among the
  // restricted edges (a map by sorted ids) that start there; this range's lower ids.
  std::vector<int> cornerIds;
  for (VertexHandle v : corners)
    cornerIds.push_back(v->info().id);
  const size_t firstCorner = std::lower_bound(cornerIds.begin(), cornerIds.end(), from) - cornerIds.begin();
  std::vector<EdgeKey> gone;
  for (size_t i = firstCorner; i < corners.size() && (everything || cornerIds[i] < to); ++i)
    for (auto it = Edges.lower_bound({cornerIds[i], std::numeric_limits<int>::min()});
         it != Edges.end() && it->first.first == cornerIds[i]; ++it)
    {
      const EdgeKey& key = it->first;
      const auto j = std::lower_bound(cornerIds.begin(), cornerIds.end(), key.second);
      if (j == cornerIds.end() || *j != key.second ||
          std::binary_search(dirty.begin(), dirty.end(), std::make_pair(key, Edge()), byKey))
        continue;
      CellHandle c;
      int a, b;
      if (!Tr.is_edge(corners[i], corners[j - cornerIds.begin()], c, a, b))
        gone.push_back(key);
    }
  for (const EdgeKey& key : gone)
    forget(Edges.find(key));

  // Most dirty edges are out of every crease's reach (a fifth are not, on fandisk): the
  // records, 48 bytes each, are made for the others only. After an optimizer pass the
  // dirty edges are those of most cells, and a record for each made that pass's update
  // the run's peak.
  std::vector<char>& restricted = Scratch.restricted;
  restricted.assign(dirty.size(), 0);
  Pool.forEach(dirty.size(), [&](size_t k) { restricted[k] = !creaseOutOfReach(dirty[k].second); });
  std::vector<std::uint32_t>& inReach = Scratch.inReach;
  inReach.clear();
  for (size_t k = 0; k < dirty.size(); ++k)
    if (restricted[k])
      inReach.push_back(static_cast<std::uint32_t>(k));
  std::vector<EdgeRecord>& records = Scratch.records; // records[j] for dirty[inReach[j]]
  records.assign(inReach.size(), EdgeRecord());
  Pool.forEach(inReach.size(), [&](size_t j) {
    restricted[inReach[j]] = dualCreaseHit(dirty[inReach[j]].second, records[j]);
  });
  for (size_t k = 0, j = 0; k < dirty.size(); ++k)
  {
    const bool reached = j < inReach.size() && inReach[j] == k; // then records[j] is its record
    if (restricted[k]) // only a reached edge
      keepEdge(dirty[k].first, records[j]);
    else
      forget(Edges.find(dirty[k].first));
    if (reached)
      ++j;
  }
}

bool RestrictedDelaunay::starStaysDelaunay(VertexHandle v, const Point& p, std::vector<CellHandle>* starOut) const
{
  // Every cell of the star must stay positively oriented with v at p, and no neighbour
  // across any of its facets may have its opposite vertex inside or on the moved sphere:
  // local Delaunay on every facet touching the star means Delaunay everywhere.
  thread_local std::vector<CellHandle> buffer;
  std::vector<CellHandle>& star = starOut ? *starOut : buffer;
  star.clear();
  Tr.incident_cells(v, std::back_inserter(star));
  for (CellHandle c : star)
  {
    if (Tr.is_infinite(c))
      return false;
    std::array<const Point*, 4> q;
    for (int i = 0; i < 4; ++i)
      q[i] = c->vertex(i) == v ? &p : &c->vertex(i)->point();
    if (CGAL::orientation(*q[0], *q[1], *q[2], *q[3]) != CGAL::POSITIVE)
      return false;
    for (int i = 0; i < 4; ++i)
    {
      const CellHandle n = c->neighbor(i);
      if (Tr.is_infinite(n))
        continue; // the convex hull is the far corners' and never moves
      // A facet through v lies between two cells of the star: the exact test gives the
      // same answer from either side, so it is made from the one of the lower address.
      if (c->vertex(i) != v && n < c)
        continue;
      // The facet opposite v borders a cell that stays: the test is symmetric (o outside
      // the moved sphere exactly when p is outside n's), and n's cached sphere answers
      // most of them without the predicate.
      if (c->vertex(i) == v)
      {
        const int side = cachedSideOfSphere(n->info(), p);
        if (side > 0)
          continue;
        if (side < 0)
          return false;
      }
      const VertexHandle opposite = n->vertex(n->index(c));
      const Point& o = opposite == v ? p : opposite->point();
      // Cospherical counts as a change: CGAL breaks such ties by a symbolic perturbation
      // that setting the point in place would not follow, and a later removal near a
      // triangulation that disagrees with its own perturbation fails.
      if (CGAL::side_of_oriented_sphere(*q[0], *q[1], *q[2], *q[3], o) != CGAL::ON_NEGATIVE_SIDE)
        return false;
    }
  }
  return true;
}

namespace {
/// The caches of a vertex moved by `moved` to become of `kind`: lower bounds or unknown.
void lowerDistancesAfterMove(VertexInfo& info, VertexKind kind, double moved)
{
  // The cached distances only decide which oracle queries can be skipped, so a lower
  // bound serves as well as the distance: it can only send more queries, whose answers
  // are exact. A vertex that moves by less than half its distance keeps the old one
  // less the move (distances are 1-Lipschitz), sparing a query per move; after a
  // longer move, or a change to a kind whose distance is 0, the next use asks again.
  auto lowered = [moved](double d) { return d > 0 && moved <= 0.5 * d ? d - moved : -1.0; };
  info.creaseDistance = kind == VertexKind::Feature || kind == VertexKind::Crease ? -1.0 : lowered(info.creaseDistance);
  info.surfaceDistance =
    kind == VertexKind::Interior && info.kind == VertexKind::Interior ? lowered(info.surfaceDistance) : -1.0;
}
} // namespace

bool RestrictedDelaunay::relocate(VertexHandle v, const Point& p, VertexKind kind, int index,
                                  std::vector<CellHandle>& fresh, bool* inPlace)
{
  if (!std::isfinite(p.x() + p.y() + p.z()))
    return false;
  const size_t first = fresh.size();
  const Vec3 from = toVec(v->point());
  thread_local std::vector<CellHandle> star;
  if (starStaysDelaunay(v, p, &star))
  {
    v->set_point(p);
    ++InPlaceMoves;
    fresh.insert(fresh.end(), star.begin(), star.end());
    if (inPlace)
      *inPlace = true;
  }
  else
  {
    if (inPlace)
      *inPlace = false;
    if (!relocateVertex(Tr, v, p, fresh))
      return false;
    // Creation order keeps runs reproducible (the link's cells come in its own order).
    std::sort(fresh.begin() + first, fresh.end(),
              [](CellHandle a, CellHandle b) { return a->time_stamp() < b->time_stamp(); });
  }
  lowerDistancesAfterMove(v->info(), kind, distance(from, toVec(p)));
  v->info().starRadius = 0; // its whole new star is among the fresh cells
  v->info().kind = kind;
  v->info().index = index;
  for (auto it = fresh.begin() + first; it != fresh.end(); ++it)
    (*it)->info().valid = false;
  return true;
}

bool RestrictedDelaunay::moveVertex(VertexHandle v, const Point& p, VertexKind kind, int index,
                                    std::vector<CellHandle>* touched)
{
  std::vector<CellHandle> fresh;
  if (!relocate(v, p, kind, index, fresh))
    return false;
  recompute(fresh);
  if (touched)
    *touched = std::move(fresh);
  return true;
}

std::vector<CellHandle> RestrictedDelaunay::cellsDestroyedByMove(VertexHandle v, const Point& p,
                                                                 std::vector<Facet>* boundary) const
{
  // v's star and the cells whose circumsphere holds the new point (CGAL inserts it,
  // then removes v); the new cells fill the same region. An in-place move keeps the
  // star's cells but rewrites them all.
  std::vector<CellHandle> region;
  Tr.incident_cells(v, std::back_inserter(region));
  Delaunay::Locate_type lt;
  int li, lj;
  const CellHandle start = Tr.locate(p, lt, li, lj, v->cell());
  if (lt != Delaunay::VERTEX)
  {
    if (boundary)
      Tr.find_conflicts(p, start, std::back_inserter(*boundary), std::back_inserter(region));
    else
      Tr.find_conflicts(p, start, CGAL::Emptyset_iterator(), std::back_inserter(region));
  }
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  return region;
}

bool RestrictedDelaunay::trialRelocate(VertexHandle v, const Point& p, VertexKind kind, int index,
                                       const std::vector<CellHandle>& region, std::vector<CellHandle>* touched)
{
  if (Trial)
    throw std::logic_error("RestrictedDelaunay::trialMove before the last trial was undone or kept");
  auto trial = std::make_unique<TrialState>();
  trial->vertex = v;
  trial->from = v->point();
  trial->kind = v->info().kind;
  trial->index = v->info().index;
  trial->creaseDistance = v->info().creaseDistance;
  trial->surfaceDistance = v->info().surfaceDistance;
  trial->starRadius = v->info().starRadius;
  trial->surfacePoints = SurfacePoints.size();
  std::vector<CellHandle> cells = region;
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  trial->cells.resize(cells.size());
  for (size_t k = 0; k < cells.size(); ++k)
  {
    const CellHandle c = cells[k];
    SavedCell& s = trial->cells[k];
    s.cell = c;
    s.info = c->info();
    for (int i = 0; i < 4; ++i)
    {
      s.vertices[i] = c->vertex(i);
      const CellHandle n = c->neighbor(i);
      const auto at = std::lower_bound(cells.begin(), cells.end(), n);
      if (at != cells.end() && *at == n)
      {
        s.inner[i] = static_cast<int>(at - cells.begin());
        s.outerIndex[i] = -1;
      }
      else
      {
        s.inner[i] = -1;
        s.outer[i] = n;
        s.outerIndex[i] = n->index(c);
      }
    }
  }
  Trial = std::move(trial);
  std::vector<CellHandle> fresh;
  if (!relocate(v, p, kind, index, fresh, &Trial->inPlace))
  {
    Trial.reset();
    return false;
  }
  Trial->fresh = fresh;
  if (touched)
    *touched = std::move(fresh);
  return true;
}

bool RestrictedDelaunay::trialMove(VertexHandle v, const Point& p, VertexKind kind, int index,
                                   const std::vector<CellHandle>& region, std::vector<CellHandle>* touched)
{
  std::vector<CellHandle> fresh;
  if (!trialRelocate(v, p, kind, index, region, &fresh))
    return false;
  completeTrialMove(fresh);
  if (touched)
    *touched = std::move(fresh);
  return true;
}

void RestrictedDelaunay::completeTrialMove(const std::vector<CellHandle>& fresh)
{
  if (!Trial)
    throw std::logic_error("RestrictedDelaunay::completeTrialMove without a trial move");
  if (!Trial->facetsAroundComputed)
    recompute(fresh);
  else if (!fresh.empty())
    recomputeFacetsAndEdges(fresh); // same epoch: the facets already computed are skipped
}

void RestrictedDelaunay::computeTrialFacetsAround(const std::vector<CellHandle>& fresh)
{
  if (!Trial || Trial->facetsAroundComputed)
    throw std::logic_error("RestrictedDelaunay::computeTrialFacetsAround without a fresh relocated trial");
  Trial->facetsAroundComputed = true;
  if (fresh.empty())
    return;
  beginRound();
  for (CellHandle c : fresh)
    computeCell(c);
  // Both sides of a facet through the vertex are cells of its new star, all fresh.
  const VertexHandle v = Trial->vertex;
  for (CellHandle c : fresh)
  {
    if (!c->has_vertex(v))
      continue; // a cell filling the hole v left
    for (int i = 0; i < 4; ++i)
      if (c->vertex(i) != v && claimFacet(c, i))
        storeFacet(c, i, dualSurfacePoint(c, i));
  }
}

bool RestrictedDelaunay::claimFacet(CellHandle c, int i)
{
  if (c->info().facets[i].epoch == Epoch)
    return false;
  c->info().facets[i].epoch = Epoch;
  c->neighbor(i)->info().facets[c->neighbor(i)->index(c)].epoch = Epoch;
  return true;
}

template <class KnownNear>
int RestrictedDelaunay::subdomainByFreeBalls(VertexHandle moved, const std::array<VertexHandle, 4>& vertices,
                                             const std::array<Point, 4>& points, KnownNear&& knownNear) const
{
  // A move's new cells are judged before and after it is made, listed in different
  // orders: in id order the circumcenter is the same to the last bit.
  const std::array<int, 4> order = orderById(vertices);
  const Vec3 center =
    toVec(robustCircumcenter(points[order[0]], points[order[1]], points[order[2]], points[order[3]]));
  const double radius = distance(center, toVec(points[order[0]]));
  // An interior vertex u at distance d(u) from the surface: a circumcenter nearer to u
  // than that lies on u's side of the surface. A cell of u from before the move whose
  // circumcenter is as near tells which side (sub-domain) that is.
  const double margin = 1 - 1e-9;
  for (int i = 0; i < 4; ++i)
  {
    const VertexHandle u = vertices[order[i]];
    if (u == moved || u->info().kind != VertexKind::Interior)
      continue;
    const double freeRadius = margin * surfaceDistance(u);
    if (!(radius < freeRadius))
      continue;
    const int known = knownNear(u, freeRadius);
    if (known != UnknownSubdomain)
      return known;
  }
  // Otherwise the oracle's inside test, as resolveSubdomains would cast for a cell with
  // no decided neighbour.
  return Oracle.subdomainAt(center);
}

int RestrictedDelaunay::trialSubdomain(CellHandle fresh) const
{
  if (!Trial)
    throw std::logic_error("RestrictedDelaunay::trialSubdomain without a trial move");
  if (Tr.is_infinite(fresh))
    return 0;
  const std::array<VertexHandle, 4> vertices{fresh->vertex(0), fresh->vertex(1), fresh->vertex(2), fresh->vertex(3)};
  const std::array<Point, 4> points{vertices[0]->point(), vertices[1]->point(), vertices[2]->point(),
                                    vertices[3]->point()};
  return subdomainByFreeBalls(Trial->vertex, vertices, points, [&](VertexHandle u, double freeRadius) {
    const Vec3 at = toVec(u->point());
    for (const SavedCell& s : Trial->cells)
      if (std::find(s.vertices.begin(), s.vertices.end(), u) != s.vertices.end() &&
          s.info.subdomain != UnknownSubdomain && distance(toVec(s.info.circumcenter), at) < freeRadius)
        return s.info.subdomain;
    return UnknownSubdomain;
  });
}

int RestrictedDelaunay::subdomainAfterMove(VertexHandle moved, const std::array<VertexHandle, 4>& vertices,
                                           const std::array<Point, 4>& points,
                                           const std::vector<CellHandle>& region) const
{
  return subdomainByFreeBalls(moved, vertices, points, [&](VertexHandle u, double freeRadius) {
    const Vec3 at = toVec(u->point());
    for (CellHandle c : region)
      if (c->has_vertex(u) && c->info().subdomain != UnknownSubdomain &&
          distance(toVec(c->info().circumcenter), at) < freeRadius)
        return c->info().subdomain;
    return UnknownSubdomain;
  });
}

void RestrictedDelaunay::undoTrialMove()
{
  if (!Trial)
    throw std::logic_error("RestrictedDelaunay::undoTrialMove without a trial move");
  const std::unique_ptr<TrialState> trial = std::move(Trial);
  const VertexHandle v = trial->vertex;
  // Newest change first, each back to the record before it (none: not restricted). The
  // trial is no longer current, so these are not journaled.
  for (auto e = trial->edges.rbegin(); e != trial->edges.rend(); ++e)
  {
    forget(Edges.find(e->first));
    if (e->second)
      keepEdge(e->first, *e->second);
  }
  v->set_point(trial->from);
  v->info().kind = trial->kind;
  v->info().index = trial->index;
  v->info().creaseDistance = trial->creaseDistance;
  v->info().surfaceDistance = trial->surfaceDistance;
  v->info().starRadius = trial->starRadius;
  restoreTrialCells(*trial);
  // The records restored name only entries made before the trial.
  SurfacePoints.resize(trial->surfacePoints);
}

void RestrictedDelaunay::restoreTrialCells(const TrialState& trial)
{
  // The triangulation before the move is the Delaunay triangulation of the points as
  // they are again, so putting its cells back is exact; moving the vertex back through
  // CGAL (an insertion, then a removal that triangulates the hole anew) cost a third of
  // the sliver perturbation's time.
  const std::vector<SavedCell>& saved = trial.cells;
  std::vector<CellHandle> cells(saved.size());
  if (trial.inPlace)
  {
    for (size_t k = 0; k < saved.size(); ++k)
      cells[k] = saved[k].cell;
  }
  else
  {
    std::vector<CellHandle> fresh = trial.fresh;
    std::sort(fresh.begin(), fresh.end());
    fresh.erase(std::unique(fresh.begin(), fresh.end()), fresh.end()); // each deleted once
    // Each saved cell's outside neighbour now faces a new cell: otherwise the region
    // was not what the move destroyed, and rebuilding it would corrupt the triangulation.
    for (const SavedCell& s : saved)
      for (int i = 0; i < 4; ++i)
        if (s.inner[i] < 0 && !std::binary_search(fresh.begin(), fresh.end(), s.outer[i]->neighbor(s.outerIndex[i])))
          throw std::logic_error("RestrictedDelaunay::undoTrialMove: the trial's region is not the cells it destroyed");
    auto& tds = Tr.tds();
    for (CellHandle c : fresh)
      tds.delete_cell(c);
    // In the saved (handle, that is creation) order, so new stamps keep their order.
    for (size_t k = 0; k < saved.size(); ++k)
    {
      const auto& w = saved[k].vertices;
      cells[k] = tds.create_cell(w[0], w[1], w[2], w[3]);
    }
    for (size_t k = 0; k < saved.size(); ++k)
      for (int i = 0; i < 4; ++i)
      {
        const SavedCell& s = saved[k];
        if (s.inner[i] >= 0)
          cells[k]->set_neighbor(i, cells[s.inner[i]]);
        else
        {
          cells[k]->set_neighbor(i, s.outer[i]);
          s.outer[i]->set_neighbor(s.outerIndex[i], cells[k]);
        }
        s.vertices[i]->set_cell(cells[k]);
      }
  }
  forgetMeshTetFlags(cells);
  // A saved cell that was waiting for its crease edges comes back waiting, in the
  // place of the move that made it (its record says which).
  for (size_t k = 0; k < saved.size(); ++k)
  {
    const CellHandle c = cells[k];
    c->info() = saved[k].info;
    if (DeferringEdges && c->info().edgeMove >= FirstDeferredMove)
      EdgesPending.push_back({c, c->time_stamp()});
    // A neighbour outside the region holds the same facet: the trial overwrote its copy.
    for (int i = 0; i < 4; ++i)
    {
      const CellHandle n = c->neighbor(i);
      n->info().facets[n->index(c)] = saved[k].info.facets[i];
    }
  }
}

void RestrictedDelaunay::keepTrialMove()
{
  Trial.reset();
  compactSurfacePoints();
}

void RestrictedDelaunay::invalidateStar(VertexHandle v)
{
  v->info().creaseDistance = -1;
  v->info().surfaceDistance = -1;
  std::vector<CellHandle> star;
  Tr.incident_cells(v, std::back_inserter(star));
  for (CellHandle c : star)
    c->info().valid = false;
  Pending.push_back(v);
}

std::vector<Facet> RestrictedDelaunay::restrictedFacets() const
{
  // CGAL's facet iterator, without its finiteness test (a restricted facet is finite):
  // cells in container order, a facet reported from the cell not after its neighbour.
  std::vector<Facet> result;
  for (auto it = Tr.all_cells_begin(); it != Tr.all_cells_end(); ++it)
  {
    const CellHandle c = it;
    for (int i = 0; i < 4; ++i)
      if (listsFacet(c, i))
        result.emplace_back(c, i);
  }
  return result;
}

const EdgeRecord* RestrictedDelaunay::restrictedEdge(VertexHandle a, VertexHandle b) const
{
  if (a->info().restrictedEdges == 0 || b->info().restrictedEdges == 0)
    return nullptr;
  auto it = Edges.find(edgeKey(a, b));
  return it == Edges.end() ? nullptr : &it->second;
}

} // namespace isotet::detail
