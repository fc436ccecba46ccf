// The refinement's incremental bookkeeping (issue: speed and scale): after many batches
// and moves, the restricted state that update() kept by visiting only the noted stars,
// in parallel or not, equals a fresh computation; cached badness equals recomputed
// badness; and the mesh does not depend on the thread count.
#include "../../core/src/BadElements.h"
#include "../../core/src/Optimizer.h"
#include "../../core/src/PscMembership.h"
#include "InternalMeshHarness.h"
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/Mesher.h"

#include <gtest/gtest.h>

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
