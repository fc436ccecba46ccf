// Repair Input (issue 12): each repair step on a generated surface, what it changed, that
// the result passes the input checks, and that the same inputs fail without the repair.
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceIO.h"
#include "isotet/SurfaceRepair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

using namespace isotet;
using namespace isotet::testing;

namespace {

/// The error InputComplex::build gives, or "" when the surface is valid.
InputErrorKind buildError(const SurfaceInput& s, std::string& message)
{
  try
  {
    InputComplex::build(s);
  }
  catch (const InputError& e)
  {
    message = e.what();
    return e.kind();
  }
  message.clear();
  return InputErrorKind::EmptyInput;
}

/// Repairs a copy and checks that the result passes every input check.
SurfaceInput repaired(const SurfaceInput& s, RepairReport& report, const RepairOptions& options = {})
{
  SurfaceInput copy = s;
  report = repairSurface(copy, options);
  EXPECT_TRUE(report.ran);
  std::string message;
  buildError(copy, message);
  EXPECT_EQ(message, "") << "the repaired surface fails the input checks";
  return copy;
}

/// A coarse, fast mesh: refinement only.
TetMesh coarseMesh(const SurfaceInput& s, double size)
{
  Criteria criteria;
  criteria.maxEdgeLength = size;
  MeshOptions options;
  options.optimizer = Optimizer::None;
  options.perturbSlivers = false;
  return generateMesh(InputComplex::build(s), criteria, options);
}

/// The cube with the triangles of its z = +size/2 face reversed.
SurfaceInput cubeWithFlippedTop()
{
  SurfaceInput s = shapes::cube(1.0, {0, 0, 0}, 2);
  for (auto& f : s.faces)
    if (std::all_of(f.begin(), f.end(), [&](int v) { return s.points[v][2] == 0.5; }))
      std::swap(f[1], f[2]);
  return s;
}

/// The cube as an STL file gives it: corner 0 and 1 duplicated for some of their
/// triangles (one duplicate off by far less than the tolerance), and one triangle lost.
SurfaceInput cubeWithDuplicatesAndAMissingTriangle()
{
  SurfaceInput s = shapes::cube(1.0, {0, 0, 0}, 2);
  s.sharpEdges.clear();
  s.points.push_back(s.points[0]);
  Vec3 nearly = s.points[1];
  nearly[0] += 1e-9;
  s.points.push_back(nearly);
  const int copy0 = static_cast<int>(s.points.size()) - 2, copy1 = copy0 + 1;
  int redirected0 = 0, redirected1 = 0;
  for (auto& f : s.faces)
    for (int& v : f)
    {
      if (v == 0 && redirected0++ % 2 == 0)
        v = copy0;
      else if (v == 1 && redirected1++ % 2 == 0)
        v = copy1;
    }
  s.faces.erase(s.faces.begin() + 5);
  return s;
}

/// The cube with its edge (a, b) of the first triangle split by its midpoint c on one
/// side only, closed by the zero-area triangle (a, b, c): still closed and manifold.
SurfaceInput cubeWithZeroAreaTriangle(int& degenerate)
{
  SurfaceInput s = shapes::cube(1.0, {0, 0, 0}, 2);
  s.sharpEdges.clear();
  const auto t = s.faces[0];
  const int a = t[0], b = t[1], x = t[2];
  s.points.push_back(0.5 * (s.points[a] + s.points[b]));
  const int c = static_cast<int>(s.points.size()) - 1;
  s.faces[0] = {a, c, x};
  s.faces.push_back({c, b, x});
  degenerate = static_cast<int>(s.faces.size());
  s.faces.push_back({a, b, c});
  return s;
}

} // namespace

