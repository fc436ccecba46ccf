#include "IndependentSet.h"

#include "CachedSphere.h"
#include "RestrictedDelaunay.h"

#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace isotet::detail {

// ---------------------------------------------------------------- Steiner placement

bool SteinerPlacement::conflicts(const Point& p, CellHandle hint, std::vector<CellHandle>& cells,
                                 unsigned claimed) const
{
  const Delaunay& tr = Rdt.triangulation();
  Delaunay::Locate_type type;
  int li, lj;
  const CellHandle c = tr.locate(p, type, li, lj, hint);
  if (type == Delaunay::VERTEX)
    return false;
  return conflictsFrom(p, c, cells, claimed);
}

bool SteinerPlacement::conflictsFrom(const Point& p, CellHandle start, std::vector<CellHandle>& cells,
                                     unsigned claimed) const
{
  const Delaunay& tr = Rdt.triangulation();
  if (++Walk == 0) // wrapped: forget every old stamp so none is mistaken for this walk's
  {
    for (auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c)
      c->info().walkStamp = 0;
    Walk = 1;
  }
  // CGAL's find_conflicts, step for step: the located cell first, then a depth-first
  // search that reports each neighbour whose circumsphere (symbolically perturbed)
  // strictly contains p when it finds it. So the cells come in find_conflicts' order.
  cells.clear();
  WalkStack.assign(1, start);
  start->info().walkStamp = Walk;
  cells.push_back(start);
  if (claimed != 0 && start->info().regionStamp == claimed)
    return false;
  while (!WalkStack.empty())
  {
    const CellHandle c = WalkStack.back();
    WalkStack.pop_back();
    for (int i = 0; i < 4; ++i)
    {
      const CellHandle n = c->neighbor(i);
      if (n->info().walkStamp == Walk)
        continue;
      n->info().walkStamp = Walk;
      // The cached sphere answers most tests from the cell record; the exact
      // predicate the rest (its band, and infinite or flat cells), as CGAL would.
      const int side = cachedSideOfSphere(n->info(), p);
      if (side > 0 || (side == 0 && tr.side_of_sphere(n, p, true) != CGAL::ON_BOUNDED_SIDE))
        continue;
      if (claimed != 0 && n->info().regionStamp == claimed)
        return false;
      WalkStack.push_back(n);
      cells.push_back(n);
    }
  }
  return true;
}

const FacetRecord* SteinerPlacement::encroachedFacet(const Point& p, const std::vector<CellHandle>& cells,
                                                     CellHandle& on, int& index) const
{
  const FacetRecord* best = nullptr;
  double bestRadius2 = -1;
  for (CellHandle c : cells)
    for (int i = 0; i < 4; ++i)
    {
      const FacetRecord& r = RestrictedDelaunay::facet(c, i);
      if (!r.restricted)
        continue;
      const Point& hit = Rdt.surfacePoint(r).point;
      const double radius2 = CGAL::squared_distance(hit, c->vertex((i + 1) & 3)->point());
      if (CGAL::squared_distance(p, hit) < radius2 && radius2 > bestRadius2)
      {
        bestRadius2 = radius2;
        best = &r;
        on = c;
        index = i;
      }
    }
  return best;
}

const EdgeRecord* SteinerPlacement::encroachedEdge(const Point& p, const std::vector<CellHandle>& cells) const
{
  const EdgeRecord* best = nullptr;
  double bestRadius2 = -1;
  const Delaunay& tr = Rdt.triangulation();
  for (CellHandle c : cells)
  {
    if (tr.is_infinite(c))
      continue;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
      {
        const EdgeRecord* e = Rdt.restrictedEdge(c->vertex(i), c->vertex(j));
        if (!e)
          continue;
        const double radius2 = CGAL::squared_distance(e->creasePoint, e->a->point());
        if (CGAL::squared_distance(p, e->creasePoint) < radius2 && radius2 > bestRadius2)
        {
          bestRadius2 = radius2;
          best = e;
        }
      }
  }
  return best;
}

bool SteinerPlacement::clearOfVertices(const SteinerCandidate& c, const std::vector<CellHandle>& cells) const
{
  // The point's nearest vertex is a vertex of a cell in conflict with it.
  double nearest2 = std::numeric_limits<double>::infinity();
  for (CellHandle cell : cells)
    for (int i = 0; i < 4; ++i)
      if (!Rdt.triangulation().is_infinite(cell->vertex(i)))
        nearest2 = std::min(nearest2, CGAL::squared_distance(c.point, cell->vertex(i)->point()));
  return nearest2 >= 0.25 * c.radius * c.radius;
}

