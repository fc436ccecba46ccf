// Algorithm 1 of the paper: initialize (2.3), then alternate refinement batches (2.4)
// with optimization (2.5), then perturb slivers (2.6).
#include "BadElements.h"
#include "IndependentSet.h"
#include "InitialSamples.h"
#include "MesherTriangulation.h"
#include "Optimizer.h"
#include "PscMembership.h"
#include "RefinementCriteria.h"
#include "RestrictedDelaunay.h"
#include "SizeEstimate.h"
#include "SizingField.h"
#include "SliverPerturber.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceOracle.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <sstream>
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

/// A patch that no restricted facet reaches is never refined: four samples on a torus
/// lie around its hole, and each Voronoi face between them holds a whole cross-section
/// of the tube without one of its edges crossing it. Such patches get four times as many
/// samples, again and again, until a restricted facet reaches each, it has a sample on
/// every triangle, or MostSeedsPerPatch (the sampling costs samples x triangles). Where
/// every patch is reached already, nothing changes.
void seedUnreachedPatches(RestrictedDelaunay& rdt, const InputComplex& complex, int& nextId)
{
  constexpr int MostSeedsPerPatch = 4096;
  std::vector<int> counts(complex.patchCount(), 4); // complexSamples' own count
  while (true)
  {
    rdt.update();
    std::vector<char> reached(complex.patchCount(), 0);
    for (const Facet& f : rdt.restrictedFacets())
    {
      const int patch = rdt.surfacePoint(f.first, f.second).patch;
      if (patch >= 0 && patch < complex.patchCount())
        reached[patch] = 1;
    }
    std::vector<SteinerInsertion> batch;
    for (int patch = 0; patch < complex.patchCount(); ++patch)
    {
      if (reached[patch] || counts[patch] >= MostSeedsPerPatch)
        continue;
      const std::vector<InitialSample> more = patchSamples(complex, patch, 4 * counts[patch]);
      for (size_t k = static_cast<size_t>(counts[patch]); k < more.size(); ++k)
        batch.push_back({toPoint(more[k].point), more[k].kind, more[k].index});
      counts[patch] *= 4;
    }
    if (batch.empty())
      return;
    insertBatch(rdt, batch, nextId);
  }
}

/// Final optimization rounds (each followed by refinement of what it broke), and
/// perturbation attempts (each followed by refinement of what the global checks find
/// and of the slivers left).
constexpr int FinalOptimizationRepeats = 3;
constexpr int PerturbationRepeats = 5;
/// The final optimization stops once no vertex moves more than this fraction of its sizing.
constexpr double SettledMove = 0.01;
/// Refinement with interleaved optimization whose count of bad elements has not reached
/// a new low in this many batches goes on without optimization. Measured: the shared
/// models reach a new low at least every 20 batches; on a 12-degree wedge the passes kept
/// breaking what the batches fixed, past 200 batches and 1.6 M moves, without end.
constexpr int StagnantBatches = 50;

enum class Stop
{
  Converged,
  VertexLimit,
  RoundLimit,
  Aborted,
  Stalled,
};

OptimizerSettings optimizerSettings(const MeshOptions& options, const ResolvedCriteria& criteria)
{
  OptimizerSettings settings;
  settings.rule = options.optimizer;
  settings.lockingMin = options.lockingMin;
  settings.lockingMax = options.lockingMax;
  settings.preserveTopology = criteria.preserveTopology;
  return settings;
}

/// Algorithm 1's loop: batches of independent Steiner points, each followed by
/// optimization passes, until no restricted element is bad, a limit is hit, or the
/// caller aborts; and the final optimization once the criteria hold.
class RefinementLoop
{
public:
  RefinementLoop(Delaunay& tr, RestrictedDelaunay& rdt, const PscMembership& membership, const MeshOptions& options,
                 const ResolvedCriteria& target, ProgressMonitor* monitor, MeshStatistics& stats, int& nextId)
    : Tr(tr)
    , Rdt(rdt)
    , Membership(membership)
    , Options(options)
    , Monitor(monitor)
    , Stats(stats)
    , NextId(nextId)
    , Random(options.seed)
    , Builder(rdt, Random)
    , Sizing(options.sizingGradation)
    , Optimizer(rdt, optimizerSettings(options, target))
  {
  }

