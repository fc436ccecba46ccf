#include "Optimizer.h"

#include "BadElements.h"
#include "RestrictedDelaunay.h"
#include "SizingField.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace isotet::detail {

namespace {

double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return dot(cross(b - a, c - a), d - a) / 6.0;
}

/// Spreads the low 21 bits of x to every third bit (the Morton code's interleaving).
uint64_t spreadBits(uint64_t x)
{
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

/// The positions of `vertices` in Morton (Z) order of their points. The plans are
/// read-only and each writes its own slot, so their order changes nothing but memory
/// traffic: in id order, consecutive plans walk stars far apart (a batch's vertices are
/// spread over the mesh), and on a mesh larger than the cache each walk reads its cells
/// from memory; in Z order neighbours follow each other and share cells.
std::vector<uint32_t> mortonOrder(const std::vector<VertexHandle>& vertices)
{
  std::vector<uint32_t> order(vertices.size());
  if (vertices.empty())
    return order;
  Vec3 lo = toVec(vertices.front()->point()), hi = lo;
  for (VertexHandle v : vertices)
    for (int axis = 0; axis < 3; ++axis)
    {
      lo[axis] = std::min(lo[axis], v->point()[axis]);
      hi[axis] = std::max(hi[axis], v->point()[axis]);
    }
  std::vector<std::pair<uint64_t, uint32_t>> keyed(vertices.size());
  for (size_t k = 0; k < vertices.size(); ++k)
  {
    uint64_t code = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double extent = hi[axis] - lo[axis];
      const double u = extent > 0 ? (vertices[k]->point()[axis] - lo[axis]) / extent : 0;
      code |= spreadBits(static_cast<uint64_t>(std::clamp(u, 0.0, 1.0) * 0x1fffff)) << axis;
    }
    keyed[k] = {code, static_cast<uint32_t>(k)};
  }
  std::sort(keyed.begin(), keyed.end());
  for (size_t k = 0; k < keyed.size(); ++k)
    order[k] = keyed[k].second;
  return order;
}

/// Density of the sizing's metric: a volume measured in it is |T| / h^3 (paper 2.5).
double density(double h) { return h > 0 ? 1.0 / (h * h * h) : 1.0; }

} // namespace

VertexRing restrictedRing(const Delaunay& tr, VertexHandle v)
{
  VertexRing ring;
  restrictedRing(tr, v, ring);
  return ring;
}

void restrictedRing(const Delaunay& tr, VertexHandle v, VertexRing& ring)
{
  ring.star.clear();
  ring.tets.clear();
  ring.boundary.clear();
  if (tr.dimension() == 3)
    ring.walk.incidentCells(v, ring.star); // CGAL's order, and safe in the parallel plans
  else
    tr.incident_cells(v, std::back_inserter(ring.star));
  const Vec3 x = toVec(v->point());
  for (CellHandle c : ring.star)
  {
    if (tr.is_infinite(c) || !isMeshTet(c))
      continue;
    ring.tets.push_back(c);
    const int iv = c->index(v);
    for (int k = 0; k < 4; ++k)
    {
      if (k == iv)
        continue;
      const CellHandle n = c->neighbor(k);
      if (!tr.is_infinite(n) && isMeshTet(n) && n->info().subdomain == c->info().subdomain)
        continue;
      // Facet opposite vertex k contains v and bounds the restricted region.
      std::array<VertexHandle, 2> others{};
      int m = 0;
      for (int j = 0; j < 4; ++j)
        if (j != k && j != iv)
          others[m++] = c->vertex(j);
      VertexRing::Triangle t;
      t.p = toVec(others[0]->point());
      t.q = toVec(others[1]->point());
      t.inward = 0.5 * cross(t.p - x, t.q - x);
      if (dot(t.inward, toVec(c->vertex(k)->point()) - x) < 0)
        t.inward = -1.0 * t.inward;
      t.sizing = SizingField::inTet(c); // its tet's: the face terms must weigh as the volumes do
      ring.boundary.push_back(t);
    }
  }
}

bool hasMeshTet(const Delaunay& tr, VertexHandle v)
{
  // Asked for every locked vertex of every pass, only to count them: most stars have
  // not changed since the last pass.
  signed char& known = v->info().meshTet;
  if (known < 0)
    known = hasMeshTetUncached(tr, v) ? 1 : 0;
  return known == 1;
}

