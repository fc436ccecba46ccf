// Algorithm 1 of the paper: initialize (2.3), then alternate refinement batches (2.4)
// with optimization (2.5, the next issue), then perturb slivers (2.6, likewise).
#include "BadElements.h"
#include "IndependentSet.h"
#include "InitialSamples.h"
#include "MesherTriangulation.h"
#include "PscMembership.h"
#include "RefinementCriteria.h"
#include "RestrictedDelaunay.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceOracle.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

namespace isotet {

namespace detail {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Delaunay triangulation of the initial samples (paper 2.3), vertices tagged.
void seedTriangulation(Delaunay& tr, const InputComplex& complex, int& nextId)
{
  std::vector<InitialSample> samples = farCorners(complex);
  const auto onComplex = complexSamples(complex);
  samples.insert(samples.end(), onComplex.begin(), onComplex.end());
  std::vector<SteinerInsertion> points;
  for (const InitialSample& s : samples)
    points.push_back({toPoint(s.point), s.kind, s.index});
  insertBatch(tr, points, nextId);
}

enum class Stop
{
  Converged,
  VertexLimit,
  RoundLimit,
  Aborted,
  Stalled,
};

/// The refinement side of Algorithm 1: batches of independent Steiner points until no
/// restricted element is bad, a limit is hit, or the caller aborts.
class RefinementLoop
{
public:
  RefinementLoop(Delaunay& tr, RestrictedDelaunay& rdt, const PscMembership& membership,
                 const MeshOptions& options, ProgressMonitor* monitor, MeshStatistics& stats, int& nextId)
    : Tr(tr)
    , Rdt(rdt)
    , Membership(membership)
    , Options(options)
    , Monitor(monitor)
    , Stats(stats)
    , NextId(nextId)
    , Random(options.seed)
    , Builder(rdt, Random)
  {
  }

  /// Refines until the criteria hold; progress fractions are mapped into [from, to].
  Stop refine(const ResolvedCriteria& criteria, const std::string& phase, double from, double to)
  {
    size_t mostBad = 0;
    while (true)
    {
      Rdt.update();
      const BadElements bad = findBadElements(Rdt, criteria, Membership);
      Stats.remainingBadElements = static_cast<int>(bad.count());
      if (bad.empty())
        return Stop::Converged;
      if (Monitor && Monitor->abortRequested())
        return Stop::Aborted;
      const long meshVertices = static_cast<long>(Tr.number_of_vertices()) - 8;
      if (meshVertices >= Options.maxVertices)
        return Stop::VertexLimit;
      if (Stats.rounds >= Options.maxRounds)
        return Stop::RoundLimit;

      const auto batch = Builder.build(bad, static_cast<size_t>(Options.maxVertices - meshVertices));
      const BatchCounts inserted = insertBatch(Tr, batch, NextId);
      if (inserted.total() == 0)
        return Stop::Stalled;
      Stats.insertedOnCreases += inserted.crease;
      Stats.insertedOnSurface += inserted.surface;
      Stats.insertedInVolume += inserted.interior;
      ++Stats.rounds;
      optimize();

      mostBad = std::max(mostBad, bad.count());
      if (Monitor)
      {
        const double done = 1.0 - static_cast<double>(bad.count()) / static_cast<double>(mostBad);
        Monitor->progress(phase, Stats.rounds, from + (to - from) * std::clamp(done, 0.0, 1.0));
      }
    }
  }

private:
  /// Algorithm 1's "optimize mesh" between batches. Only Optimizer::None exists so far
  /// (generateMesh rejects the others); NODT plugs in here and must leave Rdt to update.
  void optimize() {}

