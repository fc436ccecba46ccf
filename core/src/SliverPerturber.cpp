#include "SliverPerturber.h"

#include "BadElements.h"
#include "SizingField.h"
#include "isotet/Mesher.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace isotet::detail {

namespace {

double minDihedralOf(const std::array<Vec3, 4>& p)
{
  return dihedralAngleRange(p[0], p[1], p[2], p[3])[0];
}

double squaredCircumradius(const std::array<Vec3, 4>& p)
{
  const Point c = CGAL::circumcenter(toPoint(p[0]), toPoint(p[1]), toPoint(p[2]), toPoint(p[3]));
  const Vec3 d = toVec(c) - p[0];
  return dot(d, d);
}

/// Gradient of the squared circumradius with respect to vertex k, by central
/// differences at a step small against the tet.
Vec3 squaredRadiusGradient(std::array<Vec3, 4> p, int k, double h)
{
  Vec3 g{0, 0, 0};
  const Vec3 x = p[k];
  for (int axis = 0; axis < 3; ++axis)
  {
    p[k] = x;
    p[k][axis] += h;
    const double up = squaredCircumradius(p);
    p[k][axis] -= 2 * h;
    const double down = squaredCircumradius(p);
    g[axis] = (up - down) / (2 * h);
  }
  return g;
}

/// Gradient of |volume| with respect to vertex k: normal to the opposite face, away from it.
Vec3 volumeGradient(const std::array<Vec3, 4>& p, int k)
{
  const Vec3& a = p[(k + 1) & 3];
  const Vec3& b = p[(k + 2) & 3];
  const Vec3& c = p[(k + 3) & 3];
  Vec3 n = cross(b - a, c - a);
  if (dot(n, p[k] - a) < 0)
    n = -1.0 * n;
  return (1.0 / 6.0) * n;
}

Vec3 unit(const Vec3& v)
{
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : Vec3{0, 0, 0};
}

/// Smallest dihedral angle of a tet given by vertices and points, computed in the order
/// of the vertex ids: the same bits for a cell predicted before a move and made by it.
double minDihedralById(const std::array<VertexHandle, 4>& vertices, const std::array<Vec3, 4>& points)
{
  const std::array<int, 4> order = orderById(vertices);
  std::array<Vec3, 4> sorted;
  for (int k = 0; k < 4; ++k)
    sorted[k] = points[order[k]];
  return minDihedralOf(sorted);
}

bool isMember(const std::vector<CellHandle>& sorted, CellHandle c)
{
  return std::binary_search(sorted.begin(), sorted.end(), c);
}

/// Neighbours of a sliver tried, nearest its circumcenter first, when its own vertices fail.
constexpr int NeighbourAttempts = 6;
/// Random moves tried per vertex once both gradients failed.
constexpr int RandomAttempts = 30;
/// Degrees by which a move must raise the worst angle of its region when the number of
/// slivers there stays the same.
constexpr double WorstAngleGain = 1.0;

} // namespace

double minDihedral(CellHandle c)
{
  return minDihedralOf(cellPointsWith(c));
}

std::vector<CellHandle> findSlivers(const Delaunay& tr, double bound)
{
  std::vector<std::pair<double, CellHandle>> found;
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    if (isMeshTet(c))
    {
      const double angle = minDihedral(c);
      if (angle < bound)
        found.push_back({angle, c});
    }
  // Worst first; creation order breaks ties so that runs are reproducible.
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second->time_stamp() < b.second->time_stamp();
  });
  std::vector<CellHandle> slivers;
  for (const auto& f : found)
    slivers.push_back(f.second);
  return slivers;
}

SliverPerturber::SliverPerturber(RestrictedDelaunay& rdt, const ResolvedCriteria& criteria,
                                 const PerturbationSettings& settings)
  : Rdt(rdt)
  , Criteria(criteria)
  , Settings(settings)
  , Projection(rdt, settings.preserveTopology)
  , Random(settings.seed)
{
}

void SliverPerturber::Quality::add(double angle, double sliverBound)
{
  worst = std::min(worst, angle);
  if (angle < sliverBound)
    ++slivers;
}

bool SliverPerturber::Quality::improvesOn(const Quality& before) const
{
  return slivers < before.slivers || (slivers == before.slivers && worst > before.worst + WorstAngleGain);
}

