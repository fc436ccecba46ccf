// Robustness of the mesher on inputs that must mesh: scale and translation invariance,
// cavities, disjoint parts, thin plates, criteria that cannot be met.
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace isotet;
using namespace isotet::testing;

namespace {

double minDihedral(const TetMesh& m)
{
  double lo = 180;
  for (const auto& t : m.tets)
    lo = std::min(lo, dihedralAngleRange(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]])[0]);
  return lo;
}

SurfaceInput transformed(SurfaceInput s, double scale, const Vec3& shift)
{
  for (auto& p : s.points)
    p = shift + scale * p;
  return s;
}

} // namespace

// Default criteria follow the bounding box, so a scaled or moved cube is the same
// problem: the same mesh up to the transformation.
TEST(Robustness, ScaledAndShiftedCubeGivesTheSameMesh)
{
  const SurfaceInput unit = shapes::cube(1.0, {0, 0, 0}, 2);
  const TetMesh reference = generateMesh(InputComplex::build(unit), Criteria{}, MeshOptions{});
  expectValidMesh(reference);
  const double referenceAngle = minDihedral(reference);
  struct Case
  {
    double scale;
    Vec3 shift;
  };
  for (const Case& c : {Case{1e-6, {0, 0, 0}}, Case{1e6, {0, 0, 0}}, Case{1.0, {1e4, -2e4, 3e4}},
                        Case{1e-6, {1e-3, 2e-3, -1e-3}}})
  {
    SCOPED_TRACE("scale " + std::to_string(c.scale) + ", shift " + std::to_string(c.shift[0]));
    const TetMesh m = generateMesh(InputComplex::build(transformed(unit, c.scale, c.shift)), Criteria{}, MeshOptions{});
    expectValidMesh(m);
    EXPECT_EQ(m.points.size(), reference.points.size());
    EXPECT_EQ(m.tets.size(), reference.tets.size());
    EXPECT_NEAR(minDihedral(m), referenceAngle, 0.01);
    EXPECT_NEAR(meshVolume(m) / (c.scale * c.scale * c.scale), meshVolume(reference), 1e-6 * meshVolume(reference));
  }
}

TEST(Robustness, CubeWithInnerCavity)
{
  SurfaceInput s = shapes::cube(2.0, {0, 0, 0}, 2);
  shapes::append(s, shapes::box({1.0, 1.0, 1.0}, {0, 0, 0}, 2, true));
  const InputComplex complex = InputComplex::build(s);
  ASSERT_TRUE(complex.components()[1].boundsCavity);
  Criteria criteria;
  criteria.maxEdgeLength = 0.3;
  // Without it a boundary facet may join two faces across the cavity's reflex edges.
  criteria.preserveTopology = true;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  expectValidMesh(m);
  EXPECT_EQ(m.stats.remainingBadElements, 0);
  EXPECT_NEAR(meshVolume(m), 8.0 - 1.0, 0.01 * 7.0);
  int inCavity = 0;
  for (const auto& t : m.tets)
  {
    const Vec3 c = 0.25 * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]] + m.points[t[3]]);
    const double depth = 0.5 - std::max({std::abs(c[0]), std::abs(c[1]), std::abs(c[2])});
    if (depth > 0)
    {
      ++inCavity;
      std::printf("tet with centroid %.3f inside the cavity: (%.3f %.3f %.3f)\n", depth, c[0], c[1], c[2]);
    }
  }
  EXPECT_EQ(inCavity, 0);
}

TEST(Robustness, TwoDisjointPartsAreBothMeshed)
{
  SurfaceInput s = shapes::cube(1.0, {0, 0, 0}, 2);
  shapes::append(s, shapes::sphere(0.5, {2, 0, 0}, 3));
  const InputComplex complex = InputComplex::build(s);
  Criteria criteria;
  criteria.maxEdgeLength = 0.2;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  expectValidMesh(m);
  EXPECT_EQ(m.stats.remainingBadElements, 0);
  int inCube = 0, inSphere = 0;
  for (size_t i = 0; i < m.tets.size(); ++i)
  {
    const auto& t = m.tets[i];
    const Vec3 c = 0.25 * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]] + m.points[t[3]]);
    (c[0] < 1 ? inCube : inSphere) += 1;
    EXPECT_EQ(m.tetSubdomain[i], c[0] < 1 ? 1 : 2);
  }
  EXPECT_GT(inCube, 0);
  EXPECT_GT(inSphere, 0);
  EXPECT_NEAR(meshVolume(m), 1.0 + complex.components()[1].enclosedVolume, 0.02);
}

TEST(Robustness, ThinPlateMeshesValidly)
{
  // Thickness 1% of the width.
  const InputComplex complex = InputComplex::build(shapes::box({1.0, 1.0, 0.01}, {0, 0, 0}, 2));
  Criteria criteria;
  criteria.maxEdgeLength = 0.1;
  const TetMesh m = generateMesh(complex, criteria, MeshOptions{});
  expectValidMesh(m);
  EXPECT_EQ(m.stats.remainingBadElements, 0);
  EXPECT_NEAR(meshVolume(m), 0.01, 0.01 * 0.01);
}

TEST(Robustness, UnreachableCriteriaStopAtTheVertexBoundWithAWarning)
{
  const InputComplex complex = InputComplex::build(shapes::sphere(1.0, {0, 0, 0}, 3));
  Criteria criteria;
  criteria.approximationError = 1e-12;
  MeshOptions options;
  options.maxVertices = 800;
  RecordingMonitor monitor;
  const TetMesh m = generateMesh(complex, criteria, options, &monitor);
  EXPECT_TRUE(m.stats.hitVertexLimit);
  ASSERT_FALSE(monitor.warnings.empty());
  EXPECT_NE(monitor.warnings.front().find("vertex limit"), std::string::npos) << monitor.warnings.front();
  EXPECT_LE(m.points.size(), 800u + 100u); // the last batch may overshoot by its size at most
  expectValidMesh(m);
}