  Delaunay& Tr;
  RestrictedDelaunay& Rdt;
  const PscMembership& Membership;
  const MeshOptions& Options;
  ProgressMonitor* Monitor;
  MeshStatistics& Stats;
  int& NextId;
  std::mt19937 Random;
  IndependentSetBuilder Builder;
};

/// Reports why refinement stopped early, sets the flags; true when meshing goes on.
bool reportStop(Stop stop, const MeshOptions& options, ProgressMonitor* monitor, MeshStatistics& stats)
{
  auto warn = [&](const std::string& m) {
    if (monitor)
      monitor->warning(m);
  };
  const std::string left = std::to_string(stats.remainingBadElements) +
                           " restricted elements still violate the criteria; the mesh is valid but coarser than asked";
  switch (stop)
  {
  case Stop::Converged: return true;
  case Stop::VertexLimit:
    stats.hitVertexLimit = true;
    warn("refinement stopped at the vertex limit (" + std::to_string(options.maxVertices) + "): " + left);
    return false;
  case Stop::RoundLimit:
    stats.hitRoundLimit = true;
    warn("refinement stopped at the round limit (" + std::to_string(options.maxRounds) + "): " + left);
    return false;
  case Stop::Aborted:
    stats.aborted = true;
    warn("meshing aborted by the caller: " + left);
    return false;
  case Stop::Stalled:
    warn("refinement stalled (no Steiner point of a bad element could be inserted): " + left);
    return false;
  }
  return false;
}

/// The restricted tets (sub-domain > 0, no far corner) as plain arrays in world
/// coordinates, with their boundary: facets towards a cell not output or of another
/// sub-domain.
///
/// A tet whose four vertices are (numerically) coplanar can be restricted: four
/// cocircular points on a flat face make a zero-volume sliver with a fine radius-edge
/// ratio. Mapping it back to world coordinates may flatten or invert it, so a tet that
/// is not positively oriented in world coordinates is left out; its other two facets,
/// in the same plane, then bound the mesh there. (Sliver perturbation, paper 2.6, is
/// what removes such tets properly; it is not implemented yet.)
TetMesh extractMesh(const Delaunay& tr, const SurfaceOracle& oracle, const Similarity& frame)
{
  std::map<int, Point> world; // by vertex id
  auto worldPoint = [&](VertexHandle v) -> const Point& {
    auto it = world.find(v->info().id);
    if (it == world.end())
      it = world.emplace(v->info().id, toPoint(frame.toWorld(toVec(v->point())))).first;
    return it->second;
  };
  auto isOutput = [&](CellHandle c) {
    if (tr.is_infinite(c) || c->info().subdomain <= 0)
      return false;
    for (int i = 0; i < 4; ++i)
      if (c->vertex(i)->info().kind == VertexKind::Far)
        return false;
    return CGAL::orientation(worldPoint(c->vertex(0)), worldPoint(c->vertex(1)), worldPoint(c->vertex(2)),
                             worldPoint(c->vertex(3))) == CGAL::POSITIVE;
  };

  TetMesh mesh;
  // Points numbered by vertex id (insertion order, dense): deterministic.
  int idCount = 0;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    idCount = std::max(idCount, v->info().id + 1);
  std::vector<VertexHandle> used(idCount);
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    if (isOutput(c))
      for (int i = 0; i < 4; ++i)
        used[c->vertex(i)->info().id] = c->vertex(i);
  std::vector<int> indexOf(idCount, -1);
  for (int id = 0; id < idCount; ++id)
  {
    const VertexHandle v = used[id];
    if (v == VertexHandle())
      continue;
    indexOf[id] = static_cast<int>(mesh.points.size());
    mesh.points.push_back(toVec(worldPoint(v)));
    mesh.pointDimension.push_back(static_cast<int>(v->info().kind));
    mesh.pointFeatureIndex.push_back(v->info().index);
  }
  auto index = [&](VertexHandle v) { return indexOf[v->info().id]; };

  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
  {
    if (!isOutput(c))
      continue;
    mesh.tets.push_back({index(c->vertex(0)), index(c->vertex(1)), index(c->vertex(2)), index(c->vertex(3))});
    mesh.tetSubdomain.push_back(c->info().subdomain);

    for (int i = 0; i < 4; ++i)
    {
      const CellHandle n = c->neighbor(i);
      const bool neighbourOutput = isOutput(n);
      if (neighbourOutput && n->info().subdomain == c->info().subdomain)
        continue;
      // An interface between two sub-domains is written once, from the lower id's side.
      if (neighbourOutput && n->info().subdomain < c->info().subdomain)
        continue;
      auto f = facetVertices(c, i);
      // Outward from c: the opposite vertex on the negative side.
      if (CGAL::orientation(worldPoint(f[0]), worldPoint(f[1]), worldPoint(f[2]), worldPoint(c->vertex(i))) ==
          CGAL::POSITIVE)
        std::swap(f[0], f[1]);
      mesh.boundaryTriangles.push_back({index(f[0]), index(f[1]), index(f[2])});
      const FacetRecord& r = c->info().facets[i];
      if (r.restricted)
        mesh.boundaryPatch.push_back(r.patch);
      else
      {
        const Vec3 centroid = (1.0 / 3.0) * (toVec(f[0]->point()) + toVec(f[1]->point()) + toVec(f[2]->point()));
        mesh.boundaryPatch.push_back(oracle.closestOnSurface(centroid).feature);
      }
    }
  }
  return mesh;
}

} // namespace
} // namespace detail