SliverPerturber::Quality SliverPerturber::quality(const std::vector<CellHandle>& cells) const
{
  Quality q;
  const Delaunay& tr = Rdt.triangulation();
  for (CellHandle c : cells)
    if (!tr.is_infinite(c) && isMeshTet(c))
      q.add(minDihedral(c), Settings.sliverBound);
  return q;
}

SliverPerturber::RestrictedState SliverPerturber::restrictedState(const std::vector<CellHandle>& sorted) const
{
  RestrictedState s;
  std::vector<VertexHandle> withEdges;
  for (CellHandle c : sorted)
    for (int i = 0; i < 4; ++i)
    {
      if (c->vertex(i)->info().restrictedEdges > 0)
        withEdges.push_back(c->vertex(i));
      const FacetRecord& r = c->info().facets[i];
      if (!r.restricted)
        continue;
      const int weight = isMember(sorted, c->neighbor(i)) ? 1 : 2;
      s.facetHalves += weight;
      if (!Rdt.separatesSubdomains(c, i))
        s.oneSided += weight;
    }
  std::sort(withEdges.begin(), withEdges.end());
  withEdges.erase(std::unique(withEdges.begin(), withEdges.end()), withEdges.end());
  for (size_t i = 0; i < withEdges.size(); ++i)
    for (size_t j = i + 1; j < withEdges.size(); ++j)
      if (Rdt.restrictedEdge(withEdges[i], withEdges[j]))
        s.edges.push_back(edgeKey(withEdges[i], withEdges[j]));
  std::sort(s.edges.begin(), s.edges.end());
  return s;
}

bool SliverPerturber::meetsCriteria(const std::vector<CellHandle>& cells) const
{
  const Delaunay& tr = Rdt.triangulation();
  for (CellHandle c : cells)
  {
    if (tr.is_infinite(c))
      continue;
    if (RestrictedDelaunay::isRestrictedTet(c) && tetBadness(c, Criteria) > 1)
      return false;
    for (int i = 0; i < 4; ++i)
      if (c->info().facets[i].restricted && !tr.is_infinite(Facet(c, i)) && facetBadness(Rdt, c, i, Criteria) > 1)
        return false;
  }
  return true;
}

bool SliverPerturber::previewRejects(VertexHandle v, const Vec3& to) const
{
  // When the star keeps its cells the move's outcome can be read off without moving:
  // the star's mesh tets with v at `to` (restricted flags as they are now), against the
  // same tets now. Only a clear loss is rejected here; a move that changes the
  // triangulation (the way most slivers go) is decided by a real move.
  const Delaunay& tr = Rdt.triangulation();
  std::vector<CellHandle> star; // the whole star once the test passes
  if (!Rdt.starStaysDelaunay(v, toPoint(to), &star))
    return false;
  Quality after;
  for (CellHandle c : star)
  {
    if (tr.is_infinite(c) || !isMeshTet(c))
      continue;
    after.add(minDihedralOf(cellPointsWith(c, v, to)), Settings.sliverBound);
  }
  return !after.improvesOn(quality(star));
}

bool SliverPerturber::relocatedRejects(const std::vector<CellHandle>& fresh, const Quality& before) const
{
  // Whether a move is better depends only on the new mesh tets under the sliver bound
  // or near the old worst angle: their sub-domains are found first (most are decided
  // without a query), and a move that is not better is refused before its records are.
  const double matters = std::max(Settings.sliverBound, before.worst + WorstAngleGain);
  Quality after;
  for (CellHandle c : fresh)
  {
    if (Rdt.triangulation().is_infinite(c) || hasFarCorner(c))
      continue;
    const double angle =
      minDihedralById({c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)}, cellPointsWith(c));
    if (angle < matters && Rdt.trialSubdomain(c) > 0)
      after.add(angle, Settings.sliverBound);
  }
  return !after.improvesOn(before);
}

