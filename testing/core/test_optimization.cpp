// Natural ODT and Lloyd (paper 2.5), the dynamic sizing and locking (2.7), and the
// move-and-update machinery they share with the perturbation, on internal meshes.
#include "../../core/src/Optimizer.h"
#include "InternalMeshHarness.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace isotet;
using namespace isotet::detail;
using namespace isotet::testing;

namespace {

/// A star: `center` and neighbours at distance `radius` (optionally only z >= 0, the
/// center on the flat bottom), every cell incident to the center a mesh tet of uniform
/// sizing. Returns the center's handle.
VertexHandle buildStar(Delaunay& tr, const Vec3& center, double radius, bool upperHalfOnly, double jitter = 0,
                       unsigned seed = 3)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  std::vector<Vec3> points;
  for (int ring = 0; ring <= 6; ++ring)
  {
    const double theta = M_PI * ring / 6; // from the north pole to the south pole
    if (upperHalfOnly && theta > M_PI / 2 + 1e-12)
      break;
    const int count = ring == 0 || ring == 6 ? 1 : 8;
    for (int k = 0; k < count; ++k)
    {
      const double phi = 2 * M_PI * (k + 0.5 * (ring % 2)) / count;
      const double r = radius * (1 + noise(random));
      points.push_back(center + Vec3{r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                                     r * std::cos(theta)});
    }
  }
  int id = 0;
  const VertexHandle c = tr.insert(toPoint(center));
  c->info().id = id++;
  c->info().kind = upperHalfOnly ? VertexKind::Surface : VertexKind::Interior;
  for (const Vec3& p : points)
  {
    const VertexHandle v = tr.insert(toPoint(p));
    v->info().id = id++;
  }
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    v->info().sizing = 1.0;
  for (auto cell = tr.finite_cells_begin(); cell != tr.finite_cells_end(); ++cell)
  {
    cell->info().valid = true;
    cell->info().subdomain = cell->has_vertex(c) ? 1 : 0;
    cell->info().circumcenter = CGAL::circumcenter(cell->vertex(0)->point(), cell->vertex(1)->point(),
                                                   cell->vertex(2)->point(), cell->vertex(3)->point());
  }
  return c;
}

double distanceTo(VertexHandle v, const Vec3& x) { return distance(toVec(v->point()), x); }

} // namespace

TEST(NaturalOdt, FullRingOnASphereKeepsTheVertex)
{
  Delaunay tr;
  const VertexHandle c = buildStar(tr, {0.1, -0.2, 0.3}, 0.5, false);
  const VertexRing ring = restrictedRing(tr, c);
  ASSERT_GT(ring.tets.size(), 10u);
  EXPECT_TRUE(ring.boundary.empty());
  const auto target = naturalOdtTarget(c, ring);
  ASSERT_TRUE(target);
  EXPECT_LT(distanceTo(c, *target), 1e-12);
}

TEST(NaturalOdt, HalfRingOnAFlatBoundaryKeepsTheVertexOnlyWithLambdaMinusHalf)
{
  Delaunay tr;
  const VertexHandle c = buildStar(tr, {0.1, -0.2, 0.3}, 0.5, true);
  const VertexRing ring = restrictedRing(tr, c);
  ASSERT_GT(ring.boundary.size(), 4u);
  const auto natural = naturalOdtTarget(c, ring, -0.5);
  ASSERT_TRUE(natural);
  EXPECT_LT(distanceTo(c, *natural), 1e-12) << "the circumsphere property at the boundary (lambda = -1/2)";
  // The sign matters: with +B (or without B, plain ODT) the vertex leaves the sphere's center.
  const auto plus = naturalOdtTarget(c, ring, +1.0);
  ASSERT_TRUE(plus);
  EXPECT_GT(distanceTo(c, *plus), 0.05);
  const auto plain = naturalOdtTarget(c, ring, 0.0);
  EXPECT_GT(distanceTo(c, *plain), 0.05);
}