namespace detail {
namespace {

/// The user's criteria expressed in the canonical frame: lengths divided by its scale,
/// fields evaluated at the world point. Ratios and flags do not change.
Criteria criteriaInFrame(const Criteria& world, const Similarity& frame)
{
  Criteria local = world;
  if (world.maxEdgeLength > 0)
    local.maxEdgeLength = world.maxEdgeLength / frame.scale;
  if (world.approximationError > 0)
    local.approximationError = world.approximationError / frame.scale;
  if (world.sizingField)
    local.sizingField = [f = world.sizingField, frame](const Vec3& x) { return f(frame.toWorld(x)) / frame.scale; };
  if (world.approximationField)
    local.approximationField = [f = world.approximationField, frame](const Vec3& x) {
      return f(frame.toWorld(x)) / frame.scale;
    };
  return local;
}

/// Algorithm 1 on a complex already in the canonical frame; the mesh comes out in world
/// coordinates.
TetMesh meshInCanonicalFrame(const InputComplex& complex, const Criteria& criteria, const MeshOptions& options,
                             ProgressMonitor* monitor, const Similarity& frame)
{
  if (options.optimizer != Optimizer::None)
    throw std::runtime_error("mesh optimization (NODT / Lloyd) is not implemented yet (refinement only)");
  if (options.perturbSlivers)
    throw std::runtime_error("sliver perturbation is not implemented yet (refinement only)");
  if (complex.triangles().empty())
    throw std::runtime_error("the input complex has no triangles");

  const auto start = Clock::now();
  const ResolvedCriteria target = resolveCriteria(criteria, complex);
  MeshStatistics stats;

  if (monitor)
    monitor->progress("initialization", 0, 0.0);
  const SurfaceOracle oracle(complex);
  const PscMembership membership(complex);
  Delaunay tr;
  int nextId = 0;
  seedTriangulation(tr, complex, nextId);
  stats.initialVertices = static_cast<int>(tr.number_of_vertices()) - 8;
  RestrictedDelaunay rdt(tr, oracle, complex);
  RefinementLoop loop(tr, rdt, membership, options, monitor, stats, nextId);

  // Paper 2.3: a first refinement with every criterion relaxed by a factor two.
  bool goOn = reportStop(loop.refine(target.relaxed(2.0), "initialization", 0.0, 0.2), options, monitor, stats);
  stats.relaxedRounds = stats.rounds;
  stats.secondsInitialization = secondsSince(start);

  const auto refinementStart = Clock::now();
  if (goOn)
    reportStop(loop.refine(target, "refinement", 0.2, 1.0), options, monitor, stats);
  rdt.update();
  TetMesh mesh = extractMesh(tr, oracle, frame);
  stats.secondsRefinement = secondsSince(refinementStart);
  mesh.stats = stats;
  if (monitor)
    monitor->progress("refinement", stats.rounds, 1.0);
  return mesh;
}

} // namespace
} // namespace detail

TetMesh generateMesh(const InputComplex& complex, const Criteria& criteria, const MeshOptions& options,
                     ProgressMonitor* monitor)
{
  // Meshing in a frame where the input is centred and of unit extent makes the result
  // independent of the input's units and position (and keeps circumcentres accurate far
  // from the origin); the mesh is mapped back at the end.
  const Similarity frame = complex.canonicalFrame();
  return detail::meshInCanonicalFrame(complex.inFrame(frame), detail::criteriaInFrame(criteria, frame), options,
                                      monitor, frame);
}

} // namespace isotet
