// Input complex (paper 2.1): every validation error, and the analysis of generated shapes.
#include "TestShapes.h"
#include "isotet/InputComplex.h"
#include "isotet/SurfaceIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

using namespace isotet;

namespace {

/// Expects InputComplex::build to throw the given kind with a message containing `mention`.
void expectError(const SurfaceInput& s, InputErrorKind kind, const std::string& mention)
{
  try
  {
    InputComplex::build(s);
    FAIL() << "expected " << toString(kind);
  }
  catch (const InputError& e)
  {
    EXPECT_EQ(e.kind(), kind) << e.what();
    EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(toString(kind), 0), 0u) << e.what();
  }
}

SurfaceInput tetrahedron()
{
  SurfaceInput s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  s.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return s;
}

int countKind(const InputComplex& c, FeatureKind k)
{
  int n = 0;
  for (const auto& f : c.featureVertices())
    n += f.kind == k;
  return n;
}

} // namespace

TEST(InputValidation, EmptyInput)
{
  expectError(SurfaceInput{}, InputErrorKind::EmptyInput, "0 points");
  SurfaceInput s = tetrahedron();
  s.faces.clear();
  expectError(s, InputErrorKind::EmptyInput, "0 faces");
}

TEST(InputValidation, NotTriangle)
{
  SurfaceInput s = shapes::cube(1, {0, 0, 0}, 1);
  s.faces[3] = {0, 1, 2, 3};
  expectError(s, InputErrorKind::NotTriangle, "face 3 has 4 vertices");
}

TEST(InputValidation, IndexOutOfRange)
{
  SurfaceInput s = tetrahedron();
  s.faces[2][1] = 7;
  expectError(s, InputErrorKind::IndexOutOfRange, "face 2 refers to vertex 7");
  s = tetrahedron();
  s.faces[1][0] = -1;
  expectError(s, InputErrorKind::IndexOutOfRange, "face 1");
}

TEST(InputValidation, NonFiniteCoordinate)
{
  SurfaceInput s = tetrahedron();
  s.points[2][1] = std::numeric_limits<double>::quiet_NaN();
  expectError(s, InputErrorKind::NonFiniteCoordinate, "point 2");
  s = tetrahedron();
  s.points[3][0] = std::numeric_limits<double>::infinity();
  expectError(s, InputErrorKind::NonFiniteCoordinate, "point 3");
}

TEST(InputValidation, DegenerateTriangle)
{
  SurfaceInput s = tetrahedron();
  s.faces[1] = {0, 1, 1};
  expectError(s, InputErrorKind::DegenerateTriangle, "triangle 1 (0, 1, 1) repeats a vertex");
  // Vertex 3 on edge 0-1 makes triangle (0, 1, 3) flat.
  s = tetrahedron();
  s.points[3] = {0.5, 0, 0};
  expectError(s, InputErrorKind::DegenerateTriangle, "triangle 1 (0, 1, 3) has zero area");
}

TEST(InputValidation, DuplicateTriangle)
{
  SurfaceInput s = tetrahedron();
  s.faces.push_back({2, 1, 0});
  expectError(s, InputErrorKind::DuplicateTriangle, "triangle 4 (2, 1, 0) duplicates triangle 0");
}

TEST(InputValidation, OpenBoundary)
{
  SurfaceInput s = shapes::sphere(1, {0, 0, 0}, 1);
  s.faces.erase(s.faces.begin() + 5);
  expectError(s, InputErrorKind::OpenBoundary, "belongs to triangle");
}

TEST(InputValidation, NonManifoldEdge)
{
  // Two tetrahedra glued along edge (0, 1) plus a third fin: three faces on one edge.
  SurfaceInput s = tetrahedron();
  s.points.push_back({0.5, -1, 0.5});
  s.faces.push_back({0, 1, 4});
  expectError(s, InputErrorKind::NonManifoldEdge, "edge (0, 1) is shared by 3 triangles");
}

TEST(InputValidation, NonManifoldVertex)
{
  // Two closed tetrahedra touching at one vertex.
  SurfaceInput s = tetrahedron();
  SurfaceInput t = tetrahedron();
  for (auto& p : t.points)
    p = Vec3{0, 0, 0} - p;
  shapes::append(s, t);
  for (auto& f : s.faces)
    for (int& v : f)
      if (v == 4)
        v = 0; // the second tetrahedron's origin is the first's
  // The reflected copy is inward; flip it so only the touching vertex is wrong.
  for (size_t f = 4; f < 8; ++f)
    std::swap(s.faces[f][1], s.faces[f][2]);
  expectError(s, InputErrorKind::NonManifoldVertex, "vertex 0 joins separate fans");
}

TEST(InputValidation, InconsistentOrientation)
{
  SurfaceInput s = shapes::sphere(1, {0, 0, 0}, 1);
  std::swap(s.faces[7][1], s.faces[7][2]);
  expectError(s, InputErrorKind::InconsistentOrientation, "in the same direction");
}