TEST(NaturalOdt, InteriorUpdateDoesNotRaiseTheOdtEnergyOnFixedConnectivity)
{
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    Delaunay tr;
    // Jittered neighbours put the optimum off the center; the connectivity stays: only
    // the ring's tets count.
    const VertexHandle c = buildStar(tr, {0, 0, 0}, 1.0, false, 0.1, seed);
    const VertexRing ring = restrictedRing(tr, c);
    const auto target = naturalOdtTarget(c, ring);
    ASSERT_TRUE(target);
    const Vec3 x = toVec(c->point());
    const double before = localOdtEnergy(c, x, ring.tets);
    const double after = localOdtEnergy(c, *target, ring.tets);
    EXPECT_GT(distance(x, *target), 1e-3) << "seed " << seed;
    EXPECT_LE(after, before * (1 + 1e-12)) << "seed " << seed;
    // It is the minimum along any direction: half steps either side are no better.
    for (double t : {0.5, 1.5})
      EXPECT_LE(after, localOdtEnergy(c, x + t * (*target - x), ring.tets) * (1 + 1e-12)) << "seed " << seed;
  }
}

TEST(NaturalOdt, LloydTargetIsTheVoronoiCentroid)
{
  // Neighbours symmetric about the center: the Voronoi cell is too, its centroid is the center.
  Delaunay tr;
  const VertexHandle c = buildStar(tr, {0.3, 0.1, -0.2}, 0.7, false);
  const auto target = lloydTarget(tr, c, restrictedRing(tr, c));
  ASSERT_TRUE(target);
  EXPECT_LT(distanceTo(c, *target), 1e-9);
  Delaunay half;
  const VertexHandle b = buildStar(half, {0, 0, 0}, 0.7, true);
  EXPECT_FALSE(lloydTarget(half, b, restrictedRing(half, b))) << "boundary vertices stay fixed under Lloyd";
}

namespace {

/// Lengths that a coarse sample meets: the optimizer must not be held back by sizes.
Criteria coarse()
{
  Criteria c;
  c.maxEdgeLength = 1.0;
  c.approximationError = 0.1;
  return c;
}

struct PositionsById
{
  std::map<int, Point> points;
  std::map<int, VertexKind> kinds;
  explicit PositionsById(const Delaunay& tr)
  {
    for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    {
      points[v->info().id] = v->point();
      kinds[v->info().id] = v->info().kind;
    }
  }
};

void expectOnTheComplex(InternalMesh& m)
{
  const double tolerance = 1e-9 * m.complex.bounds().diagonal();
  for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
  {
    const Vec3 x = toVec(v->point());
    if (v->info().kind == VertexKind::Surface)
      EXPECT_LE(m.oracle.closestOnSurface(x).distance, tolerance) << "surface vertex " << v->info().id;
    if (v->info().kind == VertexKind::Crease)
      EXPECT_LE(m.oracle.closestOnCrease(x, v->info().index).distance, tolerance) << "crease vertex " << v->info().id;
  }
}

} // namespace

TEST(MeshOptimizer, MovesKeepEveryCacheTrueAndVerticesOnTheirSupport)
{
  for (Optimizer rule : {Optimizer::NaturalODT, Optimizer::Lloyd})
  {
    InternalMesh m(shapes::cube(2.0, {0, 0, 0}, 3), 150, 0.3, 1, coarse());
    ASSERT_EQ(compareWithFreshComputation(m).total(), 0) << "the harness itself";
    const PositionsById before(m.tr);
    OptimizerSettings settings;
    settings.rule = rule;
    MeshOptimizer optimizer(m.rdt, settings);
    int moved = 0;
    for (int pass = 0; pass < 5; ++pass)
      moved += optimizer.pass(m.criteria).moved;
    EXPECT_GT(moved, 50);
    EXPECT_GT(m.rdt.inPlaceMoves(), 0) << "no move kept its cells: the in-place path went untested";
    const Mismatches after = compareWithFreshComputation(m);
    EXPECT_EQ(after.circumcenters, 0);
    EXPECT_EQ(after.subdomains, 0);
    EXPECT_EQ(after.facets, 0);
    EXPECT_EQ(after.edges, 0);
    EXPECT_EQ(after.vertexCaches, 0);
    expectOnTheComplex(m);
    for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
      if (before.kinds.at(v->info().id) == VertexKind::Feature || v->info().kind == VertexKind::Far)
      {
        EXPECT_EQ(v->point(), before.points.at(v->info().id)) << "feature vertices never move";
        EXPECT_EQ(v->info().kind, before.kinds.at(v->info().id));
      }
  }
}

