// Refinement alone on a shared CAD model (part.off: sharp creases, corners).
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceIO.h"
#include "isotet/SurfaceOracle.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace isotet;
using namespace isotet::testing;

TEST(MesherModels, PartMeetsAllCriteria)
{
  SurfaceInput input = readSurfaceFile(std::string(ISOTET_SHARED_DATA_DIR) + "/part.off");
  input.sharpEdges = detectSharpEdges(input.points, input.faces, 60);
  const InputComplex complex = InputComplex::build(input);
  ASSERT_GT(complex.creases().size(), 0u);
  const double diagonal = complex.bounds().diagonal();
  Criteria criteria;
  criteria.maxEdgeLength = 0.04 * diagonal;
  criteria.approximationError = 0.001 * diagonal;
  criteria.manifoldBoundary = true;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  std::printf("part: %zu points, %zu tets, %d rounds, %.2f s\n", m.points.size(), m.tets.size(), m.stats.rounds,
              m.stats.secondsInitialization + m.stats.secondsRefinement);

  EXPECT_EQ(m.stats.remainingBadElements, 0);
  EXPECT_EQ(countNonPositiveTets(m), 0);
  const FacetReport f = checkFacets(m);
  EXPECT_EQ(f.overShared + f.duplicatedTets + f.boundaryNotOnce + f.onceNotBoundary + f.boundaryInward, 0);
  EXPECT_EQ(countNonManifoldBoundaryVertices(m), 0);
  EXPECT_LE(worstEdgeOverSizing(m, [&](const Vec3&) { return criteria.maxEdgeLength; }), 1 + 1e-9);
  double worstFacet = 0, worstTet = 0;
  for (const auto& t : m.boundaryTriangles)
    worstFacet = std::max(worstFacet, triangleRadiusEdge(m.points[t[0]], m.points[t[1]], m.points[t[2]]));
  for (const auto& t : m.tets)
    worstTet = std::max(worstTet, radiusEdgeRatio(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]));
  EXPECT_LE(worstFacet, criteria.facetShapeBound * (1 + 1e-9));
  EXPECT_LE(worstTet, criteria.tetShapeBound * (1 + 1e-9));

  const double volume = shapes::enclosedVolume(input);
  const double meshed = meshVolume(m);
  const SurfaceOracle oracle(complex);
  const double hausdorff = hausdorffDistance(m, complex, oracle);
  std::printf("part: volume %.6g vs %.6g (%.3f%%), Hausdorff %.3g = %.2f eps\n", meshed, volume,
              100 * (meshed - volume) / volume, hausdorff, hausdorff / criteria.approximationError);
  EXPECT_NEAR(meshed, volume, 0.01 * volume);
  EXPECT_LE(hausdorff, 3 * criteria.approximationError);
  // Every feature vertex of the input is a mesh vertex.
  int features = 0;
  for (int d : m.pointDimension)
    features += d == 0;
  EXPECT_EQ(features, static_cast<int>(complex.featureVertices().size()));
}
