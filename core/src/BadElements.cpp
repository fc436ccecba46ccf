#include "BadElements.h"

#include "RobustCircumcenter.h"

#include "RestrictedDelaunay.h"

#include <algorithm>
#include <map>

namespace isotet::detail {

namespace {

/// Largest ratio edge length / sizing at the edge's midpoint over the given points' edges.
template <size_t N>
double sizeBadness(const std::array<Vec3, N>& p, const ResolvedCriteria& criteria)
{
  double worst = 0;
  for (size_t i = 0; i < N; ++i)
    for (size_t j = i + 1; j < N; ++j)
      worst = std::max(worst, distance(p[i], p[j]) / criteria.sizeAt(0.5 * (p[i] + p[j])));
  return worst;
}

template <size_t N>
double shortestEdge(const std::array<Vec3, N>& p)
{
  double shortest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < N; ++i)
    for (size_t j = i + 1; j < N; ++j)
      shortest = std::min(shortest, distance(p[i], p[j]));
  return shortest;
}

double triangleCircumradius(const std::array<Vec3, 3>& p)
{
  const double a = distance(p[1], p[2]), b = distance(p[0], p[2]), c = distance(p[0], p[1]);
  const double twiceArea = norm(cross(p[1] - p[0], p[2] - p[0]));
  return twiceArea > 0 ? a * b * c / (2 * twiceArea) : std::numeric_limits<double>::infinity();
}

const std::vector<int>& patchesOf(const PscMembership& m, VertexHandle v)
{
  return m.patchesOf(v->info().kind, v->info().index);
}

const std::vector<int>& creasesOf(const PscMembership& m, VertexHandle v)
{
  return m.creasesOf(v->info().kind, v->info().index);
}

/// A restricted facet with what the criteria and the disk repair need.
struct FacetView
{
  Facet facet;
  std::array<VertexHandle, 3> vertices;
  double approximationError; ///< distance circumcenter -> surface point
};

/// The link of a vertex (one edge per incident restricted facet) is a single cycle.
bool linkIsOneCycle(const std::vector<std::array<int, 2>>& linkEdges)
{
  std::map<int, std::vector<int>> adjacency;
  for (const auto& e : linkEdges)
  {
    adjacency[e[0]].push_back(e[1]);
    adjacency[e[1]].push_back(e[0]);
  }
  if (adjacency.size() < 3)
    return false;
  for (const auto& [v, next] : adjacency)
    if (next.size() != 2)
      return false;
  // Walk the cycle from any vertex; it must visit every link vertex.
  const int start = adjacency.begin()->first;
  int previous = start, current = adjacency.begin()->second[0];
  size_t visited = 1;
  while (current != start && visited <= adjacency.size())
  {
    const auto& n = adjacency[current];
    const int next = n[0] != previous ? n[0] : n[1];
    previous = current;
    current = next;
    ++visited;
  }
  return current == start && visited == adjacency.size();
}

class BadElementFinder
{
public:
  BadElementFinder(const RestrictedDelaunay& rdt, const ResolvedCriteria& criteria, const PscMembership& membership,
                   unsigned cacheToken)
    : Rdt(rdt)
    , Criteria(criteria)
    , Membership(membership)
    , Token(cacheToken)
  {
  }

  BadElements run()
  {
    scanCells();
    collectEdges();
    collectFacets();
    if (Criteria.diskCondition())
    {
      checkSurfaceDisks();
      checkCreaseDisks();
    }
    auto worstFirst = [](const SteinerCandidate& a, const SteinerCandidate& b) {
      return a.score != b.score ? a.score > b.score : a.order < b.order;
    };
    std::sort(Result.edges.begin(), Result.edges.end(), worstFirst);
    std::sort(Result.facets.begin(), Result.facets.end(), worstFirst);
    return std::move(Result);
  }

private:
  SteinerCandidate candidate(double s, const Point& p, VertexKind kind, int index, CellHandle hint, VertexHandle onBall)
  {
    SteinerCandidate c;
    c.score = s;
    c.point = p;
    c.radius = std::sqrt(CGAL::squared_distance(p, onBall->point()));
    c.kind = kind;
    c.index = index;
    c.hint = hint;
    c.order = Order++;
    return c;
  }

