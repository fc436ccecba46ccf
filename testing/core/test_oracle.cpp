// Oracle (paper 2.7) queries against analytic answers.
#include "TestShapes.h"
#include "isotet/InputComplex.h"
#include "isotet/SurfaceOracle.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace isotet;

namespace {
// A subdivided icosahedron of radius 1 lies within this of the unit sphere.
constexpr double kSphereChordError = 0.02;
} // namespace

TEST(Oracle, SegmentThroughSphereHitsTwiceNearRadius)
{
  const InputComplex c = InputComplex::build(shapes::sphere(1, {0, 0, 0}, 4));
  const SurfaceOracle oracle(c);
  const auto hits = oracle.segmentIntersections({-2, 0.1, 0.05}, {2, 0.1, 0.05});
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_LT(hits[0].parameter, hits[1].parameter);
  const double expected = std::sqrt(1 - 0.1 * 0.1 - 0.05 * 0.05);
  EXPECT_NEAR(hits[0].point[0], -expected, kSphereChordError);
  EXPECT_NEAR(hits[1].point[0], expected, kSphereChordError);
  EXPECT_EQ(hits[0].patch, 0);
  EXPECT_TRUE(oracle.segmentIntersectsSurface({0, 0, 0}, {3, 0.2, 0}));
  EXPECT_FALSE(oracle.segmentIntersectsSurface({0, 0, 0}, {0.5, 0.2, 0}));
  EXPECT_TRUE(oracle.segmentIntersections({0, 0, 0}, {0.5, 0.2, 0}).empty());
}

namespace {
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Every triangle of the input a linear query meets, by CGAL's exact test on each one,
/// with a point of the intersection (the same representative point the oracle keeps).
template <class Query>
std::vector<std::pair<int, Vec3>> bruteForceHits(const InputComplex& c, const Query& q)
{
  std::vector<std::pair<int, Vec3>> hits;
  auto pt = [&](int i) { return Epick::Point_3(c.points()[i][0], c.points()[i][1], c.points()[i][2]); };
  for (size_t t = 0; t < c.triangles().size(); ++t)
  {
    const auto& tri = c.triangles()[t];
    const Epick::Triangle_3 triangle(pt(tri[0]), pt(tri[1]), pt(tri[2]));
    const auto crossing = CGAL::intersection(triangle, q);
    if (!crossing)
      continue;
    Epick::Point_3 p;
    if (const auto* point = boost::get<Epick::Point_3>(&*crossing))
      p = *point;
    else if (const auto* segment = boost::get<Epick::Segment_3>(&*crossing))
      p = segment->source();
    hits.push_back({static_cast<int>(t), {p.x(), p.y(), p.z()}});
  }
  return hits;
}

/// The oracle's hits are brute force's: each on a triangle the query meets, and each
/// triangle met represented by a hit at its point (hits at one place are merged).
void expectSameHits(const std::vector<SurfaceHit>& oracle, const std::vector<std::pair<int, Vec3>>& brute,
                    int& hitsSeen)
{
  std::set<int> met;
  for (const auto& [t, p] : brute)
    met.insert(t);
  for (const SurfaceHit& h : oracle)
    EXPECT_TRUE(met.count(h.triangle)) << "a hit on triangle " << h.triangle << ", which the query misses";
  for (const auto& [t, p] : brute)
  {
    bool represented = false;
    for (const SurfaceHit& h : oracle)
      represented = represented || distance(h.point, p) < 1e-9;
    EXPECT_TRUE(represented) << "triangle " << t << " is met at (" << p[0] << ", " << p[1] << ", " << p[2]
                             << ") but no hit is there";
  }
  hitsSeen += static_cast<int>(brute.size());
}
} // namespace

