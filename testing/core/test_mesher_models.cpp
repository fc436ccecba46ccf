// The full pipeline (NODT interleaved with refinement, then perturbation) on the shared
// models, checked against the input: validity, criteria, vertices on their support,
// slivers, Hausdorff distance, enclosed volume.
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

namespace {

SurfaceInput sharedModel(const char* name)
{
  SurfaceInput input = readSurfaceFile(std::string(ISOTET_DATA_DIR) + "/" + name + ".off");
  input.sharpEdges = detectSharpEdges(input.points, input.faces, 60);
  return input;
}

/// The evaluation's criteria: size 5% and approximation 0.2% of the diagonal, ratios 2.
struct ModelRun
{
  SurfaceInput input;
  InputComplex complex;
  Criteria criteria;
  TetMesh mesh;
  explicit ModelRun(const char* name, double size = 0.05, double approximation = 0.002, bool manifold = false)
    : input(sharedModel(name))
    , complex(InputComplex::build(input))
  {
    const double diagonal = complex.bounds().diagonal();
    criteria.maxEdgeLength = size * diagonal;
    criteria.approximationError = approximation * diagonal;
    criteria.manifoldBoundary = manifold;
    mesh = generateMesh(complex, criteria, MeshOptions{});
  }
};

/// Everything a simulation engineer relies on, measured on the output against the input.
void expectGoodMesh(const char* name, const ModelRun& r, double worstAllowed, double volumeTolerance = 0.01)
{
  const TetMesh& m = r.mesh;
  const double diagonal = r.complex.bounds().diagonal();
  const SurfaceOracle oracle(r.complex);
  const double hausdorff = hausdorffDistance(m, r.complex, oracle);
  const double volume = shapes::enclosedVolume(r.input), meshed = meshVolume(m);
  std::printf("%s: %zu vertices, %zu tets, worst dihedral %.2f, %d under %.0f (reported %d), Hausdorff %.2f eps, "
              "volume %+.3f%%, %d dropped\n",
              name, m.points.size(), m.tets.size(), worstMinDihedral(m), countTetsUnder(m, MeshOptions{}.sliverBound),
              MeshOptions{}.sliverBound, m.stats.sliversLeft, hausdorff / r.criteria.approximationError,
              100 * (meshed - volume) / volume, m.stats.droppedTets);
  expectValidMesh(m);
  EXPECT_EQ(m.stats.remainingBadElements, 0);
  expectCriteriaMet(m, r.criteria, r.criteria.maxEdgeLength);
  EXPECT_EQ(countVerticesOffTheirSupport(m, r.complex, oracle, 1e-9 * diagonal), 0);
  EXPECT_EQ(m.stats.droppedTets, 0);
  EXPECT_EQ(m.stats.boundaryFacetsNotRestricted, 0);
  // What the summary reports is what the mesh has.
  EXPECT_EQ(m.stats.sliversLeft, countTetsUnder(m, MeshOptions{}.sliverBound));
  EXPECT_GE(worstMinDihedral(m), worstAllowed);
  // Every boundary triangle against the input: its vertices are on it (above), and its
  // centroid, where a chord is farthest from a curved surface, near it. eps bounds the
  // distance from a restricted facet's circumcenter to the surface along its dual edge
  // (paper 2.2), not the centroid's distance: refinement alone measured 1.02 (fandisk),
  // 1.37 (part) and 1.44 (elephant) eps there, this pipeline 1.63, 0.94 and 1.43.
  double worstCentroid = 0;
  for (const auto& t : m.boundaryTriangles)
    worstCentroid = std::max(worstCentroid,
                             oracle.closestOnSurface((1.0 / 3.0) * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]])).distance);
  std::printf("%s: worst boundary centroid %.2f eps from the input\n", name, worstCentroid / r.criteria.approximationError);
  EXPECT_LE(worstCentroid, 2 * r.criteria.approximationError);
  EXPECT_LE(hausdorff, 3 * r.criteria.approximationError);
  EXPECT_NEAR(meshed, volume, volumeTolerance * volume);
}

} // namespace

TEST(MesherModels, FandiskEndsWithNoTetUnderTheSliverBound)
{
  const ModelRun r("fandisk");
  expectGoodMesh("fandisk", r, MeshOptions{}.sliverBound);
  // Every corner and dart of the input is a mesh vertex.
  int features = 0;
  for (int d : r.mesh.pointDimension)
    features += d == 0;
  EXPECT_EQ(features, static_cast<int>(r.complex.featureVertices().size()));
  EXPECT_GT(features, 0);
}

TEST(MesherModels, PartEndsWithNoTetUnderTheSliverBound)
{
  const ModelRun r("part");
  expectGoodMesh("part", r, MeshOptions{}.sliverBound);
}

TEST(MesherModels, ElephantEndsWithNoTetUnderTheSliverBound)
{
  // The elephant (150 feature vertices on its thin trunk, tusks and eyes; a surface at
  // its approximation bound) keeps a few slivers no perturbation move removes; they are
  // refined away between attempts (without that, 3 were left here, the worst at 18.3
  // degrees, and 1-5 at 11.8-18.5 degrees at nearby sizes).
  // Its thin, curved legs and trunk lose volume to any inscribed surface at eps = 0.2%:
  // refinement alone measured -1.33%, this pipeline -1.70%.
  const ModelRun r("elephant");
  expectGoodMesh("elephant", r, MeshOptions{}.sliverBound, 0.025);
}

TEST(MesherModels, PartWithFinerCriteriaAndAManifoldBoundary)
{
  // part.off has three closed creases and no corner at 60 degrees: no feature vertex.
  const ModelRun r("part", 0.04, 0.001, true);
  ASSERT_GT(r.complex.creases().size(), 0u);
  EXPECT_TRUE(r.complex.featureVertices().empty());
  expectGoodMesh("part (4%, manifold)", r, MeshOptions{}.sliverBound);
  EXPECT_EQ(countNonManifoldBoundaryVertices(r.mesh), 0);
  EXPECT_EQ(r.mesh.stats.restrictedFacetsInside, 0);
  int creaseVertices = 0;
  for (int d : r.mesh.pointDimension)
    creaseVertices += d == 1;
  EXPECT_GT(creaseVertices, 0);
}

TEST(MesherModels, StarPrismRefinesAtThreePercentWithoutStalling)
{
  // Refinement alone on testing/data/star.off at 3% of the diagonal used to stall with
  // 1439 vertices and 400 elements left: nearly flat cells on its flat faces got
  // floating-point circumcenters far from their true ones, so crease points computed
  // from their Voronoi faces lay near other vertices and every Steiner point was refused.
  const InputComplex complex = InputComplex::build(sharedModel("star"));
  Criteria criteria;
  criteria.maxEdgeLength = 0.03 * complex.bounds().diagonal();
  criteria.approximationError = 0.002 * complex.bounds().diagonal();
  MeshOptions options;
  options.optimizer = Optimizer::None;
  options.perturbSlivers = false;
  const TetMesh mesh = generateMesh(complex, criteria, options);
  std::printf("star at 3%%: %zu vertices, %d elements left\n", mesh.points.size(), mesh.stats.remainingBadElements);
  expectValidMesh(mesh);
  EXPECT_EQ(mesh.stats.remainingBadElements, 0);
  expectCriteriaMet(mesh, criteria, criteria.maxEdgeLength);
  EXPECT_GT(mesh.points.size(), 5000u);
}
