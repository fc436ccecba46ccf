// The refinement's incremental bookkeeping (issue: speed and scale): after many batches
// and moves, the restricted state that update() kept by visiting only the noted stars,
// in parallel or not, equals a fresh computation; cached badness equals recomputed
// badness; and the mesh does not depend on the thread count.
#include "../../core/src/BadElements.h"
#include "../../core/src/ContainerOrder.h"
#include "../../core/src/Optimizer.h"
#include "../../core/src/PscMembership.h"
#include "InternalMeshHarness.h"
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/Mesher.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace isotet::testing {
namespace {

Criteria cylinderCriteria()
{
  Criteria c;
  c.maxEdgeLength = 0.2;
  c.approximationError = 0.01;
  return c;
}

/// Refinement batches as the mesher runs them (incremental updates, cached badness),
/// with an optimizer pass after every third; stops after `batches` or when converged.
int refineInBatches(InternalMesh& m, const PscMembership& membership, int batches, unsigned token)
{
  std::mt19937 random(7);
  IndependentSetBuilder builder(m.rdt, random);
  MeshOptimizer optimizer(m.rdt, OptimizerSettings{});
  int done = 0;
  for (; done < batches; ++done)
  {
    m.rdt.update();
    const BadElements bad = findBadElements(m.rdt, m.criteria, membership, token);
    if (bad.empty())
      break;
    insertBatch(m.rdt, builder.build(bad, 1000000), m.nextId);
    m.rdt.update();
    if (done % 3 == 2)
    {
      SizingField(1.0).update(m.tr, m.criteria);
      optimizer.pass(m.criteria);
    }
  }
  return done;
}

void expectSameBadElements(const BadElements& cached, const BadElements& fresh)
{
  ASSERT_EQ(cached.edges.size(), fresh.edges.size());
  ASSERT_EQ(cached.facets.size(), fresh.facets.size());
  ASSERT_EQ(cached.tets.size(), fresh.tets.size());
  for (size_t k = 0; k < fresh.facets.size(); ++k)
  {
    EXPECT_EQ(cached.facets[k].score, fresh.facets[k].score) << "facet " << k;
    EXPECT_EQ(cached.facets[k].point, fresh.facets[k].point) << "facet " << k;
  }
  for (size_t k = 0; k < fresh.tets.size(); ++k)
  {
    EXPECT_EQ(cached.tets[k].cell, fresh.tets[k].cell) << "tet " << k;
    EXPECT_EQ(cached.tets[k].score, fresh.tets[k].score) << "tet " << k;
  }
}

class IncrementalRefinement : public ::testing::TestWithParam<int>
{
};

TEST_P(IncrementalRefinement, ManyBatchesLeaveTheStateOfAFreshComputation)
{
  // Random surface points and a coarse interior grid: batches of hundreds of points, so
  // the parallel loops run (they start at 256 items).
  InternalMesh m(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  m.rdt.setThreads(GetParam());
  const PscMembership membership(m.complex);
  const long scansBefore = m.rdt.scanningUpdates();
  const int batches = refineInBatches(m, membership, 15, 1);
  ASSERT_EQ(batches, 15) << "converged early: the test needs bad elements left";
  EXPECT_EQ(m.rdt.scanningUpdates(), scansBefore) << "every update should have used the noted stars";
  EXPECT_GE(m.rdt.incrementalUpdates(), 2 * batches);
  EXPECT_GT(m.tr.number_of_vertices(), 600u);

  const Mismatches after = compareWithFreshComputation(m);
  EXPECT_EQ(after.circumcenters, 0);
  EXPECT_EQ(after.subdomains, 0);
  EXPECT_EQ(after.facets, 0);
  EXPECT_EQ(after.edges, 0);
  EXPECT_EQ(after.vertexCaches, 0);

  const BadElements cached = findBadElements(m.rdt, m.criteria, membership, 1);
  const BadElements fresh = findBadElements(m.rdt, m.criteria, membership, 0);
  EXPECT_GT(fresh.count(), 0u);
  expectSameBadElements(cached, fresh);
}

INSTANTIATE_TEST_SUITE_P(Threads, IncrementalRefinement, ::testing::Values(1, 2));

TEST(IncrementalRefinementCheck, SeesAStarTheNotesMissed)
{
  // The check above can fail: a vertex inserted behind the update's back, with another
  // vertex noted in its place (so the vertex count agrees), leaves its star stale.
  InternalMesh m(shapes::cylinder(0.5, 2.0, 32, 8), 0, 10.0, 1, cylinderCriteria());
  ASSERT_EQ(compareWithFreshComputation(m).total(), 0) << "the harness itself";
  const long incrementalBefore = m.rdt.incrementalUpdates();
  insertBatch(m.tr, {{toPoint({0.1, 0.05, 0.2}), VertexKind::Interior, -1}}, m.nextId);
  m.rdt.noteInserted(m.tr.finite_vertices_begin());
  m.rdt.update();
  EXPECT_EQ(m.rdt.incrementalUpdates(), incrementalBefore + 1);
  EXPECT_GT(compareWithFreshComputation(m).circumcenters, 0);
}

TEST(IncrementalRefinementCheck, UnnotedInsertionsAreFoundByAScan)
{
  InternalMesh m(shapes::cylinder(0.5, 2.0, 32, 8), 0, 10.0, 1, cylinderCriteria());
  const long scansBefore = m.rdt.scanningUpdates();
  insertBatch(m.tr, {{toPoint({0.1, 0.05, 0.2}), VertexKind::Interior, -1}}, m.nextId);
  m.rdt.update();
  EXPECT_EQ(m.rdt.scanningUpdates(), scansBefore + 1);
  EXPECT_EQ(compareWithFreshComputation(m).total(), 0);
}

/// Every restricted record, keyed by vertex ids (no vertex is ever removed, so ids name
/// the same points before and after moves): sub-domains, facet records by the vertex
/// opposite, crease edges. Circumcenters are left out (their last bits follow CGAL's
/// vertex order in the cell).
struct RestrictedSnapshot
{
  struct FacetState
  {
    bool restricted;
    int patch;
    std::array<double, 3> surfacePoint;
    bool operator==(const FacetState& o) const
    {
      return restricted == o.restricted && patch == o.patch && (!restricted || surfacePoint == o.surfacePoint);
    }
  };
  std::map<std::array<int, 4>, std::pair<int, std::map<int, FacetState>>> cells;
  std::map<EdgeKey, std::pair<int, std::array<double, 3>>> edges;
  std::map<int, int> incidentEdges;
  bool operator==(const RestrictedSnapshot& o) const
  {
    return cells == o.cells && edges == o.edges && incidentEdges == o.incidentEdges;
  }
};

RestrictedSnapshot snapshot(const InternalMesh& m)
{
  RestrictedSnapshot s;
  for (auto c = m.tr.all_cells_begin(); c != m.tr.all_cells_end(); ++c)
  {
    std::array<int, 4> key{};
    std::map<int, RestrictedSnapshot::FacetState> facets;
    for (int i = 0; i < 4; ++i)
    {
      key[i] = c->vertex(i)->info().id;
      const FacetRecord& r = c->info().facets[i];
      RestrictedSnapshot::FacetState& state = facets[key[i]];
      state = {r.restricted != 0, -1, {0, 0, 0}};
      if (r.restricted)
      {
        const FacetSurfacePoint& hit = m.rdt.surfacePoint(r);
        state.patch = hit.patch;
        state.surfacePoint = {hit.point.x(), hit.point.y(), hit.point.z()};
      }
    }
    std::sort(key.begin(), key.end());
    s.cells[key] = {c->info().subdomain, facets};
  }
  for (const auto& [key, e] : m.rdt.restrictedEdges())
    s.edges[key] = {e.crease, {e.creasePoint.x(), e.creasePoint.y(), e.creasePoint.z()}};
  for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
    s.incidentEdges[v->info().id] = v->info().restrictedEdges;
  return s;
}

/// Interior and surface vertices, and for each a random displacement of a third of the
/// distance to its nearest neighbour: most such moves change the triangulation.
std::vector<std::pair<VertexHandle, Point>> someMoves(InternalMesh& m, size_t count, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<std::pair<VertexHandle, Point>> moves;
  for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end() && moves.size() < count; ++v)
  {
    if (v->info().kind != VertexKind::Interior && v->info().kind != VertexKind::Surface)
      continue;
    std::vector<VertexHandle> adjacent;
    m.tr.finite_adjacent_vertices(v, std::back_inserter(adjacent));
    double nearest = std::numeric_limits<double>::infinity();
    for (VertexHandle u : adjacent)
      nearest = std::min(nearest, distance(toVec(u->point()), toVec(v->point())));
    Vec3 d{gauss(random), gauss(random), gauss(random)};
    d = (1.0 / norm(d)) * d;
    moves.push_back({v, toPoint(toVec(v->point()) + (nearest / 3) * d)});
  }
  return moves;
}

/// How far a trial goes before it is undone.
enum class TrialStage
{
  Relocated,    ///< the vertex moved, no record computed (trialRelocate)
  FacetsAround, ///< and the facets through it (computeTrialFacetsAround)
  Complete,     ///< every record (trialMove)
};

/// Each move as a trial taken to `stage`, then undone at once. Returns how many moves
/// were made.
int tryAndUndo(InternalMesh& m, const std::vector<std::pair<VertexHandle, Point>>& moves, TrialStage stage)
{
  int tried = 0;
  for (const auto& [v, p] : moves)
  {
    const std::vector<CellHandle> region = m.rdt.cellsDestroyedByMove(v, p);
    std::vector<CellHandle> fresh;
    const bool moved = stage == TrialStage::Complete
                         ? m.rdt.trialMove(v, p, v->info().kind, v->info().index, region, nullptr)
                         : m.rdt.trialRelocate(v, p, v->info().kind, v->info().index, region, &fresh);
    if (!moved)
      continue;
    if (stage == TrialStage::FacetsAround)
      m.rdt.computeTrialFacetsAround(fresh);
    ++tried;
    m.rdt.undoTrialMove();
  }
  return tried;
}

TEST(MeshTetFlags, FollowTheStarsThroughBatchesMovesAndUndoneTrials)
{
  // hasMeshTet caches its answer per vertex until a cell around it changes. Asked for
  // every vertex between batches and trials, it must always agree with a walk of the
  // star; the answers must also change along the way, or the check could not fail.
  InternalMesh m(shapes::cube(2.0, {0, 0, 0}, 3), 150, 0.3, 1);
  const PscMembership membership(m.complex);
  std::map<int, bool> first;
  int changed = 0, asked = 0;
  auto askAll = [&] {
    for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
    {
      const bool has = hasMeshTet(m.tr, v);
      ++asked;
      const auto [it, inserted] = first.emplace(v->info().id, has);
      changed += !inserted && it->second != has;
      it->second = has;
    }
  };
  askAll();
  for (int round = 0; round < 8; ++round)
  {
    refineInBatches(m, membership, 1, 1);
    askAll();
    EXPECT_EQ(compareWithFreshComputation(m).vertexCaches, 0) << "after batch " << round;
  }
  tryAndUndo(m, someMoves(m, 100, 19), TrialStage::Complete);
  EXPECT_EQ(compareWithFreshComputation(m).vertexCaches, 0) << "after undone trials";
  for (const auto& [v, p] : someMoves(m, 60, 23))
    m.rdt.moveVertex(v, p, v->info().kind, v->info().index);
  EXPECT_EQ(compareWithFreshComputation(m).vertexCaches, 0) << "after moves";
  // Surface vertices pushed out of the cube: their stars, and their neighbours', lose
  // or gain mesh tets, so answers change.
  askAll();
  std::vector<VertexHandle> pushed;
  for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end() && pushed.size() < 12; ++v)
    if (v->info().kind == VertexKind::Surface)
      pushed.push_back(v);
  for (VertexHandle v : pushed)
    m.rdt.moveVertex(v, toPoint(1.6 * toVec(v->point())), VertexKind::Interior, -1);
  askAll();
  EXPECT_EQ(compareWithFreshComputation(m).vertexCaches, 0) << "after pushing surface vertices out";
  EXPECT_GT(asked, 1000);
  EXPECT_GT(changed, 0) << "no vertex changed its answer: the cache went untested";
}

TEST(SurfacePointTable, AfterItDropsTheEntriesOfGoneFacetsEveryRestrictedFacetStillNamesItsPoint)
{
  // Moves rewrite the facets of the cells they make; the table of surface points keeps
  // the entries of the facets they destroyed until it has twice as many as it kept the
  // last time (plus 4096), and then renumbers the live ones in every record.
  InternalMesh m(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  const PscMembership membership(m.complex);
  refineInBatches(m, membership, 6, 1);
  ASSERT_EQ(compareWithFreshComputation(m).total(), 0) << "the harness itself";
  const long before = m.rdt.surfacePointCompactions();
  int moved = 0;
  for (unsigned seed = 1; seed <= 60 && m.rdt.surfacePointCompactions() < before + 2; ++seed)
    for (const auto& [v, p] : someMoves(m, 150, seed))
      moved += m.rdt.moveVertex(v, p, v->info().kind, v->info().index);
  EXPECT_GE(m.rdt.surfacePointCompactions(), before + 2) << moved << " moves";
  const Mismatches after = compareWithFreshComputation(m);
  EXPECT_EQ(after.facets, 0);
  EXPECT_EQ(after.surfacePoints, 0);
  EXPECT_EQ(after.total(), 0);
}

TEST(TrialMoves, AnUndoneTrialLeavesEveryRecordAsItWas)
{
  InternalMesh m(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  const PscMembership membership(m.complex);
  refineInBatches(m, membership, 6, 1);
  const RestrictedSnapshot before = snapshot(m);
  ASSERT_FALSE(before.edges.empty()) << "the cylinder's creases should give restricted edges";
  const long inPlaceBefore = m.rdt.inPlaceMoves();
  const int tried = tryAndUndo(m, someMoves(m, 150, 3), TrialStage::Complete);
  EXPECT_GT(tried, 100);
  // Both kinds of move were undone: set in place, and re-triangulated (a trial counts
  // once when in place; an undo puts the cells back and does not count).
  const long inPlace = m.rdt.inPlaceMoves() - inPlaceBefore;
  EXPECT_GT(inPlace, 0);
  EXPECT_LT(inPlace, tried);
  EXPECT_TRUE(snapshot(m) == before);
  EXPECT_EQ(compareWithFreshComputation(m).total(), 0);
}

/// Each cell as its vertex ids in the cell's own order, turned to start at the smallest
/// id with the orientation kept (an even permutation), and its neighbours' vertex sets.
std::map<std::array<int, 4>, std::set<std::array<int, 4>>> cellsWithNeighbours(const InternalMesh& m)
{
  auto ids = [](CellHandle c) {
    std::array<int, 4> id{};
    for (int i = 0; i < 4; ++i)
      id[i] = c->vertex(i)->info().id;
    return id;
  };
  auto oriented = [](std::array<int, 4> id) {
    // Rotations that keep the orientation: (0 1 2 3) -> (1 2 0 3) -> ... bring the least first.
    static constexpr int Even[12][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2}, {1, 2, 0, 3}, {1, 3, 2, 0},
                                        {2, 0, 1, 3}, {2, 1, 3, 0}, {2, 3, 0, 1}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 2, 1, 0}};
    std::array<int, 4> best{};
    bool first = true;
    for (const auto& e : Even)
    {
      const std::array<int, 4> r{id[e[0]], id[e[1]], id[e[2]], id[e[3]]};
      if (first || r < best)
        best = r;
      first = false;
    }
    return best;
  };
  auto sorted = [&](CellHandle c) {
    std::array<int, 4> id = ids(c);
    std::sort(id.begin(), id.end());
    return id;
  };
  std::map<std::array<int, 4>, std::set<std::array<int, 4>>> cells;
  for (auto c = m.tr.all_cells_begin(); c != m.tr.all_cells_end(); ++c)
  {
    std::set<std::array<int, 4>>& around = cells[oriented(ids(c))];
    for (int i = 0; i < 4; ++i)
      around.insert(sorted(c->neighbor(i)));
  }
  return cells;
}

TEST(TrialMoves, AnUndoneTrialPutsBackTheCellsItReplaced)
{
  // An undo rebuilds the destroyed cells from their saved vertices and neighbours, with
  // no predicate: the triangulation after it must be the one before, cell for cell,
  // orientation and adjacency included, and valid for CGAL (which checks the links both
  // ways and the Delaunay property).
  InternalMesh m(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  const PscMembership membership(m.complex);
  refineInBatches(m, membership, 6, 1);
  const auto before = cellsWithNeighbours(m);
  std::map<int, Point> points;
  for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
    points[v->info().id] = v->point();
  const long inPlaceBefore = m.rdt.inPlaceMoves();
  const int tried = tryAndUndo(m, someMoves(m, 150, 17), TrialStage::Relocated);
  EXPECT_GT(tried - (m.rdt.inPlaceMoves() - inPlaceBefore), 50) << "re-triangulating trials";
  EXPECT_TRUE(m.tr.is_valid());
  EXPECT_EQ(m.tr.number_of_cells(), before.size());
  EXPECT_TRUE(cellsWithNeighbours(m) == before);
  for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
  {
    EXPECT_EQ(points[v->info().id], v->point());
    EXPECT_TRUE(v->cell()->has_vertex(v));
  }
}

TEST(TrialMoves, AKeptTrialIsUpToDateAndTheSnapshotSeesIt)
{
  InternalMesh m(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  const PscMembership membership(m.complex);
  refineInBatches(m, membership, 6, 1);
  const RestrictedSnapshot before = snapshot(m);
  for (const auto& [v, p] : someMoves(m, 40, 5))
    if (m.rdt.trialMove(v, p, v->info().kind, v->info().index, m.rdt.cellsDestroyedByMove(v, p), nullptr))
      m.rdt.keepTrialMove();
  EXPECT_FALSE(snapshot(m) == before); // the comparison above can fail
  EXPECT_EQ(compareWithFreshComputation(m).total(), 0);
}

TEST(TrialMoves, ARelocatedTrialUndoneBeforeItsRecordsLeavesEveryRecordAsItWas)
{
  InternalMesh m(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  const PscMembership membership(m.complex);
  refineInBatches(m, membership, 6, 1);
  const RestrictedSnapshot before = snapshot(m);
  EXPECT_GT(tryAndUndo(m, someMoves(m, 150, 7), TrialStage::Relocated), 100);
  EXPECT_TRUE(snapshot(m) == before);
  EXPECT_EQ(compareWithFreshComputation(m).total(), 0);
}

TEST(TrialMoves, TheSubdomainOfARelocatedTrialsCellIsTheOneItsRecordsGet)
{
  // The perturbation judges a trial by the sub-domains its new cells will get, before
  // computing their records: each must be what the records then say. Nested spheres
  // (the inner one bounding a second sub-domain) give two sub-domains and the outside.
  InternalMesh m(shapes::nestedSpheres(0.5, false), 300, 0.25, 3);
  const PscMembership membership(m.complex);
  refineInBatches(m, membership, 6, 1);
  int cells = 0, disagreements = 0;
  std::set<int> subdomains;
  for (const auto& [v, p] : someMoves(m, 150, 9))
  {
    std::vector<CellHandle> fresh;
    if (!m.rdt.trialRelocate(v, p, v->info().kind, v->info().index, m.rdt.cellsDestroyedByMove(v, p), &fresh))
      continue;
    std::vector<int> predicted;
    for (CellHandle c : fresh)
      predicted.push_back(m.rdt.trialSubdomain(c));
    m.rdt.completeTrialMove(fresh);
    for (size_t k = 0; k < fresh.size(); ++k)
    {
      if (m.tr.is_infinite(fresh[k]))
        continue;
      ++cells;
      subdomains.insert(fresh[k]->info().subdomain);
      if (predicted[k] != fresh[k]->info().subdomain)
        ++disagreements;
    }
    m.rdt.keepTrialMove();
  }
  EXPECT_GT(cells, 1000);
  EXPECT_GE(subdomains.size(), 3u) << "outside and two sub-domains";
  EXPECT_EQ(disagreements, 0);
  EXPECT_EQ(compareWithFreshComputation(m).total(), 0);
}

TEST(TrialMoves, TheCellsAMoveSurelyCreatesAreAmongItsNewCellsWithTheirSubdomains)
{
  // The perturbation refuses a move before making it from the cells it surely creates:
  // one per facet bounding the conflict region of the new point and not through the
  // vertex, the facet with the moved vertex. Each must be a new cell of the move, and
  // get the sub-domain predicted before the move, the one its records then get.
  InternalMesh m(shapes::nestedSpheres(0.5, false), 300, 0.25, 3);
  const PscMembership membership(m.complex);
  refineInBatches(m, membership, 6, 1);
  int predictedCells = 0, missing = 0, disagreements = 0;
  std::set<int> subdomains;
  int inPlace = 0;
  for (const auto& [v, p] : someMoves(m, 150, 17))
  {
    // A move that keeps the star's cells rewrites them in place, in their own order.
    if (m.rdt.starStaysDelaunay(v, p))
    {
      ++inPlace;
      continue;
    }
    std::vector<Facet> boundary;
    const std::vector<CellHandle> region = m.rdt.cellsDestroyedByMove(v, p, &boundary);
    std::vector<std::pair<std::array<VertexHandle, 4>, int>> predicted;
    for (const Facet& f : boundary)
    {
      std::array<VertexHandle, 4> vertices;
      std::array<Point, 4> points;
      bool made = true;
      for (int j = 0; j < 4; ++j)
      {
        vertices[j] = j == f.second ? v : f.first->vertex(j);
        made = made && (j == f.second || vertices[j] != v) && !m.tr.is_infinite(vertices[j]);
        points[j] = j == f.second ? p : vertices[j]->point();
      }
      if (made)
        predicted.push_back({vertices, m.rdt.subdomainAfterMove(v, vertices, points, region)});
    }
    std::vector<CellHandle> fresh;
    if (!m.rdt.trialRelocate(v, p, v->info().kind, v->info().index, region, &fresh))
      continue;
    m.rdt.completeTrialMove(fresh);
    for (const auto& [vertices, subdomain] : predicted)
    {
      ++predictedCells;
      const auto it = std::find_if(fresh.begin(), fresh.end(), [&](CellHandle c) {
        const std::array<VertexHandle, 4> made{c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)};
        return std::is_permutation(vertices.begin(), vertices.end(), made.begin());
      });
      if (it == fresh.end())
        ++missing;
      else if ((*it)->info().subdomain != subdomain || m.rdt.trialSubdomain(*it) != subdomain)
        ++disagreements;
      subdomains.insert(subdomain);
    }
    m.rdt.keepTrialMove();
  }
  EXPECT_GT(predictedCells, 1000);
  EXPECT_GT(inPlace, 0);
  EXPECT_GE(subdomains.size(), 3u) << "outside and two sub-domains";
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(disagreements, 0);
  EXPECT_EQ(compareWithFreshComputation(m).total(), 0);
}

TEST(TrialMoves, AStagedTrialsFacetsAroundItsVertexAreTheOnesItsRecordsGet)
{
  // The optimizer judges a boundary move on the facets through its vertex before the
  // rest is computed: those records must be the final ones (a facet may only become
  // restricted later, for separating two sub-domains), a trial undone at that stage
  // must leave every record as it was, and a completed one must be up to date.
  InternalMesh m(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  const PscMembership membership(m.complex);
  refineInBatches(m, membership, 6, 1);
  const RestrictedSnapshot before = snapshot(m);
  EXPECT_GT(tryAndUndo(m, someMoves(m, 150, 11), TrialStage::FacetsAround), 100);
  EXPECT_TRUE(snapshot(m) == before);

  int facets = 0, restrictedAround = 0, changed = 0, restrictedLater = 0;
  for (const auto& [v, p] : someMoves(m, 150, 13))
  {
    std::vector<CellHandle> fresh;
    if (!m.rdt.trialRelocate(v, p, v->info().kind, v->info().index, m.rdt.cellsDestroyedByMove(v, p), &fresh))
      continue;
    m.rdt.computeTrialFacetsAround(fresh);
    std::vector<std::pair<Facet, FacetRecord>> around;
    for (CellHandle c : fresh)
      for (int i = 0; i < 4; ++i)
        if (c->vertex(i) != v && c->has_vertex(v))
          around.push_back({Facet(c, i), c->info().facets[i]});
    m.rdt.completeTrialMove(fresh);
    for (const auto& [f, early] : around)
    {
      const FacetRecord& late = f.first->info().facets[f.second];
      ++facets;
      restrictedAround += early.restricted;
      if (!early.restricted && late.restricted)
        ++restrictedLater;
      else if (early.restricted != late.restricted ||
               (early.restricted && (m.rdt.surfacePoint(early).patch != m.rdt.surfacePoint(late).patch ||
                                     m.rdt.surfacePoint(early).point != m.rdt.surfacePoint(late).point)))
        ++changed;
    }
    m.rdt.keepTrialMove();
  }
  EXPECT_GT(facets, 1000);
  EXPECT_GT(restrictedAround, 100) << "surface vertices' moves should give restricted facets around them";
  EXPECT_EQ(changed, 0);
  EXPECT_LE(restrictedLater, facets / 100);
  EXPECT_EQ(compareWithFreshComputation(m).total(), 0);
}

/// The crease edges, by key: crease and crease point, to the bit.
std::map<EdgeKey, std::pair<int, std::array<double, 3>>> creaseEdges(const InternalMesh& m)
{
  std::map<EdgeKey, std::pair<int, std::array<double, 3>>> edges;
  for (const auto& [key, e] : m.rdt.restrictedEdges())
    edges[key] = {e.crease, {e.creasePoint.x(), e.creasePoint.y(), e.creasePoint.z()}};
  return edges;
}

/// The same crease edges, records to the bit, and the same counts at every vertex, in two
/// meshes built alike.
void expectSameCreaseEdges(const InternalMesh& m, const InternalMesh& reference)
{
  EXPECT_TRUE(creaseEdges(m) == creaseEdges(reference));
  for (auto v = m.tr.finite_vertices_begin(), u = reference.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end();
       ++v, ++u)
    EXPECT_EQ(v->info().restrictedEdges, u->info().restrictedEdges) << "vertex " << v->info().id;
}

TEST(DeferredCreaseEdges, AreTheOnesMovesMadeOneByOneLeave)
{
  // An optimizer pass computes the crease edges of its moves' cells once, after its last
  // move. The records must be those that moves computing them one by one leave, to the
  // bit (a crease point depends on the cell its edge's face is circulated from), through
  // moves set in place, moves that re-triangulate, and kept and undone trials.
  InternalMesh eager(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  InternalMesh deferred(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  const PscMembership eagerMembership(eager.complex), deferredMembership(deferred.complex);
  refineInBatches(eager, eagerMembership, 6, 1);
  refineInBatches(deferred, deferredMembership, 6, 1);
  ASSERT_EQ(creaseEdges(eager), creaseEdges(deferred)) << "the two meshes should start alike";
  ASSERT_FALSE(creaseEdges(eager).empty());

  auto makeMoves = [](InternalMesh& m) {
    int kept = 0;
    const auto moves = someMoves(m, 300, 31);
    for (size_t k = 0; k < moves.size(); ++k)
    {
      const auto& [v, p] = moves[k];
      if (k % 3 == 0)
        m.rdt.moveVertex(v, p, v->info().kind, v->info().index);
      else if (m.rdt.trialMove(v, p, v->info().kind, v->info().index, m.rdt.cellsDestroyedByMove(v, p), nullptr))
      {
        if (k % 3 == 1)
        {
          m.rdt.keepTrialMove();
          ++kept;
        }
        else
          m.rdt.undoTrialMove();
      }
    }
    return kept;
  };
  const auto before = creaseEdges(deferred);
  EXPECT_GT(makeMoves(eager), 50);
  deferred.rdt.deferCreaseEdges();
  makeMoves(deferred);
  EXPECT_EQ(creaseEdges(deferred), before) << "the edges should wait";
  deferred.rdt.updateDeferredCreaseEdges();

  EXPECT_NE(creaseEdges(eager), before) << "the moves should change crease edges, or the comparison tests nothing";
  expectSameCreaseEdges(deferred, eager);
  EXPECT_EQ(compareWithFreshComputation(deferred).total(), 0);
}

TEST(DeferredCreaseEdges, TakenByRangesOfVertexIdsAreTheOnesAllAtOnceLeave)
{
  // A crease update with more cell edges than a bound takes them by ranges of their
  // lower vertex id (after an optimizer pass, most of the mesh): the records, the edges
  // that went and the vertices' counts must be those of one update of all at once.
  InternalMesh whole(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  InternalMesh split(shapes::cylinder(0.5, 2.0, 32, 8), 300, 0.3, 1, cylinderCriteria());
  split.rdt.setMostEdgeOccurrences(600);
  const PscMembership wholeMembership(whole.complex), splitMembership(split.complex);
  refineInBatches(whole, wholeMembership, 6, 1);
  refineInBatches(split, splitMembership, 6, 1);
  EXPECT_GT(split.rdt.splitEdgeUpdates(), 0) << "the refinement's updates should have been split";
  ASSERT_TRUE(creaseEdges(whole) == creaseEdges(split));
  const auto before = creaseEdges(split);
  for (InternalMesh* m : {&whole, &split})
  {
    m->rdt.deferCreaseEdges();
    for (const auto& [v, p] : someMoves(*m, 300, 37))
      m->rdt.moveVertex(v, p, v->info().kind, v->info().index);
    m->rdt.updateDeferredCreaseEdges();
  }
  EXPECT_NE(creaseEdges(split), before) << "the moves should change crease edges, or the comparison tests nothing";
  expectSameCreaseEdges(split, whole);
  EXPECT_EQ(compareWithFreshComputation(split).total(), 0);
}

TEST(ContainerOrder, IsTheOrderOfCgalsIndexAfterInsertionsAndRemovals)
{
  // Enough cells for many blocks, and removals so that new cells reuse freed slots
  // scattered over the blocks, as refinement's batches do.
  detail::Delaunay tr;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  std::vector<detail::VertexHandle> vertices;
  for (int k = 0; k < 4000; ++k)
    vertices.push_back(tr.insert(detail::Point(coordinate(random), coordinate(random), coordinate(random))));
  for (int k = 0; k < 4000; k += 3)
    tr.remove(vertices[k]);
  for (int k = 0; k < 1000; ++k)
    tr.insert(detail::Point(coordinate(random), coordinate(random), coordinate(random)));
  const auto& container = tr.tds().cells();
  ASSERT_GT(container.size(), 20000u);

  std::vector<detail::CellHandle> all;
  for (auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c)
    all.push_back(c);
  // A random sample with repeats, in random order.
  std::vector<detail::CellHandle> sample;
  std::uniform_int_distribution<size_t> pick(0, all.size() - 1);
  for (int k = 0; k < 6000; ++k)
    sample.push_back(all[pick(random)]);
  std::vector<std::pair<size_t, detail::CellHandle>> expected;
  for (detail::CellHandle c : sample)
    expected.emplace_back(container.index(c), c);
  std::sort(expected.begin(), expected.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  expected.erase(std::unique(expected.begin(), expected.end(),
                             [](const auto& x, const auto& y) { return x.first == y.first; }),
                 expected.end());

  detail::sortInContainerOrder(container, sample);
  ASSERT_EQ(sample.size(), expected.size());
  for (size_t k = 0; k < sample.size(); ++k)
    ASSERT_EQ(sample[k], expected[k].second) << "position " << k;
  // Every cell, in iteration order: the order a scan of all cells meets them.
  std::vector<detail::CellHandle> shuffled = all;
  std::shuffle(shuffled.begin(), shuffled.end(), random);
  detail::sortInContainerOrder(container, shuffled);
  EXPECT_EQ(shuffled, all);
}

TEST(Threads, TheSameSeedGivesTheSameMeshWithOneAndTwoThreads)
{
  const InputComplex complex = InputComplex::build(shapes::cylinder(0.5, 2.0, 32, 8));
  MeshOptions options;
  options.finalOptimizationIterations = 5;
  options.maxPerturbationRounds = 5;
  options.seed = 11;
  options.threads = 1;
  const TetMesh one = generateMesh(complex, cylinderCriteria(), options);
  options.threads = 2;
  const TetMesh two = generateMesh(complex, cylinderCriteria(), options);
  expectValidMesh(one);
  EXPECT_GT(one.tets.size(), 1000u);
  EXPECT_EQ(one.points, two.points);
  EXPECT_EQ(one.tets, two.tets);
  EXPECT_EQ(one.boundaryTriangles, two.boundaryTriangles);
}

} // namespace
} // namespace isotet::testing