  double edgeBadness(const EdgeRecord& e) const
  {
    const std::array<Vec3, 2> p{toVec(e.a->point()), toVec(e.b->point())};
    const Vec3 hit = toVec(e.creasePoint);
    double s = sizeBadness(p, Criteria);
    s = std::max(s, distance(0.5 * (p[0] + p[1]), hit) / Criteria.approximationAt(hit));
    if (Criteria.preserveTopology && !PscMembership::shareValue({&creasesOf(Membership, e.a), &creasesOf(Membership, e.b)}))
      s = std::max(s, score::Topology);
    return s;
  }

  void collectEdges()
  {
    for (const auto& [key, e] : Rdt.restrictedEdges())
    {
      const double s = edgeBadness(e);
      if (s > 1)
        Result.edges.push_back(candidate(s, e.creasePoint, VertexKind::Crease, e.crease, e.a->cell(), e.a));
    }
  }

  void collectFacets()
  {
    for (const Facet& f : RestrictedFacets)
    {
      // Facets are recomputed each scan: there are few of them (the surface), and a
      // cache would cost every cell four more records' worth of memory.
      const auto v = facetVertices(f.first, f.second);
      double error = 0;
      double s = facetBadness(Rdt, f.first, f.second, Criteria, &error);
      Facets.push_back({f, v, error});
      if (Criteria.preserveTopology &&
          !PscMembership::shareValue({&patchesOf(Membership, v[0]), &patchesOf(Membership, v[1]), &patchesOf(Membership, v[2])}))
        s = std::max(s, score::Topology);
      // A restricted facet with the same sub-domain on both sides (its dual edge crosses
      // the surface twice) is not on the boundary of the restricted tets: the boundary
      // would differ from the restricted surface, so a manifold request refines it.
      if (Criteria.manifoldBoundary && !Rdt.separatesSubdomains(f.first, f.second))
        s = std::max(s, score::SideConsistency);
      if (s > 1)
      {
        const FacetSurfacePoint& hit = Rdt.surfacePoint(f.first, f.second);
        Result.facets.push_back(candidate(s, hit.point, VertexKind::Surface, hit.patch, f.first, v[0]));
        Result.facets.back().facet = f.second;
      }
    }
  }

  /// Surface vertices: the incident restricted facets must form one topological disk.
  void checkSurfaceDisks()
  {
    std::map<int, std::vector<const FacetView*>> incident;
    for (const FacetView& f : Facets)
      for (VertexHandle v : f.vertices)
        if (v->info().kind == VertexKind::Surface)
          incident[v->info().id].push_back(&f);
    for (const auto& [id, facets] : incident)
    {
      std::vector<std::array<int, 2>> link;
      const FacetView* worst = facets.front();
      for (const FacetView* f : facets)
      {
        std::array<int, 2> e{};
        int k = 0;
        for (VertexHandle w : f->vertices)
          if (w->info().id != id)
            e[k++] = w->info().id;
        link.push_back(e);
        if (f->approximationError > worst->approximationError)
          worst = f;
      }
      if (!linkIsOneCycle(link))
      {
        const FacetSurfacePoint& hit = Rdt.surfacePoint(worst->facet.first, worst->facet.second);
        Result.facets.push_back(candidate(score::DiskCondition, hit.point, VertexKind::Surface, hit.patch,
                                          worst->facet.first, worst->vertices[0]));
        Result.facets.back().facet = worst->facet.second;
      }
    }
  }