bool hasMeshTetUncached(const Delaunay& tr, VertexHandle v)
{
  // Most vertices' own cell answers; the star is walked only when it does not.
  const CellHandle first = v->cell();
  if (!tr.is_infinite(first) && isMeshTet(first))
    return true;
  thread_local std::vector<CellHandle> star; // called for every locked vertex of every pass: no allocation
  star.clear();
  tr.incident_cells(v, std::back_inserter(star));
  return std::any_of(star.begin(), star.end(), [&](CellHandle c) { return !tr.is_infinite(c) && isMeshTet(c); });
}

std::optional<Vec3> naturalOdtTarget(VertexHandle v, const VertexRing& ring, double lambda)
{
  const Vec3 x = toVec(v->point());
  double weight = 0;
  Vec3 sum{0, 0, 0};
  for (CellHandle c : ring.tets)
  {
    const auto p = cellPointsWith(c, v, x);
    const double h = SizingField::inTet(c);
    const double w = std::abs(signedVolume(p[0], p[1], p[2], p[3])) * density(h);
    const Vec3 center = toVec(c->info().circumcenter);
    // A flat tet (cocircular points on a plane) has no usable circumcenter; it weighs nothing.
    if (!(w > 0) || !std::isfinite(center[0] + center[1] + center[2]))
      continue;
    weight += w;
    sum = sum + w * center;
  }
  if (!(weight > 0))
    return std::nullopt;
  Vec3 b{0, 0, 0};
  for (const VertexRing::Triangle& t : ring.boundary)
  {
    const double spokes = dot(x - t.p, x - t.p) + dot(x - t.q, x - t.q);
    b = b + (spokes * density(t.sizing)) * t.inward;
  }
  b = (1.0 / 6.0) * b;
  const Vec3 target = (1.0 / weight) * (sum + lambda * b);
  if (!std::isfinite(target[0] + target[1] + target[2]))
    return std::nullopt;
  return target;
}

std::optional<Vec3> lloydTarget(const Delaunay& tr, VertexHandle v, const VertexRing& ring)
{
  if (!ring.boundary.empty())
    return std::nullopt;
  if (ring.star.size() != ring.tets.size())
    return std::nullopt; // some incident cell is not a restricted tet: not interior
  const Vec3 x = toVec(v->point());
  std::vector<Edge> edges;
  tr.incident_edges(v, std::back_inserter(edges));
  double volume = 0;
  Vec3 moment{0, 0, 0};
  for (const Edge& e : edges)
  {
    // The Voronoi face dual to the edge, fanned from its first corner, coned to x.
    std::vector<Vec3> face;
    auto circulator = tr.incident_cells(e);
    const auto done = circulator;
    do
      face.push_back(toVec(circulator->info().circumcenter));
    while (++circulator != done);
    for (size_t k = 1; k + 1 < face.size(); ++k)
    {
      const double vol = std::abs(signedVolume(x, face[0], face[k], face[k + 1]));
      volume += vol;
      moment = moment + (vol / 4.0) * (x + face[0] + face[k] + face[k + 1]);
    }
  }
  if (!(volume > 0))
    return std::nullopt;
  const Vec3 target = (1.0 / volume) * moment;
  if (!std::isfinite(target[0] + target[1] + target[2]))
    return std::nullopt;
  return target;
}

double localOdtEnergy(VertexHandle v, const Vec3& x, const std::vector<CellHandle>& tets)
{
  double energy = 0;
  for (CellHandle c : tets)
  {
    const auto p = cellPointsWith(c, v, x);
    const double volume = signedVolume(p[0], p[1], p[2], p[3]);
    if (!(volume > 0))
      return std::numeric_limits<double>::infinity();
    double lengths = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        lengths += dot(p[i] - p[j], p[i] - p[j]);
    const double h = SizingField::inTet(c);
    energy += volume * lengths / 20.0 * density(h);
  }
  return energy;
}

MeshOptimizer::MeshOptimizer(RestrictedDelaunay& rdt, const OptimizerSettings& settings)
  : Rdt(rdt)
  , Settings(settings)
  , Projection(rdt, settings.preserveTopology)
{
}

bool MeshOptimizer::isExcellent(CellHandle c) const
{
  const auto range = dihedralAngleRange(toVec(c->vertex(0)->point()), toVec(c->vertex(1)->point()),
                                        toVec(c->vertex(2)->point()), toVec(c->vertex(3)->point()));
  return range[0] >= Settings.lockingMin && range[1] <= Settings.lockingMax;
}