bool SteinerPlacement::place(SteinerCandidate& c, std::vector<CellHandle>& region, unsigned claimed) const
{
  // The circumcenter of a flat element is not finite. Skipping it would leave the
  // element bad and refinement circling it for the whole vertex budget: the input is too
  // degenerate here (a spike, a near-coincident step), and the run says so.
  if (!std::isfinite(c.point.x() + c.point.y() + c.point.z()))
    throw std::runtime_error("a Steiner point is not finite (a flat element): the input is too degenerate "
                             "(nearly coincident or nearly flat parts) for the mesher");
  std::vector<CellHandle> cells;
  // Most candidates at a batch's end are refused here, at the first claimed cell.
  if (!conflicts(c.point, c.hint, cells, claimed))
    return false;
  if (c.kind == VertexKind::Interior)
  {
    CellHandle on;
    int facetIndex = 0;
    if (const FacetRecord* f = encroachedFacet(c.point, cells, on, facetIndex))
    {
      const FacetSurfacePoint& hit = Rdt.surfacePoint(*f);
      c.point = hit.point;
      c.kind = VertexKind::Surface;
      c.index = hit.patch;
      c.hint = on;
      c.radius = std::sqrt(CGAL::squared_distance(hit.point, on->vertex((facetIndex + 1) & 3)->point()));
      if (!conflicts(c.point, c.hint, cells))
        return false;
    }
  }
  if (c.kind == VertexKind::Surface)
  {
    if (const EdgeRecord* e = encroachedEdge(c.point, cells))
    {
      c.point = e->creasePoint;
      c.kind = VertexKind::Crease;
      c.index = e->crease;
      c.hint = e->a->cell();
      c.radius = std::sqrt(CGAL::squared_distance(e->creasePoint, e->a->point()));
      if (!conflicts(c.point, c.hint, cells))
        return false;
    }
  }
  if (!clearOfVertices(c, cells))
    return false;
  region = cells;
  for (CellHandle cell : cells)
    for (int i = 0; i < 4; ++i)
      region.push_back(cell->neighbor(i));
  return true;
}

// ---------------------------------------------------------------- independent set

bool IndependentSetBuilder::isFree(const std::vector<CellHandle>& region) const
{
  for (CellHandle c : region)
    if (c->info().regionStamp == Stamp)
      return false;
  return true;
}

void IndependentSetBuilder::claim(const std::vector<CellHandle>& region, SteinerCandidate& c,
                                  std::vector<SteinerInsertion>& out)
{
  for (CellHandle cell : region)
    cell->info().regionStamp = Stamp;
  out.push_back({c.point, c.kind, c.index});
}

void IndependentSetBuilder::addSorted(const std::vector<SteinerCandidate>& sorted, size_t capacity,
                                      std::vector<SteinerInsertion>& out)
{
  std::vector<CellHandle> region;
  for (SteinerCandidate c : sorted)
  {
    if (out.size() >= capacity)
      return;
    // A facet's surface point lies in the union of its two cells' circumballs, so its
    // region holds both cells: when either is claimed, skip the conflict search.
    if (c.kind == VertexKind::Surface && c.facet >= 0 &&
        (c.hint->info().regionStamp == Stamp || c.hint->neighbor(c.facet)->info().regionStamp == Stamp))
      continue;
    if (Placement.place(c, region, Stamp) && isFree(region))
      claim(region, c, out);
  }
}