TEST(Oracle, LinearQueriesFindEveryTriangleTheyMeetAndNoOther)
{
  // The box tests of the descent are plain floating point, grown by a margin: they must
  // never drop a box or triangle that the exact test meets. The cube's faces are flat
  // boxes, and many segments here end on a face plane, lie in one or cross an edge.
  const InputComplex c = InputComplex::build(shapes::cube(2, {0, 0, 0}, 3));
  const SurfaceOracle oracle(c);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  std::uniform_int_distribution<int> pick(0, 5);
  auto randomPoint = [&] {
    Vec3 p{coordinate(random), coordinate(random), coordinate(random)};
    const int snap = pick(random); // half the points on a face plane
    if (snap < 3)
      p[snap] = pick(random) < 3 ? 1.0 : -1.0;
    return p;
  };
  int segmentHits = 0, rayHits = 0;
  for (int k = 0; k < 3000; ++k)
  {
    const Vec3 a = randomPoint();
    Vec3 b = randomPoint();
    if (k % 5 == 0) // in the plane of a's face, or along an axis through it
      for (int axis = 0; axis < 3; ++axis)
        if (std::abs(a[axis]) == 1.0)
          b[axis] = a[axis];
    if (distance(a, b) == 0)
      continue;
    const Epick::Point_3 pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]);
    expectSameHits(oracle.segmentIntersections(a, b), bruteForceHits(c, Epick::Segment_3(pa, pb)), segmentHits);
    const Vec3 d = b - a;
    expectSameHits(oracle.rayIntersections(a, d), bruteForceHits(c, Epick::Ray_3(pa, Epick::Vector_3(d[0], d[1], d[2]))),
                   rayHits);
    if (::testing::Test::HasFailure())
      break;
  }
  EXPECT_GT(segmentHits, 1000);
  EXPECT_GT(rayHits, 1000);
}

TEST(Oracle, ShortSegmentsFindEveryTriangleTheyMeetAndNoOther)
{
  // Short segments (a cell's dual segment) are answered from a grid of the triangles,
  // not the tree: the same hits, also for segments that end on, lie in or cross the
  // planes of voxels, faces and edges (coordinates on multiples of 1/12, where the
  // cube's voxels and triangle edges lie), on a curved surface of many triangles, and
  // on a cylinder whose long side triangles are listed in whole columns of voxels.
  const InputComplex cube = InputComplex::build(shapes::cube(2, {0, 0, 0}, 3));
  const InputComplex sphere = InputComplex::build(shapes::sphere(1, {0.2, -0.1, 0.3}, 4));
  const InputComplex cylinder = InputComplex::build(shapes::cylinder(0.9, 2.2, 48, 1));
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-1.2, 1.2), step(-0.25, 0.25);
  std::uniform_int_distribution<int> pick(0, 7), tick(-14, 14);
  int segmentHits = 0;
  for (const InputComplex* c : {&cube, &sphere, &cylinder})
  {
    const SurfaceOracle oracle(*c);
    for (int k = 0; k < 20000 && !::testing::Test::HasFailure(); ++k)
    {
      Vec3 a{coordinate(random), coordinate(random), coordinate(random)};
      for (int axis = 0; axis < 3; ++axis)
        if (pick(random) < 3)
          a[axis] = tick(random) / 12.0;
      Vec3 b = a;
      for (int axis = 0; axis < 3; ++axis)
        if (pick(random) < 6) // else the segment lies in a plane of the lattice
          b[axis] += pick(random) < 2 ? tick(random) / 48.0 : step(random);
      if (distance(a, b) == 0)
        continue;
      const Epick::Point_3 pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]);
      expectSameHits(oracle.segmentIntersections(a, b), bruteForceHits(*c, Epick::Segment_3(pa, pb)), segmentHits);
    }
  }
  EXPECT_GT(segmentHits, 3000);
}

TEST(Oracle, RayFromCentreHitsOnce)
{
  const InputComplex c = InputComplex::build(shapes::sphere(2, {1, 1, 1}, 4));
  const SurfaceOracle oracle(c);
  const Vec3 d{0.3, -0.4, 0.5};
  const auto hits = oracle.rayIntersections({1, 1, 1}, d);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(distance(hits[0].point, {1, 1, 1}), 2.0, 2 * kSphereChordError);
  EXPECT_NEAR(hits[0].parameter * norm(d), distance(hits[0].point, {1, 1, 1}), 1e-9);
}

TEST(Oracle, SegmentThroughSharedEdgeCountsOnce)
{
  // The cube's faces are split along diagonals; aim at the centre of a face's diagonal.
  const InputComplex c = InputComplex::build(shapes::cube(2, {0, 0, 0}, 1));
  const SurfaceOracle oracle(c);
  const auto hits = oracle.segmentIntersections({0, 0, 0}, {0, 0, 5});
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].point[2], 1.0, 1e-12);
}

