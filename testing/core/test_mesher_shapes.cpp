// Refinement alone (paper 2.2-2.4, Algorithm 2) on generated shapes: validity of the
// tetrahedral mesh and of its boundary, and every user criterion met at the end.
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceOracle.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace isotet;
using namespace isotet::testing;

namespace {

constexpr double kTol = 1e-9;

void printSummary(const char* name, const TetMesh& m)
{
  std::printf("%s: %zu points, %zu tets, %zu boundary triangles, %d rounds (%d relaxed), %.2f s\n", name,
              m.points.size(), m.tets.size(), m.boundaryTriangles.size(), m.stats.rounds, m.stats.relaxedRounds,
              m.stats.secondsInitialization + m.stats.secondsRefinement);
}

/// Everything a converged refinement promises, for a constant sizing.
void expectCriteriaMet(const TetMesh& m, const InputComplex& complex, const Criteria& criteria, bool manifold)
{
  EXPECT_FALSE(m.stats.hitVertexLimit);
  EXPECT_FALSE(m.stats.hitRoundLimit);
  EXPECT_EQ(m.stats.remainingBadElements, 0);
  ASSERT_FALSE(m.tets.empty());
  EXPECT_EQ(countNonPositiveTets(m), 0);
  const FacetReport f = checkFacets(m);
  EXPECT_EQ(f.overShared, 0);
  EXPECT_EQ(f.duplicatedTets, 0);
  EXPECT_EQ(f.boundaryNotOnce, 0);
  EXPECT_EQ(f.onceNotBoundary, 0);
  EXPECT_EQ(f.boundaryInward, 0);
  if (manifold)
    EXPECT_EQ(countNonManifoldBoundaryVertices(m), 0);

  const double size = criteria.maxEdgeLength;
  EXPECT_LE(worstEdgeOverSizing(m, [&](const Vec3&) { return size; }), 1 + kTol);
  double worstFacet = 0, worstTet = 0;
  for (const auto& t : m.boundaryTriangles)
    worstFacet = std::max(worstFacet, triangleRadiusEdge(m.points[t[0]], m.points[t[1]], m.points[t[2]]));
  for (const auto& t : m.tets)
    worstTet = std::max(worstTet, radiusEdgeRatio(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]));
  EXPECT_LE(worstFacet, criteria.facetShapeBound * (1 + kTol));
  EXPECT_LE(worstTet, criteria.tetShapeBound * (1 + kTol));
  ASSERT_EQ(m.boundaryPatch.size(), m.boundaryTriangles.size());
  for (int p : m.boundaryPatch)
  {
    EXPECT_GE(p, 0);
    EXPECT_LT(p, complex.patchCount());
  }
  ASSERT_EQ(m.pointDimension.size(), m.points.size());
  ASSERT_EQ(m.pointFeatureIndex.size(), m.points.size());
  for (size_t i = 0; i < m.points.size(); ++i)
  {
    EXPECT_GE(m.pointDimension[i], 0);
    EXPECT_LE(m.pointDimension[i], 3);
  }
}

} // namespace

TEST(MesherShapes, SphereMeetsAllCriteria)
{
  const SurfaceInput input = shapes::sphere(1.0, {0, 0, 0}, 4);
  const InputComplex complex = InputComplex::build(input);
  Criteria criteria;
  criteria.maxEdgeLength = 0.25;
  criteria.approximationError = 0.01;
  criteria.manifoldBoundary = true;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  printSummary("sphere", m);
  expectCriteriaMet(m, complex, criteria, true);
  const double volume = shapes::enclosedVolume(input);
  EXPECT_NEAR(meshVolume(m), volume, 0.01 * volume);
  const SurfaceOracle oracle(complex);
  EXPECT_LE(hausdorffDistance(m, complex, oracle), 3 * criteria.approximationError);
  for (size_t i = 0; i < m.points.size(); ++i)
    if (m.pointDimension[i] == 2)
      EXPECT_LT(oracle.closestOnSurface(m.points[i]).distance, 1e-9);
}