TEST(MeshOptimizer, BoundaryMovesTakenBackLeaveEveryRecordTrue)
{
  // On a sphere with a tight approximation bound, surface moves that add bad facets are
  // undone (a trial move taken back), and the records must be what a fresh computation
  // of the final positions gives.
  Criteria tight;
  tight.maxEdgeLength = 0.6;
  tight.approximationError = 0.004;
  InternalMesh m(shapes::sphere(1.0, {0, 0, 0}, 3), 400, 0.35, 2, tight);
  OptimizerSettings settings;
  MeshOptimizer optimizer(m.rdt, settings);
  int moved = 0, takenBack = 0;
  for (int pass = 0; pass < 5; ++pass)
  {
    const PassReport report = optimizer.pass(m.criteria);
    moved += report.moved;
    takenBack += report.takenBack;
  }
  EXPECT_GT(moved, 50);
  EXPECT_GT(takenBack, 0) << "no boundary move was taken back: the undo path went untested";
  const Mismatches after = compareWithFreshComputation(m);
  EXPECT_EQ(after.total(), 0) << "circumcenters " << after.circumcenters << ", subdomains " << after.subdomains
                              << ", facets " << after.facets << ", edges " << after.edges;
  expectOnTheComplex(m);
}

TEST(MeshOptimizer, AVertexWhoseMoveWasRefusedWaitsForAnInsertionNextToIt)
{
  // A boundary move taken back is not tried again after a neighbour moves (it was
  // refused again 85% of the time on the elephant), only after a vertex is inserted
  // next to it, which unlocks it.
  Criteria tight;
  tight.maxEdgeLength = 0.6;
  tight.approximationError = 0.004;
  InternalMesh m(shapes::sphere(1.0, {0, 0, 0}, 3), 400, 0.35, 2, tight);
  MeshOptimizer optimizer(m.rdt, OptimizerSettings{});
  std::map<int, std::pair<VertexHandle, Point>> refused;
  int moved = 0;
  for (int pass = 0; pass < 4; ++pass)
  {
    moved += optimizer.pass(m.criteria).moved;
    for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
      if (v->info().moveRefused && !refused.count(v->info().id))
        refused[v->info().id] = {v, v->point()};
  }
  ASSERT_GT(refused.size(), 20u) << "too few refused moves to see one retried";
  EXPECT_GT(moved, 50) << "neighbours should have moved around the refused vertices";
  // Neither moved since its refusal, though neighbours did, and each is still locked.
  int movedSince = 0, unlocked = 0;
  for (const auto& [id, entry] : refused)
  {
    movedSince += !(entry.first->point() == entry.second);
    unlocked += !entry.first->info().locked;
  }
  EXPECT_EQ(movedSince, 0);
  EXPECT_EQ(unlocked, 0);
  // An insertion next to one unlocks it.
  const VertexHandle v = refused.begin()->second.first;
  std::vector<VertexHandle> adjacent;
  m.tr.finite_adjacent_vertices(v, std::back_inserter(adjacent));
  optimizer.unlockAround(adjacent.front());
  EXPECT_FALSE(v->info().locked);
  EXPECT_FALSE(v->info().moveRefused);
  EXPECT_EQ(compareWithFreshComputation(m).total(), 0);
}

TEST(MeshOptimizer, TheConsistencyCheckSeesAStaleStar)
{
  // The check above can fail: a vertex moved behind RestrictedDelaunay's back is seen.
  InternalMesh m(shapes::cube(2.0, {0, 0, 0}, 3), 150, 0.3);
  for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
    if (v->info().kind == VertexKind::Interior)
    {
      v->set_point(toPoint(toVec(v->point()) + Vec3{1e-3, 0, 0}));
      break;
    }
  EXPECT_GT(compareWithFreshComputation(m).circumcenters, 0);
}