bool SliverPerturber::sureCellsReject(VertexHandle v, const Point& to, const std::vector<Facet>& boundary,
                                      const std::vector<CellHandle>& region, const Quality& before) const
{
  // The cells the move surely creates are among those relocatedRejects judges, which
  // computes in vertex-id order as this does: the same angles and sub-domains. When
  // they alone are no better than `before`, all of them are not either (more cells
  // only add slivers or lower the worst angle), and the move is refused without making
  // it and taking it back, two re-triangulations.
  const Delaunay& tr = Rdt.triangulation();
  const double matters = std::max(Settings.sliverBound, before.worst + WorstAngleGain);
  Quality after;
  for (const Facet& f : boundary)
  {
    const CellHandle c = f.first;
    std::array<VertexHandle, 4> vertices;
    std::array<Point, 4> points;
    bool made = true;
    for (int j = 0; j < 4 && made; ++j)
    {
      vertices[j] = j == f.second ? v : c->vertex(j);
      // A cell through v's old position goes when v leaves it; one with a far corner
      // or the infinite vertex is no mesh tet.
      made = (j == f.second || vertices[j] != v) && !tr.is_infinite(vertices[j]) &&
             vertices[j]->info().kind != VertexKind::Far;
      points[j] = j == f.second ? to : vertices[j]->point();
    }
    if (!made)
      continue;
    std::array<Vec3, 4> p;
    for (int j = 0; j < 4; ++j)
      p[j] = toVec(points[j]);
    const double angle = minDihedralById(vertices, p);
    if (angle < matters && Rdt.subdomainAfterMove(v, vertices, points, region) > 0)
      after.add(angle, Settings.sliverBound);
  }
  return !after.improvesOn(before);
}

bool SliverPerturber::tryMove(VertexHandle v, const VertexSupport& support, const Vec3& wanted)
{
  // A flat sliver's gradients can be infinite: such a direction is no move.
  if (!std::isfinite(wanted[0] + wanted[1] + wanted[2]))
    return false;
  const ProjectedPoint to = Projection.project(support, wanted);
  const Point from = v->point();
  if (to.point == from)
    return false;

  // The preview reads only the star: a move it refuses (about two in five on the
  // elephant) need not find the cells in conflict with its point.
  if (previewRejects(v, toVec(to.point)))
    return false;
  std::vector<Facet> boundary;
  const std::vector<CellHandle> region = Rdt.cellsDestroyedByMove(v, to.point, &boundary);
  const Quality before = quality(region);
  if (sureCellsReject(v, to.point, boundary, region, before))
    return false;
  const RestrictedState stateBefore = restrictedState(region);

  std::vector<CellHandle> touched;
  if (!Rdt.trialRelocate(v, to.point, to.kind, to.index, region, &touched))
    return false;
  if (relocatedRejects(touched, before))
  {
    Rdt.undoTrialMove();
    return false;
  }
  Rdt.completeTrialMove(touched);
  std::sort(touched.begin(), touched.end());
  const Quality after = quality(touched);
  const RestrictedState stateAfter = restrictedState(touched);
  const bool better = after.improvesOn(before);
  const bool valid = stateAfter.facetHalves == stateBefore.facetHalves &&
                     stateAfter.oneSided <= stateBefore.oneSided && stateAfter.edges == stateBefore.edges &&
                     meetsCriteria(touched);
  if (better && valid)
  {
    Rdt.keepTrialMove();
    return true;
  }
  Rdt.undoTrialMove();
  return false;
}

bool SliverPerturber::perturbVertex(VertexHandle v, CellHandle sliver)
{
  const VertexSupport support = Projection.supportOf(v);
  if (support.kind == VertexKind::Feature || support.kind == VertexKind::Far)
    return false;
  const int k = sliver->index(v);
  const auto p = cellPointsWith(sliver);
  double shortest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      shortest = std::min(shortest, distance(p[i], p[j]));
  // Steps scale with the local edge length: the sliver's shortest edge and the sizing.
  const double local = std::min(shortest, SizingField::at(v) > 0 ? SizingField::at(v) : shortest);
  const Vec3 x = toVec(v->point());
  const double steps[] = {0.02, 0.05, 0.1, 0.2, 0.3};

  // 1. Away from the circumcenter's pull: the squared circumradius grows (Li's move out
  //    of the sliver's circumsphere). 2. The volume grows.
  const Vec3 gradients[] = {
    unit(Projection.tangential(support, x, squaredRadiusGradient(p, k, 1e-4 * shortest))),
    unit(Projection.tangential(support, x, volumeGradient(p, k))),
  };
  for (const Vec3& g : gradients)
    if (norm(g) > 0)
      for (double s : steps)
        if (tryMove(v, support, x + (s * local) * g))
          return true;

  // 3. Random directions, the step cycling from small to a third of the local length.
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int attempt = 0; attempt < RandomAttempts; ++attempt)
  {
    const Vec3 d = unit(Projection.tangential(support, x, Vec3{gauss(Random), gauss(Random), gauss(Random)}));
    if (norm(d) == 0)
      continue;
    const double s = 0.01 * (1 + attempt % 10) * (1 + attempt / 10) * local;
    if (tryMove(v, support, x + s * d))
      return true;
  }
  return false;
}