  /// Crease vertices: exactly two incident restricted edges (a 1-disk); feature
  /// vertices are exempt. The repair point is the crease point of the incident
  /// restricted edge with the largest approximation error.
  void checkCreaseDisks()
  {
    std::map<int, std::vector<const EdgeRecord*>> incident;
    for (const auto& [key, e] : Rdt.restrictedEdges())
      for (VertexHandle v : {e.a, e.b})
        if (v->info().kind == VertexKind::Crease)
          incident[v->info().id].push_back(&e);
    for (const auto& [id, edges] : incident)
    {
      if (edges.size() == 2)
        continue;
      const EdgeRecord* worst = nullptr;
      double worstError = -1;
      for (const EdgeRecord* e : edges)
      {
        const double error = distance(0.5 * (toVec(e->a->point()) + toVec(e->b->point())), toVec(e->creasePoint));
        if (error > worstError)
        {
          worstError = error;
          worst = e;
        }
      }
      Result.edges.push_back(candidate(score::DiskCondition, worst->creasePoint, VertexKind::Crease, worst->crease,
                                       worst->a->cell(), worst->a));
    }
  }

  /// One pass over the cells, in container order (on a large mesh each pass is a read
  /// of all of them from memory): the restricted facets as restrictedFacets() lists them,
  /// and the bad restricted tets in cell order.
  void scanCells()
  {
    const Delaunay& tr = Rdt.triangulation();
    for (auto it = tr.all_cells_begin(); it != tr.all_cells_end(); ++it)
    {
      const CellHandle c = it;
      for (int i = 0; i < 4; ++i)
        if (RestrictedDelaunay::listsFacet(c, i))
          RestrictedFacets.emplace_back(c, i);
      if (!tr.is_infinite(c))
        collectTet(c);
    }
  }

  void collectTet(CellHandle c)
  {
    if (!RestrictedDelaunay::isRestrictedTet(c))
      return;
    CellInfo& info = c->info();
    double s = 0;
    if (Token != 0 && info.badnessToken == Token)
      s = info.badness;
    else
    {
      s = tetBadness(c, Criteria);
      if (Token != 0)
      {
        info.badness = s;
        info.badnessToken = Token;
      }
    }
    if (s > 1)
      Result.tets.push_back({c, s});
  }

  const RestrictedDelaunay& Rdt;
  const ResolvedCriteria& Criteria;
  const PscMembership& Membership;
  const unsigned Token;
  std::vector<Facet> RestrictedFacets;
  std::vector<FacetView> Facets;
  BadElements Result;
  int Order = 0;
};

} // namespace

double tetBadness(const CellHandle& c, const ResolvedCriteria& criteria)
{
  const std::array<Vec3, 4> p{toVec(c->vertex(0)->point()), toVec(c->vertex(1)->point()),
                              toVec(c->vertex(2)->point()), toVec(c->vertex(3)->point())};
  double s = sizeBadness(p, criteria);
  if (criteria.tetShape() > 0)
  {
    const double radius = distance(toVec(c->info().circumcenter), p[0]);
    s = std::max(s, radius / shortestEdge(p) / criteria.tetShape());
  }
  return s;
}

double facetBadness(const RestrictedDelaunay& rdt, const CellHandle& c, int i, const ResolvedCriteria& criteria,
                    double* error)
{
  const auto v = facetVertices(c, i);
  const std::array<Vec3, 3> p{toVec(v[0]->point()), toVec(v[1]->point()), toVec(v[2]->point())};
  const Vec3 center = toVec(robustCircumcenter(v[0]->point(), v[1]->point(), v[2]->point()));
  const Vec3 hit = toVec(rdt.surfacePoint(c, i).point);
  const double e = distance(center, hit);
  if (error)
    *error = e;
  double s = sizeBadness(p, criteria);
  s = std::max(s, e / criteria.approximationAt(hit));
  if (criteria.facetShape() > 0)
    s = std::max(s, triangleCircumradius(p) / shortestEdge(p) / criteria.facetShape());
  return s;
}

BadElements findBadElements(const RestrictedDelaunay& rdt, const ResolvedCriteria& criteria,
                            const PscMembership& membership, unsigned cacheToken)
{
  return BadElementFinder(rdt, criteria, membership, cacheToken).run();
}

} // namespace isotet::detail