TEST(MeshOptimizer, LockedVerticesDoNotMove)
{
  InternalMesh m(shapes::sphere(1.0, {0, 0, 0}, 3), 200, 0.25, 1, coarse());
  OptimizerSettings settings;
  settings.lockingMin = 20; // a wide "excellent" interval: many vertices lock
  settings.lockingMax = 130;
  MeshOptimizer optimizer(m.rdt, settings);
  int lockedSeen = 0;
  for (int pass = 0; pass < 4; ++pass)
  {
    std::map<int, Point> locked;
    for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
      if (v->info().locked)
        locked[v->info().id] = v->point();
    lockedSeen += static_cast<int>(locked.size());
    const PassReport report = optimizer.pass(m.criteria);
    EXPECT_GE(report.locked, static_cast<int>(locked.size()) - 8);
    for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
      if (locked.count(v->info().id))
        EXPECT_EQ(v->point(), locked.at(v->info().id)) << "vertex " << v->info().id << " was locked";
  }
  EXPECT_GT(lockedSeen, 0);
}

TEST(SizingField, IsTheLeastLipschitzFieldBelowTheMeanEdgeLengths)
{
  // The sweep starts only from the edges that break the bound: its values must be, to
  // the bit, those of relaxing every restricted edge until nothing changes, from each
  // vertex's mean edge length (summed in the order of the cells) or the user's size.
  for (double k : {0.01, 0.3, 1.0})
  {
    InternalMesh m(shapes::cylinder(0.5, 2.0, 24, 6), 120, 0.2);
    SizingField sizing(k);
    sizing.update(m.tr, m.criteria);
    std::map<int, double> sum, expected;
    std::map<int, int> count;
    std::vector<std::pair<VertexHandle, VertexHandle>> edges;
    for (auto c = m.tr.finite_cells_begin(); c != m.tr.finite_cells_end(); ++c)
      if (isMeshTet(c))
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j)
          {
            const VertexHandle a = c->vertex(i), b = c->vertex(j);
            const double l = distance(toVec(a->point()), toVec(b->point()));
            for (VertexHandle x : {a, b})
            {
              sum[x->info().id] += l;
              ++count[x->info().id];
            }
            edges.push_back({a, b});
            edges.push_back({b, a});
          }
    std::map<int, VertexHandle> byId;
    for (auto v = m.tr.finite_vertices_begin(); v != m.tr.finite_vertices_end(); ++v)
    {
      const int id = v->info().id;
      byId[id] = v;
      const double user = m.criteria.sizeAt(toVec(v->point()));
      expected[id] = count[id] > 0 ? std::min(user, sum[id] / count[id]) : user;
    }
    int lowered = 0;
    for (bool changed = true; changed;)
    {
      changed = false;
      for (const auto& [a, b] : edges)
      {
        const double bound = expected[a->info().id] + k * distance(toVec(a->point()), toVec(b->point()));
        if (bound < expected[b->info().id])
        {
          expected[b->info().id] = bound;
          changed = true;
          ++lowered;
        }
      }
    }
    if (k < 0.1)
      EXPECT_GT(lowered, 50); // the bound binds: the sweep has work to do
    for (const auto& [id, value] : expected)
      EXPECT_EQ(SizingField::at(byId[id]), value) << "vertex " << id << ", K = " << k;
  }
}

TEST(SizingField, IsKLipschitzOnEveryMeshEdgeAndCappedByTheCriteria)
{
  for (double k : {0.3, 1.0})
  {
    InternalMesh m(shapes::cylinder(0.5, 2.0, 24, 6), 120, 0.2);
    SizingField sizing(k);
    sizing.update(m.tr, m.criteria);
    int edges = 0;
    for (auto c = m.tr.finite_cells_begin(); c != m.tr.finite_cells_end(); ++c)
      if (isMeshTet(c))
        for (int i = 0; i < 4; ++i)
        {
          const VertexHandle a = c->vertex(i);
          EXPECT_LE(SizingField::at(a), m.criteria.sizeAt(toVec(a->point())) * (1 + 1e-12));
          EXPECT_GT(SizingField::at(a), 0);
          for (int j = i + 1; j < 4; ++j)
          {
            const VertexHandle b = c->vertex(j);
            const double length = distance(toVec(a->point()), toVec(b->point()));
            EXPECT_LE(std::abs(SizingField::at(a) - SizingField::at(b)), k * length * (1 + 1e-9) + 1e-15);
            ++edges;
          }
        }
    EXPECT_GT(edges, 100);
  }
}
