// The estimate made before meshing (issue 14) against the runs it announces: vertex
// counts within a factor two on the shared models and on generated shapes, and the
// warnings about large or over-limit runs before the first progress call. Labelled
// "estimate" (not "core"): the runs at 2% and 1% take a few minutes, too long under ASan.
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceIO.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

using namespace isotet;
using namespace isotet::testing;

namespace {

SurfaceInput sharedModel(const std::string& name)
{
  SurfaceInput input = readSurfaceFile(std::string(ISOTET_DATA_DIR) + "/" + name + ".off");
  input.sharpEdges = detectSharpEdges(input.points, input.faces, 60);
  return input;
}

MeshOptions refinementAlone()
{
  MeshOptions options;
  options.optimizer = Optimizer::None;
  options.perturbSlivers = false;
  return options;
}

/// Meshes at `size` times the diagonal (approximation 0.2%), prints estimate and result,
/// and checks the factor.
void expectEstimateWithinFactorTwo(const std::string& name, const SurfaceInput& input, double size,
                                   const MeshOptions& options, const ScalarField& sizing = {})
{
  const InputComplex complex = InputComplex::build(input);
  const double diagonal = complex.bounds().diagonal();
  Criteria criteria;
  criteria.maxEdgeLength = size * diagonal;
  criteria.approximationError = 0.002 * diagonal;
  criteria.sizingField = sizing;
  const SizeEstimate estimate = estimateMesh(complex, criteria, options);
  const TetMesh mesh = generateMesh(complex, criteria, options);
  const double vertices = static_cast<double>(mesh.points.size());
  const double tets = static_cast<double>(mesh.tets.size());
  std::printf("%-9s size %4.1f%% %-10s estimate %8.0f vertices %9.0f tets, meshed %8.0f vertices %9.0f tets: "
              "ratio %.2f vertices, %.2f tets\n",
              name.c_str(), 100 * size, options.optimizer == Optimizer::None ? "refinement" : "full", estimate.vertices,
              estimate.tets, vertices, tets, estimate.vertices / vertices, estimate.tets / tets);
  EXPECT_EQ(mesh.stats.estimate.vertices, estimate.vertices) << "generateMesh made another estimate";
  EXPECT_GE(estimate.vertices, 0.5 * vertices) << name;
  EXPECT_LE(estimate.vertices, 2.0 * vertices) << name;
  EXPECT_GE(estimate.tets, 0.5 * tets) << name;
  EXPECT_LE(estimate.tets, 2.0 * tets) << name;
}

} // namespace

TEST(SizeEstimate, SharedModelsAtFivePercentFullPipeline)
{
  for (const char* name : {"fandisk", "elephant", "part"})
    expectEstimateWithinFactorTwo(name, sharedModel(name), 0.05, MeshOptions{});
}

TEST(SizeEstimate, SharedModelsAtFiveAndTwoPercentRefinement)
{
  for (const char* name : {"fandisk", "elephant", "part"})
    for (double size : {0.05, 0.02})
      expectEstimateWithinFactorTwo(name, sharedModel(name), size, refinementAlone());
}

// At 1% refinement alone takes 3-5 minutes on fandisk and part (213 K and 258 K
// vertices, measured once: estimates within 1% of both); elephant, the smallest there,
// keeps the 1% size in CI.
TEST(SizeEstimate, ElephantAtOnePercentRefinement)
{
  expectEstimateWithinFactorTwo("elephant", sharedModel("elephant"), 0.01, refinementAlone());
}

TEST(SizeEstimate, GeneratedShapes)
{
  for (double size : {0.1, 0.05})
  {
    expectEstimateWithinFactorTwo("sphere", shapes::sphere(1.0, {0, 0, 0}, 4), size, refinementAlone());
    expectEstimateWithinFactorTwo("cube", shapes::cube(1.0, {0, 0, 0}, 4), size, refinementAlone());
    expectEstimateWithinFactorTwo("cylinder", shapes::cylinder(0.5, 2.0, 48, 12), size, refinementAlone());
    expectEstimateWithinFactorTwo("nested", shapes::nestedSpheres(0.5, false), size, refinementAlone());
  }
  expectEstimateWithinFactorTwo("sphere", shapes::sphere(1.0, {0, 0, 0}, 4), 0.1, MeshOptions{});
}

/// Records the order of warnings and progress calls.
struct OrderMonitor : ProgressMonitor
{
  std::vector<std::string> events; ///< "warning: ..." or "progress: phase"
  bool abortAtOnce = false;
  void progress(const std::string& phase, int, double) override { events.push_back("progress: " + phase); }
  bool abortRequested() override { return abortAtOnce; }
  void warning(const std::string& message) override { events.push_back("warning: " + message); }
};