void IndependentSetBuilder::addTetsByMultipleChoice(const std::vector<BadTet>& tets, size_t capacity,
                                                    std::vector<SteinerInsertion>& out)
{
  struct Choice
  {
    SteinerCandidate candidate;
    std::vector<CellHandle> region;
  };
  // The draws do not depend on what became of earlier ones: each takes the pool entry
  // the engine picks, the pool shrinking by one. So a copy of the engine makes them all
  // first, and each draw's cell and neighbours are fetched from memory while earlier
  // draws are judged; at a million tets most draws are a few cache misses, then refused
  // at once. The engine itself is left as the draws made one by one would leave it.
  const std::mt19937 engineBefore = Random;
  std::mt19937 engineAfter = Random;
  const std::vector<BadTet> draws = drawOrder(tets, engineAfter);
  size_t drawn = 0;
  auto prefetchAhead = [&] {
    constexpr size_t CellAhead = 16, NeighboursAhead = 8;
    if (drawn + CellAhead < draws.size())
    {
      const CellHandle c = draws[drawn + CellAhead].cell;
      __builtin_prefetch(&*c);
      __builtin_prefetch(&c->info().regionStamp);
    }
    if (drawn + NeighboursAhead < draws.size())
    {
      const CellHandle c = draws[drawn + NeighboursAhead].cell;
      for (int i = 0; i < 4; ++i)
        __builtin_prefetch(&c->neighbor(i)->info().regionStamp);
    }
  };
  std::vector<Choice> container;
  int order = 0;
  while (out.size() < capacity)
  {
    // Drop choices that became conflicted, then refill with random non-conflicted tets.
    container.erase(std::remove_if(container.begin(), container.end(),
                                   [&](const Choice& ch) { return !isFree(ch.region); }),
                    container.end());
    while (container.size() < static_cast<size_t>(Choices) && drawn < draws.size())
    {
      prefetchAhead();
      const BadTet tet = draws[drawn++];
      // A tet is in conflict with its own circumcenter, so its region holds it and its
      // facet neighbours: when one of them is claimed, skip it without placing.
      bool claimed = tet.cell->info().regionStamp == Stamp;
      for (int i = 0; i < 4 && !claimed; ++i)
        claimed = tet.cell->neighbor(i)->info().regionStamp == Stamp;
      if (claimed)
        continue;
      Choice ch;
      ch.candidate.score = tet.score;
      ch.candidate.point = tet.cell->info().circumcenter;
      ch.candidate.radius = std::sqrt(CGAL::squared_distance(ch.candidate.point, tet.cell->vertex(0)->point()));
      ch.candidate.kind = VertexKind::Interior;
      ch.candidate.hint = tet.cell;
      ch.candidate.order = order++;
      if (Placement.place(ch.candidate, ch.region, Stamp) && isFree(ch.region))
        container.push_back(std::move(ch));
    }
    if (container.empty())
      break;
    auto worst = std::max_element(container.begin(), container.end(), [](const Choice& a, const Choice& b) {
      return a.candidate.score != b.candidate.score ? a.candidate.score < b.candidate.score
                                                    : a.candidate.order > b.candidate.order;
    });
    claim(worst->region, worst->candidate, out);
    container.erase(worst);
  }
  // The engine as the draws made one by one leave it: all of them, unless the vertex
  // budget cut the batch, and then the ones made are replayed.
  if (drawn == draws.size())
  {
    Random = engineAfter;
    return;
  }
  Random = engineBefore;
  for (size_t i = 0; i < drawn; ++i)
    std::uniform_int_distribution<size_t>(0, draws.size() - 1 - i)(Random);
}

std::vector<BadTet> IndependentSetBuilder::drawOrder(std::vector<BadTet> pool, std::mt19937& engine)
{
  std::vector<BadTet> order;
  order.reserve(pool.size());
  while (!pool.empty())
  {
    const size_t k = std::uniform_int_distribution<size_t>(0, pool.size() - 1)(engine);
    order.push_back(pool[k]);
    pool[k] = pool.back();
    pool.pop_back();
  }
  return order;
}

std::vector<SteinerInsertion> IndependentSetBuilder::build(const BadElements& bad, size_t capacity)
{
  ++Stamp; // cells keep older stamps; only this batch's stamp marks a claimed cell
  std::vector<SteinerInsertion> set;
  addSorted(bad.edges, capacity, set);
  addSorted(bad.facets, capacity, set);
  addTetsByMultipleChoice(bad.tets, capacity, set);
  return set;
}

// ---------------------------------------------------------------- batch insertion

BatchCounts insertBatch(Delaunay& tr, const std::vector<SteinerInsertion>& batch, int& nextId,
                        std::vector<VertexHandle>* inserted)
{
  std::vector<std::pair<Point, int>> order;
  order.reserve(batch.size());
  for (size_t i = 0; i < batch.size(); ++i)
    order.emplace_back(batch[i].point, static_cast<int>(i));
  using Traits = CGAL::Spatial_sort_traits_adapter_3<Kernel, CGAL::First_of_pair_property_map<std::pair<Point, int>>>;
  CGAL::spatial_sort(order.begin(), order.end(), Traits());

  BatchCounts counts;
  CellHandle hint;
  for (const auto& [point, i] : order)
  {
    const size_t before = tr.number_of_vertices();
    const VertexHandle v = tr.insert(point, hint);
    hint = v->cell();
    if (tr.number_of_vertices() == before)
      continue; // already a vertex: an earlier point of the batch coincided
    v->info().kind = batch[i].kind;
    v->info().index = batch[i].index;
    v->info().id = nextId++;
    if (inserted)
      inserted->push_back(v);
    switch (batch[i].kind)
    {
    case VertexKind::Crease: ++counts.crease; break;
    case VertexKind::Surface: ++counts.surface; break;
    default: ++counts.interior; break;
    }
  }
  return counts;
}

BatchCounts insertBatch(RestrictedDelaunay& rdt, const std::vector<SteinerInsertion>& batch, int& nextId,
                        std::vector<VertexHandle>* inserted)
{
  std::vector<VertexHandle> fresh;
  const BatchCounts counts = insertBatch(rdt.triangulation(), batch, nextId, &fresh);
  for (VertexHandle v : fresh)
    rdt.noteInserted(v);
  if (inserted)
    inserted->insert(inserted->end(), fresh.begin(), fresh.end());
  return counts;
}

} // namespace isotet::detail