int MeshOptimizer::badFacetsAround(VertexHandle v, const ResolvedCriteria& criteria) const
{
  const Delaunay& tr = Rdt.triangulation();
  std::vector<CellHandle> star;
  tr.incident_cells(v, std::back_inserter(star));
  int bad = 0;
  for (CellHandle c : star)
    for (int i = 0; i < 4; ++i)
    {
      const CellHandle n = c->neighbor(i);
      // Each facet through v once: from the cell that is first in creation order.
      if (c->vertex(i) == v || !c->info().facets[i].restricted || tr.is_infinite(Facet(c, i)) ||
          (n->has_vertex(v) && n->time_stamp() < c->time_stamp()))
        continue;
      if (facetBadness(Rdt, c, i, criteria) > 1)
        ++bad;
    }
  return bad;
}

void MeshOptimizer::unlockAround(VertexHandle v)
{
  std::vector<VertexHandle> adjacent;
  Rdt.triangulation().finite_adjacent_vertices(v, std::back_inserter(adjacent));
  adjacent.push_back(v);
  for (VertexHandle u : adjacent)
  {
    u->info().locked = false;
    u->info().moveRefused = false;
  }
}

void MeshOptimizer::unlockAfterMove(VertexHandle v)
{
  std::vector<VertexHandle> adjacent;
  Rdt.triangulation().finite_adjacent_vertices(v, std::back_inserter(adjacent));
  for (VertexHandle u : adjacent)
    if (!u->info().moveRefused)
      u->info().locked = false;
  v->info().locked = false;
  v->info().moveRefused = false;
}

namespace {

/// Ring edges longer than the sizing with v at `x`, among those that were not already.
bool stretchesPastSizing(VertexHandle v, const Vec3& from, const Vec3& to, const VertexRing& ring,
                         const ResolvedCriteria& criteria)
{
  for (CellHandle c : ring.tets)
    for (int i = 0; i < 4; ++i)
    {
      const VertexHandle u = c->vertex(i);
      if (u == v)
        continue;
      const Vec3 q = toVec(u->point());
      const double after = distance(to, q);
      if (after > criteria.sizeAt(0.5 * (to + q)) && after > distance(from, q))
        return true;
    }
  return false;
}

} // namespace

std::optional<MeshOptimizer::Move> MeshOptimizer::planMove(VertexHandle v, const VertexRing& ring,
                                                           const ResolvedCriteria& criteria, double smallestMove) const
{
  const Delaunay& tr = Rdt.triangulation();
  const std::optional<Vec3> target =
    Settings.rule == Optimizer::Lloyd ? lloydTarget(tr, v, ring) : naturalOdtTarget(v, ring);
  if (!target)
    return std::nullopt;
  const VertexSupport support = Projection.supportOf(v, ring.star);
  if (support.kind == VertexKind::Feature || support.kind == VertexKind::Far)
    return std::nullopt;
  const Vec3 x = toVec(v->point());
  const Vec3 step = *target - x;
  const double h = SizingField::at(v) > 0 ? SizingField::at(v) : 1.0;
  const bool interior = support.kind == VertexKind::Interior;
  // Only once a step is long enough to be made: most plans end at the length test.
  std::optional<double> energyBefore;
  double fraction = 1.0;
  for (int attempt = 0; attempt < 4; ++attempt, fraction *= 0.5)
  {
    const ProjectedPoint to = Projection.project(support, x + fraction * step);
    const Vec3 y = toVec(to.point);
    const double relative = distance(x, y) / h;
    if (relative < smallestMove)
      return std::nullopt;
    // An interior vertex must not raise the ODT energy of its ring; any vertex must
    // keep its restricted tets positive (the energy is infinite otherwise).
    const double energyAfter = localOdtEnergy(v, y, ring.tets);
    if (energyAfter == std::numeric_limits<double>::infinity())
      continue;
    if (interior && !energyBefore)
      energyBefore = localOdtEnergy(v, x, ring.tets);
    if (interior && energyAfter > *energyBefore)
      continue;
    if (stretchesPastSizing(v, x, y, ring, criteria))
      continue;
    return Move{v, to, relative};
  }
  return std::nullopt;
}

bool MeshOptimizer::plansInParallel(const ResolvedCriteria& criteria) const
{
  // Lloyd's target walks the star's edges with CGAL's marking walk, and a user's sizing
  // field (a VTK probe) is not thread-safe: those plans run on one thread.
  return Settings.rule == Optimizer::NaturalODT && !criteria.sizeField;
}

