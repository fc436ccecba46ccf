// Mesher behaviour beyond plain convergence: the topology criterion, sizing fields,
// limits, abort, determinism and the contract for features not implemented yet.
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

using namespace isotet;
using namespace isotet::testing;

namespace {

/// Boundary triangles whose vertices are not all on one of the two nested sheets.
int trianglesSpanningSheets(const TetMesh& m, double innerRadius)
{
  int mixed = 0;
  for (const auto& t : m.boundaryTriangles)
  {
    int outer = 0;
    for (int v : t)
      outer += norm(m.points[v]) > 0.5 * (1 + innerRadius);
    mixed += outer != 0 && outer != 3;
  }
  return mixed;
}

} // namespace

// Paper Fig. 8: nested spheres 0.1 apart meshed with l_max = 1, eps = 0.03. Without the
// topology criterion some restricted facets join the two sheets; with it none does.
TEST(MesherBehaviour, TopologyCriterionSeparatesCloseSheets)
{
  const double inner = 0.9;
  const InputComplex complex = InputComplex::build(shapes::nestedSpheres(inner, true));
  Criteria criteria;
  criteria.maxEdgeLength = 1.0;
  criteria.approximationError = 0.03;
  // Refinement alone shows the problem; optimization happens to avoid it here.
  MeshOptions refinementOnly;
  refinementOnly.optimizer = Optimizer::None;
  refinementOnly.perturbSlivers = false;
  const TetMesh loose = generateMesh(complex, criteria, refinementOnly);
  expectValidMesh(loose);
  const int looseMixed = trianglesSpanningSheets(loose, inner);
  EXPECT_GT(looseMixed, 0) << "the case no longer shows what the topology criterion is for";

  criteria.preserveTopology = true;
  const TetMesh strict = generateMesh(complex, criteria, MeshOptions{});
  std::printf("without topology: %d triangles join the sheets; with: %d (%zu vs %zu vertices)\n", looseMixed,
              trianglesSpanningSheets(strict, inner), loose.points.size(), strict.points.size());
  expectValidMesh(strict);
  EXPECT_EQ(strict.stats.remainingBadElements, 0);
  EXPECT_EQ(trianglesSpanningSheets(strict, inner), 0);
  for (size_t b = 0; b < strict.boundaryTriangles.size(); ++b)
    for (int v : strict.boundaryTriangles[b])
    {
      EXPECT_EQ(strict.pointDimension[v], 2);
      EXPECT_EQ(strict.pointFeatureIndex[v], strict.boundaryPatch[b]);
    }
}

TEST(MesherBehaviour, SizingFieldGradesTheMesh)
{
  const InputComplex complex = InputComplex::build(shapes::sphere(1.0, {0, 0, 0}, 4));
  Criteria criteria;
  criteria.maxEdgeLength = 10; // the field decides everywhere
  criteria.sizingField = [](const Vec3& p) { return 0.08 + 0.3 * std::abs(p[0]); };
  criteria.approximationError = 0.02;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  expectValidMesh(m);
  EXPECT_EQ(m.stats.remainingBadElements, 0);
  EXPECT_LE(worstEdgeOverSizing(m, criteria.sizingField), 1 + 1e-9);

  // Mean tet edge length near the plane x = 0 against near the poles x = +-1.
  double nearSum = 0, farSum = 0;
  int nearCount = 0, farCount = 0;
  for (const auto& t : m.tets)
  {
    const Vec3 c = 0.25 * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]] + m.points[t[3]]);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
      {
        const double len = distance(m.points[t[i]], m.points[t[j]]);
        if (std::abs(c[0]) < 0.15)
          nearSum += len, ++nearCount;
        else if (std::abs(c[0]) > 0.7)
          farSum += len, ++farCount;
      }
  }
  ASSERT_GT(nearCount, 0);
  ASSERT_GT(farCount, 0);
  const double nearMean = nearSum / nearCount, farMean = farSum / farCount;
  std::printf("graded sphere: %zu vertices, mean edge %.3f near x=0, %.3f near the poles\n", m.points.size(),
              nearMean, farMean);
  EXPECT_GT(farMean, 2.0 * nearMean);
}