TEST(SurfaceRepair, OverlappingCubesBecomeTheirUnion)
{
  SurfaceInput s = shapes::cube(1.0, {0, 0, 0}, 2);
  shapes::append(s, shapes::cube(1.0, {0.3, 0.3, 0.3}, 2));
  std::string message;
  EXPECT_EQ(buildError(s, message), InputErrorKind::SelfIntersection) << message;
  EXPECT_TRUE(isRepairable(InputErrorKind::SelfIntersection));

  RepairReport report;
  const SurfaceInput u = repaired(s, report);
  EXPECT_GT(report.intersectionsResolved, 0) << report.summary();
  EXPECT_EQ(report.intersectionsLeft, 0);
  EXPECT_TRUE(report.changed());
  const double unionVolume = 2.0 - 0.7 * 0.7 * 0.7;
  EXPECT_NEAR(shapes::enclosedVolume(u), unionVolume, 1e-9);
  const InputComplex complex = InputComplex::build(u);
  EXPECT_EQ(complex.components().size(), 1u);
  EXPECT_EQ(complex.subdomainCount(), 1);
  // The cubes' edges stay sharp where they survive, and the curve where the cubes meet
  // becomes sharp too (autorefinement marks it): every patch is flat.
  EXPECT_GE(complex.creases().size(), 12u);

  const TetMesh mesh = coarseMesh(u, 0.25);
  expectValidMesh(mesh);
  EXPECT_NEAR(meshVolume(mesh), unionVolume, 0.01 * unionVolume);
}

TEST(SurfaceRepair, DuplicatedVerticesAreMergedAndTheMissingTriangleFilled)
{
  const SurfaceInput s = cubeWithDuplicatesAndAMissingTriangle();
  std::string message;
  EXPECT_EQ(buildError(s, message), InputErrorKind::OpenBoundary) << message;

  RepairReport report;
  const SurfaceInput r = repaired(s, report);
  EXPECT_EQ(report.verticesMerged, 2) << report.summary();
  EXPECT_EQ(report.holesFilled, 1);
  EXPECT_EQ(report.holeTrianglesAdded, 1);
  EXPECT_EQ(report.trianglesAfter, report.trianglesBefore + 1);
  EXPECT_EQ(r.faces.size(), 48u);
  EXPECT_EQ(r.points.size(), shapes::cube(1.0, {0, 0, 0}, 2).points.size());
  EXPECT_NEAR(shapes::enclosedVolume(r), 1.0, 1e-9);
  // The feature angle, applied to the result, finds the cube's 12 edges again.
  const SurfaceInput detected = [&] {
    SurfaceInput copy = s;
    RepairOptions options;
    options.featureAngle = 60;
    repairSurface(copy, options);
    return copy;
  }();
  const InputComplex complex = InputComplex::build(detected);
  EXPECT_EQ(complex.creases().size(), 12u);
  EXPECT_EQ(complex.featureVertices().size(), 8u);
}

TEST(SurfaceRepair, ToleranceDecidesWhatIsMerged)
{
  const SurfaceInput s = cubeWithDuplicatesAndAMissingTriangle();
  RepairOptions options;
  options.tolerance = 1e-12; // the near duplicate (1e-9 away) stays apart
  SurfaceInput copy = s;
  const RepairReport report = repairSurface(copy, options);
  EXPECT_EQ(report.verticesMerged, 1) << report.summary();
  EXPECT_DOUBLE_EQ(report.toleranceUsed, 1e-12);
}

TEST(SurfaceRepair, ZeroAreaTriangleIsRemoved)
{
  int degenerate = -1;
  const SurfaceInput s = cubeWithZeroAreaTriangle(degenerate);
  std::string message;
  EXPECT_EQ(buildError(s, message), InputErrorKind::DegenerateTriangle) << message;
  EXPECT_NE(message.find("triangle " + std::to_string(degenerate)), std::string::npos) << message;
  EXPECT_NE(message.find("zero area"), std::string::npos) << message;

  RepairReport report;
  const SurfaceInput r = repaired(s, report);
  EXPECT_EQ(report.degenerateTrianglesRemoved, 1) << report.summary();
  EXPECT_NEAR(shapes::enclosedVolume(r), 1.0, 1e-9);
}