TEST(InputValidation, SelfIntersection)
{
  // Two spheres that overlap: each is fine, together they intersect.
  SurfaceInput s = shapes::sphere(1, {0, 0, 0}, 2);
  shapes::append(s, shapes::sphere(1, {1, 0, 0}, 2));
  expectError(s, InputErrorKind::SelfIntersection, "intersect");
}

TEST(InputValidation, SharpEdgeNotOnSurface)
{
  SurfaceInput s = tetrahedron();
  s.points.push_back({5, 5, 5});
  s.sharpEdges = {{0, 1}, {0, 4}};
  expectError(s, InputErrorKind::SharpEdgeNotOnSurface, "sharp edge 1 (0, 4)");
  s.sharpEdges = {{0, 9}};
  expectError(s, InputErrorKind::IndexOutOfRange, "sharp edge 0 (0, 9)");
}

TEST(InputValidation, InvalidFeatureVertexAndPatchIds)
{
  SurfaceInput s = tetrahedron();
  s.userFeatureVertices = {12};
  expectError(s, InputErrorKind::InvalidFeatureVertex, "feature vertex 12");
  s = tetrahedron();
  s.patchIds = {0, 1};
  expectError(s, InputErrorKind::InvalidPatchIds, "2 patch ids given for 4 triangles");
}

TEST(InputAnalysis, CubeHasTwelveCreasesEightCornersSixPatches)
{
  const InputComplex c = InputComplex::build(shapes::cube(2.0, {0, 0, 0}, 3));
  EXPECT_EQ(c.creases().size(), 12u);
  EXPECT_EQ(countKind(c, FeatureKind::Corner), 8);
  EXPECT_EQ(c.featureVertices().size(), 8u);
  EXPECT_EQ(c.patchCount(), 6);
  EXPECT_EQ(c.components().size(), 1u);
  EXPECT_EQ(c.subdomainCount(), 1);
  for (const auto& crease : c.creases())
  {
    EXPECT_FALSE(crease.closed);
    EXPECT_EQ(crease.segmentCount(), 3); // n = 3 grid cells along each cube edge
    EXPECT_GE(c.vertexFeature(crease.vertices.front()), 0);
    EXPECT_GE(c.vertexFeature(crease.vertices.back()), 0);
  }
  EXPECT_EQ(c.sharpEdges().size(), 36u);
  // Every triangle of a face carries the face's patch: 6 patches of 18 triangles.
  std::vector<int> perPatch(6, 0);
  for (int p : c.trianglePatches())
    ++perPatch[p];
  for (int n : perPatch)
    EXPECT_EQ(n, 18);
}

TEST(InputAnalysis, DetectedCubeEdgesMatchTaggedOnes)
{
  SurfaceInput s = shapes::cube(1, {0, 0, 0}, 2);
  const size_t tagged = s.sharpEdges.size();
  s.sharpEdges = detectSharpEdges(s.points, s.faces, 60);
  EXPECT_EQ(s.sharpEdges.size(), tagged);
  const InputComplex c = InputComplex::build(s);
  EXPECT_EQ(c.creases().size(), 12u);
  EXPECT_EQ(c.patchCount(), 6);
  EXPECT_TRUE(detectSharpEdges(s.points, s.faces, 95).empty());
}

TEST(InputAnalysis, CylinderHasTwoClosedCreasesThreePatches)
{
  const InputComplex c = InputComplex::build(shapes::cylinder(0.5, 2.0, 24, 4));
  ASSERT_EQ(c.creases().size(), 2u);
  for (const auto& crease : c.creases())
  {
    EXPECT_TRUE(crease.closed);
    EXPECT_EQ(crease.segmentCount(), 24);
  }
  EXPECT_TRUE(c.featureVertices().empty());
  EXPECT_EQ(c.patchCount(), 3);
}

TEST(InputAnalysis, SphereHasOnePatchNoCrease)
{
  const InputComplex c = InputComplex::build(shapes::sphere(1, {0, 0, 0}, 2));
  EXPECT_TRUE(c.creases().empty());
  EXPECT_TRUE(c.featureVertices().empty());
  EXPECT_EQ(c.patchCount(), 1);
  EXPECT_NEAR(c.components()[0].enclosedVolume, 4.0 / 3.0 * std::acos(-1.0), 0.15);
}

TEST(InputAnalysis, UserTipsAndCuspsAndDarts)
{
  SurfaceInput s = shapes::sphere(1, {0, 0, 0}, 2);
  // A chain of two sharp edges a-b-c: a and c are darts; b is a cusp only if the user says so.
  const auto& f = s.faces[0];
  const int a = f[0], b = f[1], c = f[2];
  s.sharpEdges = {{a, b}, {b, c}};
  s.userFeatureVertices = {b, s.faces[40][0]};
  const InputComplex cx = InputComplex::build(s);
  EXPECT_EQ(countKind(cx, FeatureKind::Dart), 2);
  EXPECT_EQ(countKind(cx, FeatureKind::Cusp), 1);
  EXPECT_EQ(countKind(cx, FeatureKind::Tip), s.faces[40][0] == a || s.faces[40][0] == c ? 0 : 1);
  EXPECT_EQ(cx.creases().size(), 2u); // the cusp splits the chain
  EXPECT_EQ(cx.vertexLocation(b), VertexLocation::Feature);
}

