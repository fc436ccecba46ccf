// Refinement alone (paper 2.2-2.4, Algorithm 2) on generated shapes: validity of the
// tetrahedral mesh and of its boundary, and every user criterion met at the end.
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceOracle.h"

#include <gtest/gtest.h>

#include <cmath>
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
  expectValidMesh(m);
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
  // Every boundary vertex lies on the convex input, so the mesh is inside it. A boundary
  // facet with circumradius r sags s = r^2 / 2R below the sphere at its circumcenter,
  // at most the approximation bound, and by s (a^2 + b^2 + c^2) / 12 r^2 <= 3s/4 on
  // average over the facet: at most 3/4 of area x bound of the volume is missing.
  const double volume = shapes::enclosedVolume(input);
  const double area = 4 * M_PI; // the unit sphere's; the inscribed input's is a little less
  EXPECT_LE(meshVolume(m), volume * (1 + 1e-9));
  EXPECT_GE(meshVolume(m), volume - 0.75 * area * criteria.approximationError);
  const SurfaceOracle oracle(complex);
  EXPECT_LE(hausdorffDistance(m, complex, oracle), 3 * criteria.approximationError);
  for (size_t i = 0; i < m.points.size(); ++i)
    if (m.pointDimension[i] == 2)
      EXPECT_LT(oracle.closestOnSurface(m.points[i]).distance, 1e-9);
}

TEST(MesherShapes, CubeKeepsCornersAndSharpEdges)
{
  const SurfaceInput input = shapes::cube(1.0, {0, 0, 0}, 4);
  const InputComplex complex = InputComplex::build(input);
  Criteria criteria;
  criteria.maxEdgeLength = 0.2;
  criteria.approximationError = 0.005;
  criteria.manifoldBoundary = true;
  criteria.preserveTopology = true;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  printSummary("cube", m);
  expectCriteriaMet(m, complex, criteria, true);
  EXPECT_NEAR(meshVolume(m), 1.0, 0.01);
  const SurfaceOracle oracle(complex);
  EXPECT_LE(hausdorffDistance(m, complex, oracle), 3 * criteria.approximationError);
  // The eight corners are vertices, and crease vertices lie on the cube's edges.
  int corners = 0;
  for (size_t i = 0; i < m.points.size(); ++i)
  {
    const Vec3& p = m.points[i];
    if (m.pointDimension[i] == 0)
    {
      ++corners;
      for (double c : p)
        EXPECT_NEAR(std::abs(c), 0.5, 1e-12);
    }
    if (m.pointDimension[i] == 1)
    {
      int atExtremes = 0;
      for (double c : p)
        atExtremes += std::abs(std::abs(c) - 0.5) < 1e-9;
      EXPECT_GE(atExtremes, 2) << "crease vertex off the cube's edges";
    }
  }
  EXPECT_EQ(corners, 8);
  // With the topology criterion every boundary triangle lies in one face of the cube.
  for (const auto& t : m.boundaryTriangles)
  {
    bool sharedPlane = false;
    for (int axis = 0; axis < 3 && !sharedPlane; ++axis)
      for (double side : {-0.5, 0.5})
      {
        bool all = true;
        for (int v : t)
          all = all && std::abs(m.points[v][axis] - side) < 1e-9;
        sharedPlane = sharedPlane || all;
      }
    EXPECT_TRUE(sharedPlane);
  }
}

TEST(MesherShapes, CylinderMeetsAllCriteria)
{
  const SurfaceInput input = shapes::cylinder(0.5, 2.0, 48, 12);
  const InputComplex complex = InputComplex::build(input);
  Criteria criteria;
  criteria.maxEdgeLength = 0.2;
  criteria.approximationError = 0.01;
  criteria.manifoldBoundary = true;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  printSummary("cylinder", m);
  expectCriteriaMet(m, complex, criteria, true);
  const double volume = shapes::enclosedVolume(input);
  EXPECT_NEAR(meshVolume(m), volume, 0.01 * volume);
  const SurfaceOracle oracle(complex);
  EXPECT_LE(hausdorffDistance(m, complex, oracle), 3 * criteria.approximationError);
  int rimVertices = 0;
  for (size_t i = 0; i < m.points.size(); ++i)
    if (m.pointDimension[i] == 1)
    {
      ++rimVertices;
      EXPECT_NEAR(std::abs(m.points[i][2]), 1.0, 1e-9);
    }
  EXPECT_GE(rimVertices, 2 * 16); // rim length pi over sizing 0.2, on both rims
}

TEST(MesherShapes, HollowBallLeavesTheCavityEmpty)
{
  const SurfaceInput input = shapes::nestedSpheres(0.5, true);
  const InputComplex complex = InputComplex::build(input);
  Criteria criteria;
  criteria.maxEdgeLength = 0.2;
  criteria.approximationError = 0.01;
  criteria.manifoldBoundary = true;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  printSummary("hollow ball", m);
  expectCriteriaMet(m, complex, criteria, true);
  const double volume = shapes::enclosedVolume(input);
  EXPECT_NEAR(meshVolume(m), volume, 0.01 * volume);
  for (const auto& t : m.tets)
  {
    const Vec3 c = 0.25 * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]] + m.points[t[3]]);
    EXPECT_GT(norm(c), 0.5 - 0.05);
  }
  const SurfaceOracle oracle(complex);
  EXPECT_LE(hausdorffDistance(m, complex, oracle), 3 * criteria.approximationError);
}