TEST(MesherBehaviour, VertexLimitWarnsAndStillGivesAValidMesh)
{
  const InputComplex complex = InputComplex::build(shapes::sphere(1.0, {0, 0, 0}, 3));
  Criteria criteria;
  criteria.maxEdgeLength = 0.1;
  MeshOptions options;
  options.maxVertices = 400;
  RecordingMonitor monitor;
  const TetMesh m = generateMesh(complex, criteria, options, &monitor);
  EXPECT_TRUE(m.stats.hitVertexLimit);
  EXPECT_FALSE(m.stats.hitRoundLimit);
  EXPECT_GT(m.stats.remainingBadElements, 0);
  // First the estimate's warning that the run will not fit, then the stop itself.
  ASSERT_EQ(monitor.warnings.size(), 2u);
  EXPECT_NE(monitor.warnings[0].find("MaxVertices 400"), std::string::npos);
  EXPECT_NE(monitor.warnings[1].find("refinement stopped at the vertex limit"), std::string::npos);
  EXPECT_LE(static_cast<int>(m.points.size()), options.maxVertices);
  expectValidMesh(m);
}

TEST(MesherBehaviour, RoundLimitWarnsAndStillGivesAValidMesh)
{
  const InputComplex complex = InputComplex::build(shapes::cube(1.0, {0, 0, 0}, 2));
  Criteria criteria;
  criteria.maxEdgeLength = 0.1;
  MeshOptions options;
  options.maxRounds = 30;
  RecordingMonitor monitor;
  const TetMesh m = generateMesh(complex, criteria, options, &monitor);
  EXPECT_TRUE(m.stats.hitRoundLimit);
  EXPECT_EQ(m.stats.rounds, options.maxRounds);
  ASSERT_EQ(monitor.warnings.size(), 1u);
  EXPECT_NE(monitor.warnings[0].find("round limit"), std::string::npos);
  expectValidMesh(m);
}

TEST(MesherBehaviour, AbortBetweenBatchesReturnsAValidMesh)
{
  const InputComplex complex = InputComplex::build(shapes::sphere(1.0, {0, 0, 0}, 3));
  Criteria criteria;
  criteria.maxEdgeLength = 0.1;
  RecordingMonitor monitor;
  monitor.abortAfterProgress = 40;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{}, &monitor);
  EXPECT_TRUE(m.stats.aborted);
  EXPECT_LE(m.stats.rounds, 40);
  expectValidMesh(m);
}

TEST(MesherBehaviour, SameSeedGivesTheSameMesh)
{
  const InputComplex complex = InputComplex::build(shapes::cylinder(0.5, 2.0, 32, 8));
  Criteria criteria;
  criteria.maxEdgeLength = 0.25;
  MeshOptions options;
  options.seed = 7;
  const TetMesh a = generateMesh(complex, criteria, options);
  const TetMesh b = generateMesh(complex, criteria, options);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.boundaryTriangles, b.boundaryTriangles);
  EXPECT_EQ(a.pointDimension, b.pointDimension);
  options.seed = 8;
  const TetMesh c = generateMesh(complex, criteria, options);
  expectValidMesh(c);
  EXPECT_EQ(c.stats.remainingBadElements, 0);
}

TEST(MesherBehaviour, DefaultCriteriaScaleWithTheInput)
{
  const InputComplex complex = InputComplex::build(shapes::cube(10.0, {5, 5, 5}, 2));
  const TetMesh m = generateMesh(complex, Criteria{}, MeshOptions{});
  expectValidMesh(m);
  const double size = 0.05 * complex.bounds().diagonal();
  EXPECT_LE(worstEdgeOverSizing(m, [&](const Vec3&) { return size; }), 1 + 1e-9);
  EXPECT_NEAR(meshVolume(m), 1000.0, 1.0);
}

TEST(MesherBehaviour, OptimizersAndPerturbationRunOnACoarseSphere)
{
  // Symmetric input (points on a sphere, cospherical stars) once crashed vertex moves.
  const InputComplex complex = InputComplex::build(shapes::sphere(1.0, {0, 0, 0}, 2));
  for (Optimizer rule : {Optimizer::NaturalODT, Optimizer::Lloyd, Optimizer::None})
    for (bool perturb : {true, false})
    {
      MeshOptions options;
      options.optimizer = rule;
      options.perturbSlivers = perturb;
      const TetMesh m = generateMesh(complex, Criteria{}, options);
      expectValidMesh(m);
      EXPECT_EQ(m.stats.remainingBadElements, 0);
      EXPECT_EQ(m.stats.optimizationPasses > 0, rule != Optimizer::None);
    }
}