PassReport MeshOptimizer::pass(const ResolvedCriteria& criteria, bool betweenBatches)
{
  const double smallestMove = betweenBatches ? Settings.smallestMoveBetweenBatches : Settings.smallestMove;
  Delaunay& tr = Rdt.triangulation();
  PassReport report;
  // A locked vertex is only counted: between batches most vertices are, and building
  // each one's ring every pass was the optimizer's largest cost on fine meshes.
  std::vector<VertexHandle> vertices;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
  {
    if (v->info().kind == VertexKind::Feature || v->info().kind == VertexKind::Far)
      continue;
    if (!v->info().locked)
      vertices.push_back(v);
    else if (hasMeshTet(tr, v))
    {
      ++report.movable;
      ++report.locked;
    }
  }
  std::sort(vertices.begin(), vertices.end(),
            [](VertexHandle a, VertexHandle b) { return a->info().id < b->info().id; });

  // Jacobi: every target from the positions before any vertex of the pass moves. The
  // plans only read the mesh, so they run in parallel, each into its own slot; the
  // outcome is the same with any number of threads.
  enum class Outcome : char { NoTets, Excellent, Settled, Moves };
  std::vector<Outcome> outcomes(vertices.size());
  std::vector<Move> planned(vertices.size());
  const std::vector<uint32_t> planOrder = mortonOrder(vertices);
  auto plan = [&](size_t i) {
    thread_local VertexRing ring; // its vectors keep their capacity from plan to plan
    const size_t k = planOrder[i];
    const VertexHandle v = vertices[k];
    restrictedRing(tr, v, ring);
    if (ring.tets.empty())
      outcomes[k] = Outcome::NoTets;
    else if (std::all_of(ring.tets.begin(), ring.tets.end(), [&](CellHandle c) { return isExcellent(c); }))
      outcomes[k] = Outcome::Excellent;
    else if (auto move = planMove(v, ring, criteria, smallestMove))
    {
      outcomes[k] = Outcome::Moves;
      planned[k] = *move;
    }
    else
      outcomes[k] = Outcome::Settled;
  };
  if (plansInParallel(criteria))
    Rdt.pool().forEachHeavy(vertices.size(), plan);
  else
    for (size_t k = 0; k < vertices.size(); ++k)
      plan(k);
  std::vector<Move> moves;
  for (size_t k = 0; k < vertices.size(); ++k)
  {
    if (outcomes[k] == Outcome::NoTets)
      continue;
    ++report.movable;
    if (outcomes[k] == Outcome::Excellent)
      ++report.locked;
    // A vertex that stays (its target is where it is, or every step was refused) is
    // settled: like an excellent one it waits for a neighbour to be inserted or moved.
    if (outcomes[k] == Outcome::Moves)
      moves.push_back(planned[k]);
    else
      vertices[k]->info().locked = true;
  }
  // The crease edges of the moves' cells are computed once, after the last move: no
  // judgement below reads them.
  Rdt.deferCreaseEdges();
  for (const Move& m : moves)
  {
    const VertexHandle v = m.vertex;
    const bool onBoundary = m.to.kind != VertexKind::Interior || v->info().kind != VertexKind::Interior;
    if (!onBoundary)
    {
      if (!Rdt.moveVertex(v, m.to.point, m.to.kind, m.to.index))
        continue;
    }
    else
    {
      // The surface is where the approximation bound lives: a boundary move that leaves
      // more bad restricted facets around its vertex would only be refined again. It is
      // a trial, so taking it back restores the records without oracle queries (on the
      // elephant, 43% of boundary moves are taken back). It is judged first on the
      // facets through the vertex alone, whose count can only grow once the rest is
      // computed: a move refused there costs no query for the other facets and edges.
      const int badBefore = badFacetsAround(v, criteria);
      std::vector<CellHandle> fresh;
      if (!Rdt.trialRelocate(v, m.to.point, m.to.kind, m.to.index, Rdt.cellsDestroyedByMove(v, m.to.point), &fresh))
        continue;
      Rdt.computeTrialFacetsAround(fresh);
      bool refused = badFacetsAround(v, criteria) > badBefore;
      if (!refused)
      {
        Rdt.completeTrialMove(fresh);
        refused = badFacetsAround(v, criteria) > badBefore;
      }
      if (refused)
      {
        Rdt.undoTrialMove();
        ++report.takenBack;
        v->info().locked = true;
        v->info().moveRefused = true;
        continue;
      }
      Rdt.keepTrialMove();
    }
    ++report.moved;
    report.largestMove = std::max(report.largestMove, m.relative);
    unlockAfterMove(v);
  }
  Rdt.updateDeferredCreaseEdges();
  return report;
}

} // namespace isotet::detail