bool SliverPerturber::perturbNeighbourInto(CellHandle sliver, std::set<int>& tried)
{
  const Delaunay& tr = Rdt.triangulation();
  const Vec3 center = toVec(sliver->info().circumcenter);
  const double radius = distance(center, toVec(sliver->vertex(0)->point()));
  std::vector<VertexHandle> candidates;
  for (int i = 0; i < 4; ++i)
    tr.finite_adjacent_vertices(sliver->vertex(i), std::back_inserter(candidates));
  auto nearer = [&](VertexHandle a, VertexHandle b) {
    const double da = distance(toVec(a->point()), center), db = distance(toVec(b->point()), center);
    return da != db ? da < db : a->info().id < b->info().id;
  };
  std::sort(candidates.begin(), candidates.end(), nearer);
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  int tries = 0;
  for (VertexHandle u : candidates)
  {
    if (sliver->has_vertex(u) || tries >= NeighbourAttempts || !tried.insert(u->info().id).second)
      continue;
    const VertexSupport support = Projection.supportOf(u);
    if (support.kind == VertexKind::Feature || support.kind == VertexKind::Far)
      continue;
    ++tries;
    const Vec3 x = toVec(u->point());
    const double gap = distance(x, center) - radius; // how far u is outside the sphere
    const Vec3 inward = unit(Projection.tangential(support, x, center - x));
    if (norm(inward) == 0)
      continue;
    for (double depth : {0.05, 0.15, 0.3})
      if (tryMove(u, support, x + (gap + depth * radius) * inward))
        return true;
  }
  return false;
}

PerturbationReport SliverPerturber::run(ProgressMonitor* monitor)
{
  Delaunay& tr = Rdt.triangulation();
  PerturbationReport report;
  auto worstAngle = [&] {
    double worst = 180;
    for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
      if (isMeshTet(c))
        worst = std::min(worst, minDihedral(c));
    return worst;
  };
  report.worstBefore = worstAngle();
  std::vector<CellHandle> slivers = findSlivers(tr, Settings.sliverBound);
  report.found = static_cast<int>(slivers.size());
  while (!slivers.empty() && report.rounds < Settings.maxRounds)
  {
    if (monitor && monitor->abortRequested())
      break;
    ++report.rounds;
    // Vertices are handles that survive every move; cells are not. Each sliver is kept
    // as its vertices and found again (if it still exists) when its turn comes.
    std::vector<std::array<VertexHandle, 4>> queue;
    for (CellHandle c : slivers)
      queue.push_back({c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)});
    std::set<int> tried;
    int kept = 0;
    for (const auto& s : queue)
    {
      CellHandle c;
      int i0, i1, i2, i3;
      if (!tr.is_cell(s[0], s[1], s[2], s[3], c, i0, i1, i2, i3) || !isMeshTet(c) ||
          minDihedral(c) >= Settings.sliverBound)
        continue;
      // Vertices in creation order: reproducible, and the same vertex order each time.
      std::array<VertexHandle, 4> order = s;
      std::sort(order.begin(), order.end(), [](VertexHandle a, VertexHandle b) { return a->info().id < b->info().id; });
      bool removed = false;
      for (VertexHandle v : order)
      {
        if (!tried.insert(v->info().id).second)
          continue;
        if (!tr.is_cell(s[0], s[1], s[2], s[3], c, i0, i1, i2, i3))
          break;
        if (perturbVertex(v, c))
        {
          ++kept;
          removed = true;
          break;
        }
      }
      // A sliver whose own vertices cannot move it (feature and crease vertices, a
      // surface at its bounds) can still be destroyed from outside: a neighbour moved
      // into its circumsphere ends it as a Delaunay tet.
      if (!removed && tr.is_cell(s[0], s[1], s[2], s[3], c, i0, i1, i2, i3) && isMeshTet(c) &&
          minDihedral(c) < Settings.sliverBound && perturbNeighbourInto(c, tried))
        ++kept;
    }
    report.moves += kept;
    slivers = findSlivers(tr, Settings.sliverBound);
    if (monitor)
      monitor->progress("perturbation", report.rounds,
                        std::min(1.0, static_cast<double>(report.rounds) / Settings.maxRounds));
    if (kept == 0)
      break;
  }
  report.left = static_cast<int>(slivers.size());
  report.worstAfter = worstAngle();
  return report;
}

} // namespace isotet::detail