TEST(InputAnalysis, GivenPatchIdsAreKeptAndTheirBordersBecomeCreases)
{
  SurfaceInput s = shapes::sphere(1, {0, 0, 0}, 2);
  for (size_t f = 0; f < s.faces.size(); ++f)
  {
    const Vec3 centroid = (1.0 / 3) * (s.points[s.faces[f][0]] + s.points[s.faces[f][1]] + s.points[s.faces[f][2]]);
    s.patchIds.push_back(centroid[2] > 0 ? 7 : 3);
  }
  const InputComplex c = InputComplex::build(s);
  EXPECT_EQ(c.patchCount(), 2);
  EXPECT_EQ(c.creases().size(), 1u);
  EXPECT_TRUE(c.creases()[0].closed);
}

TEST(InputAnalysis, NestedSpheresBoundOneCavity)
{
  const InputComplex c = InputComplex::build(shapes::nestedSpheres(0.5, true));
  ASSERT_EQ(c.components().size(), 2u);
  const auto& outer = c.components()[0];
  const auto& inner = c.components()[1];
  EXPECT_EQ(outer.parent, -1);
  EXPECT_EQ(inner.parent, 0);
  EXPECT_EQ(inner.depth, 1);
  EXPECT_TRUE(inner.boundsCavity);
  EXPECT_FALSE(outer.boundsCavity);
  EXPECT_EQ(c.subdomainCount(), 1);
  EXPECT_EQ(inner.insideSubdomain, 0);
}

TEST(InputAnalysis, OutwardInnerSphereSeparatesASubdomain)
{
  const InputComplex c = InputComplex::build(shapes::nestedSpheres(0.5, false));
  EXPECT_EQ(c.subdomainCount(), 2);
  EXPECT_FALSE(c.components()[1].boundsCavity);
  EXPECT_EQ(c.components()[1].insideSubdomain, 2);
}

TEST(InputAnalysis, InwardOuterSurfaceIsFlippedWithAWarning)
{
  const InputComplex c = InputComplex::build(shapes::sphere(1, {0, 0, 0}, 1, true));
  EXPECT_GT(c.components()[0].enclosedVolume, 0);
  EXPECT_EQ(c.warnings().size(), 1u);
}

TEST(InputAnalysis, TwoDisjointPartsAreTwoSubdomains)
{
  SurfaceInput s = shapes::cube(1, {0, 0, 0}, 1);
  shapes::append(s, shapes::cube(1, {3, 0, 0}, 1));
  const InputComplex c = InputComplex::build(s);
  EXPECT_EQ(c.components().size(), 2u);
  EXPECT_EQ(c.subdomainCount(), 2);
  EXPECT_EQ(c.creases().size(), 24u);
  EXPECT_EQ(c.patchCount(), 12);
}

TEST(SurfaceFile, MissingTruncatedAndGarbageFilesAreRefused)
{
  EXPECT_THROW(readSurfaceFile("/nonexistent/surface.off"), std::runtime_error);
  const std::string truncated = testing::TempDir() + "truncated.off";
  std::ofstream(truncated) << "OFF\n4 4 0\n0 0 0\n1 0 0\n";
  EXPECT_THROW(readSurfaceFile(truncated), std::runtime_error);
  const std::string garbage = testing::TempDir() + "garbage.off";
  std::ofstream(garbage) << "\x01\x02 this is not a mesh at all \xff";
  EXPECT_THROW(readSurfaceFile(garbage), std::runtime_error);
  const std::string unknown = testing::TempDir() + "surface.xyz";
  std::ofstream(unknown) << "1 2 3\n";
  EXPECT_THROW(readSurfaceFile(unknown), std::runtime_error);
}

TEST(SurfaceFile, FandiskAnalysedAtSixtyDegrees)
{
  SurfaceInput s = readSurfaceFile(std::string(ISOTET_DATA_DIR) + "/fandisk.off");
  s.sharpEdges = detectSharpEdges(s.points, s.faces, 60);
  const InputComplex c = InputComplex::build(s);
  std::cout << "fandisk.off at 60 degrees: " << s.points.size() << " points, " << c.triangles().size()
            << " triangles, " << s.sharpEdges.size() << " sharp edges, " << c.creases().size() << " creases, "
            << countKind(c, FeatureKind::Corner) << " corners, " << countKind(c, FeatureKind::Dart)
            << " darts, " << c.patchCount() << " patches" << std::endl;
  EXPECT_EQ(c.triangles().size(), 14454u);
  EXPECT_EQ(c.components().size(), 1u);
  EXPECT_GT(c.creases().size(), 10u);
  EXPECT_GT(c.patchCount(), 10);
}