TEST(SurfaceRepair, TriangleRepeatingAVertexIsRemovedAndItsHoleFilled)
{
  SurfaceInput s = shapes::cube(1.0, {0, 0, 0}, 2);
  s.faces[3][2] = s.faces[3][0];
  RepairReport report;
  const SurfaceInput r = repaired(s, report);
  EXPECT_EQ(report.degenerateTrianglesRemoved, 1) << report.summary();
  EXPECT_EQ(report.holesFilled, 1);
  EXPECT_NEAR(shapes::enclosedVolume(r), 1.0, 1e-9);
}

TEST(SurfaceRepair, DuplicatedTriangleIsRemoved)
{
  SurfaceInput s = shapes::cube(1.0, {0, 0, 0}, 2);
  s.faces.push_back(s.faces[7]);
  std::swap(s.faces.back()[0], s.faces.back()[1]); // the duplicate, reversed
  std::string message;
  EXPECT_EQ(buildError(s, message), InputErrorKind::DuplicateTriangle) << message;
  RepairReport report;
  const SurfaceInput r = repaired(s, report);
  EXPECT_EQ(report.duplicateTrianglesRemoved, 1) << report.summary();
  EXPECT_EQ(r.faces.size(), 48u);
  EXPECT_NEAR(shapes::enclosedVolume(r), 1.0, 1e-9);
}

TEST(SurfaceRepair, FlippedFaceIsReorientedOutward)
{
  const SurfaceInput s = cubeWithFlippedTop();
  std::string message;
  EXPECT_EQ(buildError(s, message), InputErrorKind::InconsistentOrientation) << message;

  RepairReport report;
  const SurfaceInput r = repaired(s, report);
  EXPECT_EQ(report.trianglesReoriented, 8) << report.summary(); // the top's 2 x 2 x 2, not the other 40
  EXPECT_NEAR(shapes::enclosedVolume(r), 1.0, 1e-9);
  EXPECT_EQ(InputComplex::build(r).creases().size(), 12u) << "the tagged sharp edges are carried over";
}

TEST(SurfaceRepair, InwardCubeIsTurnedOutward)
{
  const SurfaceInput s = shapes::box({1, 1, 1}, {0, 0, 0}, 2, true);
  RepairReport report;
  const SurfaceInput r = repaired(s, report);
  EXPECT_EQ(report.trianglesReoriented, 48) << report.summary();
  EXPECT_NEAR(shapes::enclosedVolume(r), 1.0, 1e-9);
  EXPECT_TRUE(InputComplex::build(r).warnings().empty());
}

TEST(SurfaceRepair, CavityKeepsItsInwardOrientation)
{
  SurfaceInput s = shapes::cube(2.0);
  shapes::append(s, shapes::box({1, 1, 1}, {0, 0, 0}, 2, true));
  SurfaceInput copy = s;
  const RepairReport report = repairSurface(copy, {});
  EXPECT_FALSE(report.changed()) << report.summary();
  EXPECT_EQ(InputComplex::build(copy).subdomainCount(), 1);
}

TEST(SurfaceRepair, CavityWithAFlippedFaceStaysACavity)
{
  // The cavity's top triangles come first and face the wrong way: orienting the sheet
  // from them alone would turn the whole cavity into a sub-domain.
  SurfaceInput inner = shapes::box({1, 1, 1}, {0, 0, 0}, 2, true);
  std::stable_partition(inner.faces.begin(), inner.faces.end(), [&](const std::vector<int>& f) {
    return std::all_of(f.begin(), f.end(), [&](int v) { return inner.points[v][2] == 0.5; });
  });
  for (int i = 0; i < 8; ++i)
    std::swap(inner.faces[i][1], inner.faces[i][2]);
  SurfaceInput s = shapes::cube(2.0);
  shapes::append(s, inner);
  RepairReport report;
  const SurfaceInput r = repaired(s, report);
  EXPECT_EQ(report.trianglesReoriented, 8) << report.summary();
  const InputComplex complex = InputComplex::build(r);
  EXPECT_EQ(complex.subdomainCount(), 1);
  EXPECT_NEAR(shapes::enclosedVolume(r), 8.0 - 1.0, 1e-9);
}