TEST(SizeEstimate, OverTheVertexLimitWarnsBeforeMeshingStarts)
{
  const InputComplex complex = InputComplex::build(shapes::sphere(1.0, {0, 0, 0}, 3));
  Criteria criteria;
  criteria.maxEdgeLength = 0.1;
  MeshOptions options = refinementAlone();
  options.maxVertices = 400;
  OrderMonitor monitor;
  const TetMesh m = generateMesh(complex, criteria, options, &monitor);
  ASSERT_GE(monitor.events.size(), 2u);
  EXPECT_EQ(monitor.events[0].rfind("warning: the criteria call for", 0), 0u) << monitor.events[0];
  EXPECT_NE(monitor.events[0].find("MaxVertices 400"), std::string::npos) << monitor.events[0];
  EXPECT_NE(monitor.events[0].find("would fit"), std::string::npos) << monitor.events[0];
  EXPECT_EQ(monitor.events[1], "progress: initialization");
  EXPECT_TRUE(m.stats.hitVertexLimit);

  // The sizes it names fit the limit by the same estimate, and smaller ones would not.
  // Here the default approximation bound alone needs more than 400 vertices on a sphere.
  const SizeEstimate e = estimateMesh(complex, criteria, options);
  EXPECT_GT(e.sizeScaleToFit, 1.0);
  EXPECT_GT(e.approximationScaleToFit, 1.0);
  EXPECT_NE(monitor.events[0].find("and an approximation error of about"), std::string::npos) << monitor.events[0];
  auto scaled = [&](double factor) {
    Criteria c = criteria;
    c.maxEdgeLength = criteria.maxEdgeLength * e.sizeScaleToFit * factor;
    c.approximationError = 0.002 * complex.bounds().diagonal() * e.approximationScaleToFit * factor;
    return estimateMesh(complex, c, options).vertices;
  };
  EXPECT_LE(scaled(1.001), 0.9 * options.maxVertices);
  EXPECT_GT(scaled(0.99), 0.9 * options.maxVertices);

  // With a loose approximation bound, the size alone is scaled.
  Criteria loose = criteria;
  loose.approximationError = 0.05;
  const SizeEstimate f = estimateMesh(complex, loose, options);
  EXPECT_GT(f.sizeScaleToFit, 1.0);
  EXPECT_EQ(f.approximationScaleToFit, 1.0);
  loose.maxEdgeLength = criteria.maxEdgeLength * f.sizeScaleToFit * 1.001;
  EXPECT_LE(estimateMesh(complex, loose, options).vertices, 0.9 * options.maxVertices);
}

TEST(SizeEstimate, ALargeRunIsAnnouncedBeforeItStarts)
{
  // 1% of a unit sphere's size: millions of tets. Aborted at once; the warning comes first.
  const InputComplex complex = InputComplex::build(shapes::sphere(1.0, {0, 0, 0}, 3));
  Criteria criteria;
  criteria.maxEdgeLength = 0.01;
  MeshOptions options;
  options.maxVertices = 100000000;
  OrderMonitor monitor;
  monitor.abortAtOnce = true;
  const TetMesh m = generateMesh(complex, criteria, options, &monitor);
  ASSERT_GE(monitor.events.size(), 2u);
  EXPECT_EQ(monitor.events[0].rfind("warning: a large run", 0), 0u) << monitor.events[0];
  EXPECT_EQ(monitor.events[1], "progress: initialization");
  EXPECT_GT(m.stats.estimate.tets, LargeRunTets);
  EXPECT_TRUE(m.stats.aborted);
}

TEST(SizeEstimate, ASmallRunIsNotWarnedAbout)
{
  const InputComplex complex = InputComplex::build(shapes::sphere(1.0, {0, 0, 0}, 3));
  Criteria criteria;
  criteria.maxEdgeLength = 0.3;
  OrderMonitor monitor;
  generateMesh(complex, criteria, refinementAlone(), &monitor);
  for (const std::string& e : monitor.events)
    EXPECT_EQ(e.rfind("warning", 0), std::string::npos) << e;
}

TEST(SizeEstimate, SizingFieldIsSampledInTheVolume)
{
  // Half the size in the half-space x > 0: 8 times the volume vertices there, 4.5 overall.
  const InputComplex complex = InputComplex::build(shapes::sphere(1.0, {0, 0, 0}, 4));
  Criteria uniform;
  uniform.maxEdgeLength = 0.2;
  Criteria graded = uniform;
  graded.sizingField = [](const Vec3& p) { return p[0] > 0 ? 0.1 : 0.2; };
  const SizeEstimate a = estimateMesh(complex, uniform, refinementAlone());
  const SizeEstimate b = estimateMesh(complex, graded, refinementAlone());
  EXPECT_NEAR(b.volumeVertices / a.volumeVertices, 4.5, 0.5);
  expectEstimateWithinFactorTwo("graded", shapes::sphere(1.0, {0, 0, 0}, 4), 0.05, refinementAlone(),
                                graded.sizingField);
}