TEST(MesherShapes, NestedSheetsGiveTwoSubdomains)
{
  const SurfaceInput input = shapes::nestedSpheres(0.5, false);
  const InputComplex complex = InputComplex::build(input);
  ASSERT_EQ(complex.subdomainCount(), 2);
  Criteria criteria;
  criteria.maxEdgeLength = 0.2;
  criteria.approximationError = 0.003; // 1% of the inner ball's volume needs a fine chord error
  criteria.manifoldBoundary = true;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  printSummary("two sub-domains", m);
  expectCriteriaMet(m, complex, criteria, true);
  // Each sub-domain's tets fill its own region: the inner ball and the shell around it.
  double volume[3] = {0, 0, 0};
  for (size_t t = 0; t < m.tets.size(); ++t)
  {
    const auto& q = m.tets[t];
    ASSERT_GE(m.tetSubdomain[t], 1);
    ASSERT_LE(m.tetSubdomain[t], 2);
    volume[m.tetSubdomain[t]] += signedVolume(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]);
  }
  const double inner = shapes::enclosedVolume(shapes::sphere(0.5, {0, 0, 0}, 3));
  const double outer = shapes::enclosedVolume(shapes::sphere(1.0, {0, 0, 0}, 3));
  const double innerMeshed = std::min(volume[1], volume[2]), shellMeshed = std::max(volume[1], volume[2]);
  EXPECT_NEAR(innerMeshed, inner, 0.01 * inner);
  EXPECT_NEAR(shellMeshed, outer - inner, 0.01 * (outer - inner));
}

/// The full pipeline's promises on a generated shape: a valid mesh of the shape's volume
/// whose worst tet meets the sliver bound.
void expectWholeGoodMesh(const char* name, const SurfaceInput& input, double size)
{
  const InputComplex complex = InputComplex::build(input);
  Criteria criteria;
  criteria.maxEdgeLength = size * complex.bounds().diagonal();
  criteria.approximationError = 0.002 * complex.bounds().diagonal();
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  printSummary(name, m);
  expectValidMesh(m);
  EXPECT_EQ(m.stats.remainingBadElements, 0);
  const double volume = shapes::enclosedVolume(input);
  EXPECT_NEAR(meshVolume(m), volume, 0.02 * volume);
  EXPECT_GE(worstMinDihedral(m), MeshOptions{}.sliverBound);
}

TEST(MesherShapes, TorusIsMeshedWhole)
{
  // Four samples around the hole reach no part of the tube with a Voronoi edge: the
  // mesher used to stop at once with no tet ("the mesher produced no tetrahedra").
  expectWholeGoodMesh("torus", shapes::torus(), 0.05);
}

TEST(MesherShapes, WedgeWithASlantedSideIsMeshed)
{
  // Points of the slanted side are coplanar up to rounding: the double circumcenter of a
  // cell among them was not finite, and the run ended with "a Steiner point is not
  // finite" before circumcenters were recomputed exactly in that case.
  // Written to a file with 9 decimals, as an OFF exporter would: the slanted side's
  // points are then coplanar up to 1e-9, cells among them nearly flat.
  SurfaceInput input = shapes::wedgePrism(35, 0.8, 6, 5);
  for (Vec3& p : input.points)
    for (double& x : p)
      x = std::round(x * 1e9) / 1e9;
  expectWholeGoodMesh("wedge", input, 0.05);
}

TEST(MesherShapes, AWedgeSharperThanTheSliverBoundEndsWithinTheVertexBudget)
{
  // Its 12-degree edge cannot be met at a 20-degree sliver bound. With optimization
  // interleaved, each batch fixed what the last pass broke near the edge: the run went
  // past 200 batches and 1.6 M moves towards the vertex limit (about 2400 vertices once
  // the optimization is left out of a refinement that stops making progress).
  SurfaceInput input = shapes::wedgePrism(12, 0.8, 6, 5);
  for (Vec3& p : input.points)
    for (double& x : p)
      x = std::round(x * 1e9) / 1e9;
  const InputComplex complex = InputComplex::build(input);
  Criteria criteria;
  criteria.maxEdgeLength = 0.05 * complex.bounds().diagonal();
  criteria.approximationError = 0.002 * complex.bounds().diagonal();
  MeshOptions options;
  options.maxVertices = 6000;
  const TetMesh m = generateMesh(complex, criteria, options);
  printSummary("12-degree wedge", m);
  expectValidMesh(m);
  EXPECT_FALSE(m.stats.hitVertexLimit);
  EXPECT_LT(m.points.size(), 4000u);
  const double volume = shapes::enclosedVolume(input);
  EXPECT_NEAR(meshVolume(m), volume, 0.02 * volume);
}