TEST(SurfaceRepair, HoleLargerThanTheBoundIsRefused)
{
  SurfaceInput s = shapes::cube(1.0, {0, 0, 0}, 2);
  // Remove the whole z = -0.5 face (8 triangles): a hole of 8 edges.
  s.faces.erase(std::remove_if(s.faces.begin(), s.faces.end(),
                               [&](const std::vector<int>& f) {
                                 return std::all_of(f.begin(), f.end(), [&](int v) { return s.points[v][2] == -0.5; });
                               }),
                s.faces.end());
  RepairOptions options;
  options.maxHoleEdges = 7;
  SurfaceInput copy = s;
  try
  {
    repairSurface(copy, options);
    FAIL() << "expected an InputError";
  }
  catch (const InputError& e)
  {
    EXPECT_EQ(e.kind(), InputErrorKind::OpenBoundary);
    EXPECT_NE(std::string(e.what()).find("has 8 boundary edges, more than the 7 that Max Hole Edges"), std::string::npos)
      << e.what();
  }
  options.maxHoleEdges = 8;
  RepairReport report;
  const SurfaceInput r = repaired(s, report, options);
  EXPECT_EQ(report.holesFilled, 1);
  EXPECT_NEAR(shapes::enclosedVolume(r), 1.0, 1e-9);
}

TEST(SurfaceRepair, OpenSheetIsNotClosed)
{
  SurfaceInput s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.faces = {{0, 1, 2}, {0, 2, 3}};
  SurfaceInput copy = s;
  EXPECT_THROW(repairSurface(copy, {}), InputError);
}

TEST(SurfaceRepair, ValidSurfaceIsLeftExactlyAsItWas)
{
  for (const SurfaceInput& s : {shapes::sphere(1.0, {0, 0, 0}, 2), shapes::cube(1.0, {0, 0, 0}, 2), shapes::cylinder()})
  {
    SurfaceInput copy = s;
    const RepairReport report = repairSurface(copy, {});
    EXPECT_TRUE(report.ran);
    EXPECT_FALSE(report.changed()) << report.summary();
    EXPECT_EQ(copy.points, s.points);
    EXPECT_EQ(copy.faces, s.faces);
    EXPECT_EQ(copy.sharpEdges, s.sharpEdges);
  }
}

TEST(SurfaceRepair, UnreadableInputIsLeftToTheChecks)
{
  SurfaceInput s = shapes::cube();
  s.faces[0][1] = 1000;
  SurfaceInput copy = s;
  const RepairReport report = repairSurface(copy, {});
  EXPECT_FALSE(report.ran);
  EXPECT_EQ(copy.faces, s.faces);
  std::string message;
  EXPECT_EQ(buildError(copy, message), InputErrorKind::IndexOutOfRange);
  EXPECT_FALSE(isRepairable(InputErrorKind::IndexOutOfRange));
}