  /// Refines until the criteria hold, with `passes` optimizer passes after each batch;
  /// progress fractions are mapped into [from, to]. The first batch also takes `slivers`
  /// (mesh tets, as vertex quadruples) that still exist, as bad tets.
  Stop refine(const ResolvedCriteria& criteria, int passes, const std::string& phase, double from, double to,
              const std::vector<std::array<VertexHandle, 4>>& slivers = {})
  {
    size_t mostBad = 0, fewestBad = std::numeric_limits<size_t>::max();
    int sinceFewest = 0;
    bool firstBatch = true;
    const unsigned token = ++CriteriaToken; // this call's criteria: cached badness is for them
    while (true)
    {
      auto lap = Clock::now();
      auto time = [&lap](double& seconds) {
        const auto now = Clock::now();
        seconds += std::chrono::duration<double>(now - lap).count();
        lap = now;
      };
      Rdt.update();
      time(Stats.secondsUpdate);
      BadElements bad = findBadElements(Rdt, criteria, Membership, token);
      if (firstBatch)
        addSlivers(slivers, bad);
      firstBatch = false;
      time(Stats.secondsBadElements);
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
      if (bad.count() < fewestBad)
      {
        fewestBad = bad.count();
        sinceFewest = 0;
      }
      else if (++sinceFewest >= StagnantBatches && passes > 0)
      {
        // Pure refinement ends (paper 2.4); the optimization that undid it is left out.
        passes = 0;
        if (Monitor)
          Monitor->warning("refinement with interleaved optimization made no progress in " +
                           std::to_string(StagnantBatches) + " batches (" + std::to_string(bad.count()) +
                           " bad elements): it goes on without optimization");
      }

      const auto batch = Builder.build(bad, static_cast<size_t>(Options.maxVertices - meshVertices));
      time(Stats.secondsIndependentSet);
      std::vector<VertexHandle> newVertices;
      const BatchCounts inserted = insertBatch(Rdt, batch, NextId, &newVertices);
      time(Stats.secondsInsertion);
      if (inserted.total() == 0)
        return Stop::Stalled;
      Stats.insertedOnCreases += inserted.crease;
      Stats.insertedOnSurface += inserted.surface;
      Stats.insertedInVolume += inserted.interior;
      ++Stats.rounds;
      Rdt.update();
      time(Stats.secondsUpdate);
      for (VertexHandle v : newVertices)
        Optimizer.unlockAround(v);
      optimize(criteria, passes, 0.0, true);

      mostBad = std::max(mostBad, bad.count());
      if (Monitor)
      {
        const double done = 1.0 - static_cast<double>(bad.count()) / static_cast<double>(mostBad);
        Monitor->progress(phase, Stats.rounds, from + (to - from) * std::clamp(done, 0.0, 1.0));
      }
    }
  }

  /// Algorithm 1's "optimize mesh": up to `passes` passes on an up-to-date restricted
  /// triangulation, each leaving it up to date; stops early once the largest move is
  /// under `settled` times the local sizing (0: never). Between batches the optimizer
  /// leaves out more of the short moves.
  void optimize(const ResolvedCriteria& criteria, int passes, double settled, bool betweenBatches = false)
  {
    if (Options.optimizer == isotet::Optimizer::None || passes <= 0)
      return;
    const auto start = Clock::now();
    Sizing.update(Tr, criteria);
    for (int k = 0; k < passes; ++k)
    {
      const PassReport report = Optimizer.pass(criteria, betweenBatches);
      ++Stats.optimizationPasses;
      Stats.verticesMoved += report.moved;
      Stats.lockedFraction = report.movable > 0 ? static_cast<double>(report.locked) / report.movable : 0.0;
      if (report.moved == 0 || report.largestMove < settled)
        break;
      if (Monitor && Monitor->abortRequested())
        break;
    }
    Stats.secondsOptimization += secondsSince(start);
  }