TEST(Oracle, ClosestPointsOnSurfacePatchAndCrease)
{
  const InputComplex c = InputComplex::build(shapes::cube(2, {0, 0, 0}, 2));
  const SurfaceOracle oracle(c);
  const ClosestPoint s = oracle.closestOnSurface({0.2, 0.3, 3});
  EXPECT_NEAR(s.distance, 2.0, 1e-12);
  EXPECT_NEAR(s.point[2], 1.0, 1e-12);
  EXPECT_EQ(s.feature, c.trianglePatches()[s.primitive]);
  // The same point projected on the patch at z = -1.
  const int bottom = [&] {
    for (size_t f = 0; f < c.triangles().size(); ++f)
      if (c.points()[c.triangles()[f][0]][2] < -0.99 && c.points()[c.triangles()[f][1]][2] < -0.99 &&
          c.points()[c.triangles()[f][2]][2] < -0.99)
        return c.trianglePatches()[f];
    return -1;
  }();
  ASSERT_GE(bottom, 0);
  const ClosestPoint b = oracle.closestOnPatch({0.2, 0.3, 3}, bottom);
  EXPECT_NEAR(b.point[2], -1.0, 1e-12);
  EXPECT_NEAR(b.distance, 4.0, 1e-12);
  EXPECT_EQ(b.feature, bottom);
  // Each crease is one cube edge; the closest point on it is the clamped projection.
  for (size_t k = 0; k < c.creases().size(); ++k)
  {
    const ClosestPoint e = oracle.closestOnCrease({0, 0, 0}, static_cast<int>(k));
    EXPECT_NEAR(e.distance, std::sqrt(2.0), 1e-12);
    EXPECT_EQ(e.feature, static_cast<int>(k));
    EXPECT_GE(e.primitive, 0);
    EXPECT_LT(e.primitive, c.creases()[k].segmentCount());
  }
  EXPECT_THROW(oracle.closestOnCrease({0, 0, 0}, 99), std::out_of_range);
}

TEST(Oracle, VoronoiLikePolygonMeetsCrease)
{
  // A square in the plane x = 0.3 spanning the cube edge y = z = 1.
  const InputComplex c = InputComplex::build(shapes::cube(2, {0, 0, 0}, 2));
  const SurfaceOracle oracle(c);
  const auto hits = oracle.polygonCreaseIntersections({{0.3, 0.5, 0.5}, {0.3, 1.5, 0.5}, {0.3, 1.5, 1.5}, {0.3, 0.5, 1.5}});
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].point[0], 0.3, 1e-12);
  EXPECT_NEAR(hits[0].point[1], 1.0, 1e-12);
  EXPECT_NEAR(hits[0].point[2], 1.0, 1e-12);
  const auto seg = c.creases()[hits[0].crease].segment(hits[0].segment);
  EXPECT_NEAR(c.points()[seg[0]][1], 1.0, 1e-12);
  EXPECT_NEAR(c.points()[seg[1]][2], 1.0, 1e-12);
  EXPECT_TRUE(oracle.polygonCreaseIntersections({{0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}}).empty());
}

TEST(Oracle, InsideTestWithCavityAndSubdomains)
{
  {
    const InputComplex c = InputComplex::build(shapes::nestedSpheres(0.5, true));
    const SurfaceOracle oracle(c);
    EXPECT_EQ(oracle.subdomainAt({0, 0, 0}), 0);     // cavity
    EXPECT_EQ(oracle.subdomainAt({0.75, 0, 0}), 1);  // shell
    EXPECT_EQ(oracle.subdomainAt({0, -0.8, 0}), 1);
    EXPECT_EQ(oracle.subdomainAt({1.5, 0, 0}), 0);   // outside
    EXPECT_FALSE(oracle.isInside({0.1, 0.1, 0.1}));
  }
  {
    const InputComplex c = InputComplex::build(shapes::nestedSpheres(0.5, false));
    const SurfaceOracle oracle(c);
    EXPECT_EQ(oracle.subdomainAt({0, 0, 0}), 2);
    EXPECT_EQ(oracle.subdomainAt({0.75, 0, 0}), 1);
    EXPECT_EQ(oracle.subdomainAt({0, 0, 1.2}), 0);
  }
}

TEST(Oracle, InsideTestIsExactForTinyCubeFarFromOrigin)
{
  // Exact predicates: a micrometre cube a million units from the origin.
  SurfaceInput s = shapes::cube(1e-6, {1e6, -1e6, 3e5}, 2);
  const InputComplex c = InputComplex::build(s);
  const SurfaceOracle oracle(c);
  EXPECT_EQ(oracle.subdomainAt({1e6, -1e6, 3e5}), 1);
  EXPECT_EQ(oracle.subdomainAt({1e6 + 0.49e-6, -1e6, 3e5}), 1);
  EXPECT_EQ(oracle.subdomainAt({1e6 + 0.51e-6, -1e6, 3e5}), 0);
}