TEST(SurfaceRepair, SummaryListsTheCounts)
{
  RepairReport report;
  repaired(cubeWithDuplicatesAndAMissingTriangle(), report);
  const std::string summary = report.summary();
  EXPECT_NE(summary.find("vertices merged 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("holes filled 1"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("reoriented"), std::string::npos) << summary;
}

// Near-degenerate inputs (issue 12, part 4): meshing ends, with a mesh or a clear error,
// within seconds, repaired or not.
namespace {

/// A prism: the polygon `profile` in the xz-plane (counter-clockwise, triangulated by
/// `caps`) extruded from y = 0 to y = 1; outward, no tagged sharp edges.
SurfaceInput prism(const std::vector<std::array<double, 2>>& profile, const std::vector<std::array<int, 3>>& caps)
{
  SurfaceInput s;
  const int n = static_cast<int>(profile.size());
  for (double y : {0.0, 1.0})
    for (const auto& p : profile)
      s.points.push_back({p[0], y, p[1]});
  for (const auto& t : caps)
  {
    s.faces.push_back({t[0], t[1], t[2]});
    s.faces.push_back({n + t[0], n + t[2], n + t[1]});
  }
  for (int i = 0; i < n; ++i)
  {
    const int j = (i + 1) % n;
    s.faces.push_back({j, i, n + i});
    s.faces.push_back({j, n + i, n + j});
  }
  if (shapes::enclosedVolume(s) < 0)
    for (auto& f : s.faces)
      std::swap(f[1], f[2]);
  return s;
}

/// A step of height `rise`: the corner vertices of the step nearly coincide.
SurfaceInput nearlyCoincidentStep(double rise)
{
  return prism({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 1 + rise}, {0, 1 + rise}},
               {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}});
}

/// A wedge whose edge at the origin has a dihedral angle of atan(slope).
SurfaceInput flatWedge(double slope) { return prism({{0, 0}, {1, 0}, {1, slope}}, {{0, 1, 2}}); }

struct Outcome
{
  double seconds = 0;
  std::string error;
  TetMesh mesh;
};

Outcome meshWithin(SurfaceInput s, bool repair)
{
  Outcome out;
  const auto start = std::chrono::steady_clock::now();
  try
  {
    if (repair)
      repairSurface(s, {});
    s.sharpEdges = detectSharpEdges(s.points, s.faces, 60);
    MeshOptions options;
    options.maxVertices = 20000; // a small-input bound, as a user would set one
    options.optimizer = Optimizer::None;
    options.perturbSlivers = false;
    out.mesh = generateMesh(InputComplex::build(s), Criteria{}, options);
  }
  catch (const std::exception& e)
  {
    out.error = e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

} // namespace

TEST(NearDegenerate, StepWithNearlyCoincidentVerticesIsRefusedOrRepairedQuickly)
{
  // As given: its corners 1e-7 apart are refused before meshing (refinement would chase
  // them for minutes, then crash on a non-finite point: see the report of issue 12).
  const Outcome given = meshWithin(nearlyCoincidentStep(1e-7), false);
  EXPECT_LT(given.seconds, 5.0);
  EXPECT_NE(given.error.find("nearly coincident feature vertices: vertices "), std::string::npos) << given.error;
  EXPECT_TRUE(isRepairable(InputErrorKind::NearlyCoincidentFeatures));
  // Repaired: the step's corners merge, and the rest meshes.
  const Outcome repaired = meshWithin(nearlyCoincidentStep(1e-7), true);
  EXPECT_LT(repaired.seconds, 30.0);
  EXPECT_EQ(repaired.error, "");
  EXPECT_FALSE(repaired.mesh.tets.empty());
  expectValidMesh(repaired.mesh);
  EXPECT_NEAR(meshVolume(repaired.mesh), 2.0, 0.01 * 2.0);
}

TEST(NearDegenerate, FlatWedgeIsRefusedQuickly)
{
  for (bool repair : {false, true})
  {
    SCOPED_TRACE(repair ? "repaired" : "as given");
    // A wedge of 1.1 degrees: refinement ran past 160 s at 20000 vertices.
    const Outcome o = meshWithin(flatWedge(0.02), repair);
    EXPECT_LT(o.seconds, 5.0);
    EXPECT_NE(o.error.find("folded surface: triangles "), std::string::npos) << o.error;
    EXPECT_NE(o.error.find("at a dihedral angle of 1.14"), std::string::npos) << o.error;
  }
  EXPECT_FALSE(isRepairable(InputErrorKind::FoldedSurface));
}

TEST(SurfaceRepair, CoplanarOverlapsDoNotReachTheAutorefinement)
{
  // The octahedron with its apex flattened into the equator plane, outside the square:
  // its upper triangles overlap in one plane. CGAL 5.5's autorefinement died of SIGSEGV
  // on it (found by fuzzing); the repair now ends, repaired or with the pairs left.
  std::istringstream in(
    "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0.5 4.5 0\n0 0 -1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n"
    "3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n");
  SurfaceInput s = readSurface(in, "off");
  const RepairReport report = repairSurface(s, {});
  EXPECT_TRUE(report.ran);
  std::string message;
  buildError(s, message);
  std::printf("coplanar overlap: %s; then '%s'\n", report.summary().c_str(), message.c_str());
}