  /// Slivers among the bad tets, after the others, in the order given (unless already bad).
  void addSlivers(const std::vector<std::array<VertexHandle, 4>>& slivers, BadElements& bad) const
  {
    for (const auto& s : slivers)
    {
      CellHandle c;
      int i0, i1, i2, i3;
      if (!Tr.is_cell(s[0], s[1], s[2], s[3], c, i0, i1, i2, i3) || !isMeshTet(c) ||
          std::any_of(bad.tets.begin(), bad.tets.end(), [&](const BadTet& t) { return t.cell == c; }))
        continue;
      bad.tets.push_back({c, 1.0});
    }
  }

  /// The sizing as optimization left it, for the perturbation's step lengths.
  void updateSizing(const ResolvedCriteria& criteria) { Sizing.update(Tr, criteria); }

private:
  Delaunay& Tr;
  RestrictedDelaunay& Rdt;
  const PscMembership& Membership;
  const MeshOptions& Options;
  ProgressMonitor* Monitor;
  MeshStatistics& Stats;
  int& NextId;
  std::mt19937 Random;
  unsigned CriteriaToken = 0;
  IndependentSetBuilder Builder;
  SizingField Sizing;
  MeshOptimizer Optimizer;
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
/// is not positively oriented in world coordinates is left out (counted in `dropped`);
/// its other two facets, in the same plane, then bound the mesh there. Sliver
/// perturbation (paper 2.6) removes such tets where it runs.
TetMesh extractMesh(const RestrictedDelaunay& rdt, const Similarity& frame, int& dropped)
{
  const Delaunay& tr = rdt.triangulation();
  const SurfaceOracle& oracle = rdt.oracle();
  // Points numbered by vertex id (insertion order, dense): deterministic.
  int idCount = 0;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    idCount = std::max(idCount, v->info().id + 1);
  std::vector<Point> world(idCount); // by vertex id
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    world[v->info().id] = toPoint(frame.toWorld(toVec(v->point())));
  auto worldPoint = [&](VertexHandle v) -> const Point& { return world[v->info().id]; };
  auto isOutput = [&](CellHandle c) {
    if (tr.is_infinite(c) || !isMeshTet(c))
      return false;
    return CGAL::orientation(worldPoint(c->vertex(0)), worldPoint(c->vertex(1)), worldPoint(c->vertex(2)),
                             worldPoint(c->vertex(3))) == CGAL::POSITIVE;
  };

  TetMesh mesh;
  dropped = 0;
  // Counted first, so that the tet arrays are allocated once: the triangulation is at its
  // largest here, and the doubling of growing arrays made the run's peak.
  size_t outputTets = 0;
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    if (isOutput(c))
      ++outputTets;
    else if (isMeshTet(c))
      ++dropped;
  mesh.tets.reserve(outputTets);
  mesh.tetSubdomain.reserve(outputTets);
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
      {
        // Counted from the side of the cell created first, so once.
        if (c->info().facets[i].restricted && c->time_stamp() < n->time_stamp())
          ++mesh.stats.restrictedFacetsInside;
        continue;
      }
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
        mesh.boundaryPatch.push_back(rdt.surfacePoint(r).patch);
      else
      {
        ++mesh.stats.boundaryFacetsNotRestricted;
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

/// The estimate for a run on the complex in the canonical frame.
SizeEstimate estimateInFrame(const InputComplex& complex, const ResolvedCriteria& criteria,
                             const SurfaceOracle* oracle, const MeshOptions& options)
{
  const SizeModel model(complex, criteria, oracle, options);
  SizeEstimate estimate = model.estimate();
  model.findScaleToFit(estimate, 0.9 * options.maxVertices);
  return estimate;
}

std::string roughly(double count)
{
  std::ostringstream text;
  text.precision(2);
  if (count >= 1e6)
    text << count / 1e6 << " M";
  else if (count >= 1e4)
    text << std::lround(count / 1e3) << " K";
  else
    text << std::lround(count);
  return text.str();
}

/// The warnings a large or over-limit estimate deserves, before meshing starts. Sizes
/// are named in world units (`frameScale` maps canonical lengths back).
void warnAboutEstimate(const SizeEstimate& e, const ResolvedCriteria& criteria, const MeshOptions& options,
                       double frameScale, ProgressMonitor* monitor)
{
  if (!monitor)
    return;
  std::ostringstream cost;
  cost.precision(2);
  cost << "~" << roughly(e.vertices) << " vertices and ~" << roughly(e.tets) << " tets (~" << e.seconds << " s, ~"
       << e.megabytes << " MB on a 2-core reference machine)";
  if (e.vertices > options.maxVertices)
  {
    std::ostringstream fit;
    fit.precision(3);
    if (criteria.sizeField)
      fit << "sizes about " << e.sizeScaleToFit << " times larger";
    else
      fit << "a maximum edge length of about " << e.sizeScaleToFit * criteria.sizeConstant * frameScale;
    if (e.approximationScaleToFit > 1)
    {
      if (criteria.approximationField)
        fit << " and approximation errors about " << e.approximationScaleToFit << " times larger";
      else
        fit << " and an approximation error of about "
            << e.approximationScaleToFit * criteria.approximationConstant * frameScale;
    }
    monitor->warning("the criteria call for " + cost.str() + ", more than the vertex limit (MaxVertices " +
                     std::to_string(options.maxVertices) + "): refinement will stop there, coarser than asked; " +
                     fit.str() + " would fit");
  }
  else if (e.tets > LargeRunTets)
    monitor->warning("a large run: the criteria call for " + cost.str() +
                     "; lengths are absolute, in the input's units");
}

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
  if (complex.triangles().empty())
    throw std::runtime_error("the input complex has no triangles");

  const auto start = Clock::now();
  const ResolvedCriteria target = resolveCriteria(criteria, complex);
  MeshStatistics stats;

  const SurfaceOracle oracle(complex);
  stats.estimate = estimateInFrame(complex, target, &oracle, options);
  if (monitor)
    monitor->estimated(stats.estimate);
  warnAboutEstimate(stats.estimate, target, options, frame.scale, monitor);
  if (monitor)
    monitor->progress("initialization", 0, 0.0);
  const PscMembership membership(complex);
  Delaunay tr;
  int nextId = 0;
  seedTriangulation(tr, complex, nextId);
  stats.initialVertices = static_cast<int>(tr.number_of_vertices()) - 8;
  RestrictedDelaunay rdt(tr, oracle, complex);
  rdt.setThreads(options.threads);
  seedUnreachedPatches(rdt, complex, nextId);
  RefinementLoop loop(tr, rdt, membership, options, target, monitor, stats, nextId);
  const int passes = options.optimizationIterations;
  auto optimizerSeconds = [&] { return stats.secondsOptimization; };

  // Paper 2.3: a first refinement with every criterion relaxed by a factor two. It is
  // part of the initialization, so Algorithm 1's optimization starts after it: measured,
  // optimizing here too cost a third more time for 1-5% fewer vertices.
  // Why the last refinement stopped: a stalled one leaves a valid mesh, whose slivers
  // are still perturbed.
  Stop lastStop = Stop::Converged;
  auto refined = [&](Stop stop) {
    lastStop = stop;
    return reportStop(stop, options, monitor, stats);
  };
  bool goOn = refined(loop.refine(target.relaxed(2.0), 0, "initialization", 0.0, 0.15));
  stats.relaxedRounds = stats.rounds;
  stats.secondsInitialization = secondsSince(start) - optimizerSeconds();

  const auto refinementStart = Clock::now();
  const double optimizationBefore = optimizerSeconds();
  if (goOn)
    goOn = refined(loop.refine(target, passes, "refinement", 0.15, 0.6));

  // Algorithm 1 closes with optimization once the criteria hold; what it breaks is
  // refined again (with fewer interleaved passes each time, none the last time, so the
  // loop ends with every criterion met).
  for (int repeat = 0; goOn && options.optimizer != Optimizer::None && options.finalOptimizationIterations > 0 &&
                       repeat < FinalOptimizationRepeats;
       ++repeat)
  {
    if (monitor)
      monitor->progress("optimization", stats.rounds, 0.6 + 0.1 * repeat);
    loop.optimize(target, options.finalOptimizationIterations, SettledMove);
    if (findBadElements(rdt, target, membership).empty())
      break;
    const int interleaved = repeat + 1 < FinalOptimizationRepeats ? passes : 0;
    goOn = refined(loop.refine(target, interleaved, "refinement", 0.6, 0.8));
  }
  stats.secondsRefinement = secondsSince(refinementStart) - (optimizerSeconds() - optimizationBefore);

  if ((goOn || lastStop == Stop::Stalled) && options.perturbSlivers)
  {
    const auto perturbationStart = Clock::now();
    loop.updateSizing(target);
    PerturbationSettings settings;
    settings.sliverBound = options.sliverBound;
    settings.maxRounds = options.maxPerturbationRounds;
    settings.seed = options.seed;
    settings.preserveTopology = target.preserveTopology;
    for (int attempt = 0; attempt < PerturbationRepeats; ++attempt)
    {
      if (monitor)
        monitor->progress("perturbation", attempt, 0.8);
      SliverPerturber perturber(rdt, target, settings);
      const PerturbationReport report = perturber.run(monitor);
      if (attempt == 0)
        stats.slivers = report.found;
      stats.perturbationMoves += report.moves;
      stats.sliversLeft = report.left;
      // Every move keeps the criteria where it re-triangulates, but the disk condition
      // and the topology test are global, so they are checked here. Slivers no move
      // removed are refined away before the next attempt: each joins the first batch as
      // a bad tet, its circumcenter placed as any bad tet's (where that point would
      // encroach the surface or a crease, the element encroached is refined instead).
      // (Attempts free to break a criterion, refinement repairing it, were tried until
      // 2026-12-15: the repairs cost the elephant 9-10% more vertices over seeds 1-3,
      // and a star at 3% sizing kept 11 slivers, down to 0.71 degrees.)
      const bool last = attempt + 1 == PerturbationRepeats;
      std::vector<std::array<VertexHandle, 4>> resisting;
      if (!last && settings.maxRounds > 0) // no rounds: the slivers are left as they are
        for (CellHandle c : findSlivers(tr, options.sliverBound))
          resisting.push_back({c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)});
      if (resisting.empty() && findBadElements(rdt, target, membership).empty())
        break;
      goOn = refined(loop.refine(target, 0, "refinement", 0.8, 0.9, resisting));
      if (!goOn)
        break;
      stats.sliversLeft = static_cast<int>(findSlivers(tr, options.sliverBound).size());
    }
    stats.sliversRemoved = std::max(0, stats.slivers - stats.sliversLeft);
    stats.secondsPerturbation = secondsSince(perturbationStart);
    if (stats.sliversLeft > 0 && monitor)
      monitor->warning("sliver perturbation left " + std::to_string(stats.sliversLeft) +
                       " tets with a dihedral angle under " + std::to_string(options.sliverBound) + " degrees");
  }
  rdt.update();
  rdt.releaseUpdateBuffers(); // no update follows: their memory would add to the extraction's
  TetMesh mesh = extractMesh(rdt, frame, stats.droppedTets);
  stats.boundaryFacetsNotRestricted = mesh.stats.boundaryFacetsNotRestricted;
  stats.restrictedFacetsInside = mesh.stats.restrictedFacetsInside;
  mesh.stats = stats;
  if (monitor)
    monitor->progress(stats.secondsPerturbation > 0 ? "perturbation"
                      : stats.optimizationPasses > 0 ? "optimization"
                                                     : "refinement",
                      stats.rounds, 1.0);
  return mesh;
}

} // namespace
} // namespace detail

SizeEstimate estimateMesh(const InputComplex& complex, const Criteria& criteria, const MeshOptions& options)
{
  const Similarity frame = complex.canonicalFrame();
  const InputComplex local = complex.inFrame(frame);
  const detail::ResolvedCriteria target = detail::resolveCriteria(detail::criteriaInFrame(criteria, frame), local);
  // The oracle (an AABB tree) is only needed to sample a sizing field inside the volume.
  if (!target.sizeField)
    return detail::estimateInFrame(local, target, nullptr, options);
  const SurfaceOracle oracle(local);
  return detail::estimateInFrame(local, target, &oracle, options);
}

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
