// The mesher's CGAL-free components: criteria resolution (paper 2.2), patch / crease
// membership for the topology criterion (2.4), initial samples (2.3), the key sort of
// the restricted update, and the conflict walk's cached circumspheres.
#include "../../core/src/CachedSphere.h"
#include "../../core/src/InitialSamples.h"
#include "../../core/src/KeySort.h"
#include "../../core/src/PscMembership.h"
#include "../../core/src/RefinementCriteria.h"
#include "../../core/src/RobustCircumcenter.h"
#include "TestShapes.h"
#include "isotet/InputComplex.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

using namespace isotet;
using namespace isotet::detail;

TEST(MesherComponents, CriteriaDefaultsScaleWithTheBoundingBox)
{
  const InputComplex cube = InputComplex::build(shapes::cube(2.0, {1, 1, 1}, 2));
  const double diagonal = cube.bounds().diagonal();
  const ResolvedCriteria r = resolveCriteria(Criteria{}, cube);
  EXPECT_NEAR(r.sizeAt({0, 0, 0}), 0.05 * diagonal, 1e-12);
  EXPECT_NEAR(r.approximationAt({0, 0, 0}), 0.002 * diagonal, 1e-12);
  EXPECT_EQ(r.facetShape(), 2);
  EXPECT_EQ(r.tetShape(), 2);
  EXPECT_FALSE(r.diskCondition());
}

TEST(MesherComponents, FieldsOverrideConstantsWhereTheyArePositive)
{
  const InputComplex cube = InputComplex::build(shapes::cube());
  Criteria c;
  c.maxEdgeLength = 0.3;
  c.sizingField = [](const Vec3& p) { return p[0] > 0 ? 0.1 : -1.0; };
  c.approximationError = 0.01;
  c.approximationField = [](const Vec3&) { return std::numeric_limits<double>::quiet_NaN(); };
  c.manifoldBoundary = true;
  const ResolvedCriteria r = resolveCriteria(c, cube);
  EXPECT_EQ(r.sizeAt({1, 0, 0}), 0.1);
  EXPECT_EQ(r.sizeAt({-1, 0, 0}), 0.3); // field <= 0: the constant
  EXPECT_EQ(r.approximationAt({0, 0, 0}), 0.01); // not finite: the constant
  EXPECT_TRUE(r.diskCondition());

  const ResolvedCriteria loose = r.relaxed(2);
  EXPECT_EQ(loose.sizeAt({1, 0, 0}), 0.2);
  EXPECT_EQ(loose.approximationAt({0, 0, 0}), 0.02);
  EXPECT_EQ(loose.facetShape(), 4);
  EXPECT_EQ(loose.tetShape(), 4);
}

TEST(MesherComponents, NonFiniteCriteriaAreRejected)
{
  const InputComplex cube = InputComplex::build(shapes::cube());
  Criteria c;
  c.maxEdgeLength = std::numeric_limits<double>::infinity();
  EXPECT_THROW(resolveCriteria(c, cube), std::runtime_error);
  c.maxEdgeLength = 0.1;
  c.tetShapeBound = std::nan("");
  EXPECT_THROW(resolveCriteria(c, cube), std::runtime_error);
}

TEST(MesherComponents, MembershipFollowsTheComplex)
{
  const InputComplex cube = InputComplex::build(shapes::cube(1.0, {0, 0, 0}, 2));
  ASSERT_EQ(cube.patchCount(), 6);
  ASSERT_EQ(cube.creases().size(), 12u);
  ASSERT_EQ(cube.featureVertices().size(), 8u);
  const PscMembership m(cube);
  for (size_t f = 0; f < 8; ++f)
  {
    EXPECT_EQ(m.patchesOf(VertexKind::Feature, static_cast<int>(f)).size(), 3u);
    EXPECT_EQ(m.creasesOf(VertexKind::Feature, static_cast<int>(f)).size(), 3u);
  }
  for (int c = 0; c < 12; ++c)
  {
    EXPECT_EQ(m.patchesOf(VertexKind::Crease, c).size(), 2u);
    EXPECT_EQ(m.creasesOf(VertexKind::Crease, c), std::vector<int>{c});
  }
  EXPECT_EQ(m.patchesOf(VertexKind::Surface, 4), std::vector<int>{4});
  EXPECT_TRUE(m.patchesOf(VertexKind::Interior, -1).empty());
  EXPECT_TRUE(m.creasesOf(VertexKind::Surface, 4).empty());

  // A crease vertex and a corner at its end share a crease; the two faces beside a
  // crease share it with the crease's vertices, a third face does not.
  const int crease = 0;
  const auto& ends = cube.creases()[crease].vertices;
  const int corner = cube.vertexFeature(ends.front());
  ASSERT_GE(corner, 0);
  EXPECT_TRUE(PscMembership::shareValue({&m.creasesOf(VertexKind::Crease, crease), &m.creasesOf(VertexKind::Feature, corner)}));
  const auto& beside = m.patchesOf(VertexKind::Crease, crease);
  for (int p = 0; p < 6; ++p)
  {
    const auto& surface = m.patchesOf(VertexKind::Surface, p);
    const bool isBeside = std::find(beside.begin(), beside.end(), p) != beside.end();
    EXPECT_EQ(PscMembership::shareValue({&beside, &surface}), isBeside);
  }
  EXPECT_FALSE(PscMembership::shareValue({}));
}

TEST(MesherComponents, InitialSamplesCoverFeaturesCreasesAndPatches)
{
  const InputComplex cube = InputComplex::build(shapes::cube(1.0, {0, 0, 0}, 4));
  const auto samples = complexSamples(cube);
  std::map<VertexKind, int> count;
  std::map<int, int> perPatch;
  for (const auto& s : samples)
  {
    ++count[s.kind];
    if (s.kind == VertexKind::Crease)
    {
      // On the cube's edges: two coordinates at +-0.5.
      int extremes = 0;
      for (double c : s.point)
        extremes += std::abs(std::abs(c) - 0.5) < 1e-12;
      EXPECT_GE(extremes, 2);
    }
    if (s.kind == VertexKind::Surface)
    {
      ++perPatch[s.index];
      double maxAbs = 0;
      for (double c : s.point)
        maxAbs = std::max(maxAbs, std::abs(c));
      EXPECT_NEAR(maxAbs, 0.5, 1e-12); // on the cube's surface
    }
  }
  EXPECT_EQ(count[VertexKind::Feature], 8);
  EXPECT_EQ(count[VertexKind::Crease], 24); // two inside each open crease
  ASSERT_EQ(perPatch.size(), 6u);
  for (const auto& [patch, n] : perPatch)
    EXPECT_EQ(n, 4);

  const InputComplex cylinder = InputComplex::build(shapes::cylinder(0.5, 2.0, 32, 8));
  int rimSamples = 0;
  for (const auto& s : complexSamples(cylinder))
    rimSamples += s.kind == VertexKind::Crease;
  EXPECT_EQ(rimSamples, 8); // four around each closed rim

  // Far corners: a box grown by the diagonal on every side.
  const auto corners = farCorners(cube);
  ASSERT_EQ(corners.size(), 8u);
  std::set<Vec3> distinct;
  for (const auto& c : corners)
  {
    EXPECT_EQ(c.kind, VertexKind::Far);
    distinct.insert(c.point);
    for (double x : c.point)
      EXPECT_NEAR(std::abs(x), 0.5 + cube.bounds().diagonal(), 1e-12);
  }
  EXPECT_EQ(distinct.size(), 8u);
}

TEST(MesherComponents, CircumcenterOfANearlyFlatCellIsEquidistantFromItsVertices)
{
  // A nearly flat cell met on testing/data/star.off at 3% (canonical frame): two of its
  // vertices on one vertical crease, the other two nearly in the plane through it. The
  // floating-point construction lands far from the true center (so this case needs the
  // exact one), which must be as far from all four points.
  using isotet::detail::Point;
  const Point p(-0.10559336458398406, 0.24568210022289957, -0.15771933368468716);
  const Point q(-0.12330978551436579, 0.22499999989485378, -0.15771933368468716);
  const Point r(-0.11022274218524639, 0.24027777773688758, -0.13143277807057263);
  const Point s(-0.12330978551436579, 0.22499999989485381, -0.13687856205551241);
  auto spread = [&](const Point& c) {
    const double d = CGAL::squared_distance(c, p);
    double worst = 0;
    for (const Point* x : {&q, &r, &s})
      worst = std::max(worst, std::abs(CGAL::squared_distance(c, *x) - d) / d);
    return worst;
  };
  EXPECT_GT(spread(CGAL::circumcenter(p, q, r, s)), 1e-6) << "the floating-point construction is off here";
  EXPECT_LT(spread(isotet::detail::robustCircumcenter(p, q, r, s)), 1e-9);
}

TEST(MesherComponents, TheKeySortOrdersAsStdSortDoes)
{
  // The restricted update's edge keys: two vertex ids packed with their sign bits
  // flipped, many repeated (an edge is met from each of its cells), positions rising.
  // Sizes on both sides of the radix threshold, and ids past one 11-bit digit.
  std::mt19937 random(5);
  for (const std::size_t size : {10u, 2047u, 2048u, 30000u})
    for (const int idBits : {6, 20})
    {
      std::uniform_int_distribution<std::uint32_t> id(0, (1u << idBits) - 1);
      std::vector<detail::KeyedPosition> pairs;
      for (std::uint32_t k = 0; k < size; ++k)
      {
        const std::uint32_t a = id(random), b = id(random);
        pairs.push_back({(std::uint64_t(a ^ 0x80000000u) << 32) | (b ^ 0x80000000u), k});
      }
      std::vector<detail::KeyedPosition> expected = pairs, scratch;
      std::sort(expected.begin(), expected.end());
      detail::sortByKeyThenPosition(pairs, scratch);
      EXPECT_TRUE(pairs == expected) << size << " pairs, ids of " << idBits << " bits";
      EXPECT_LT(std::adjacent_find(expected.begin(), expected.end(),
                                   [](const auto& x, const auto& y) { return x.first != y.first; }) -
                  expected.begin(),
                static_cast<long>(size))
        << "no two keys differ: nothing was sorted";
    }
}

TEST(MesherComponents, TheCachedSphereAnswersAsTheExactPredicateWhereverItAnswers)
{
  // Cells of four point sets: random, a lattice jittered by a few ulps (near-cospherical
  // cells), an exact lattice (cospherical cells) and a thin slab (slivers). Queries: the vertices
  // opposite each facet (the conflict walk's hard cases), points on rays from the
  // circumcenter at relative distances down to 1e-15 of the sphere, and random points.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  auto lattice = [&](double jitter) {
    std::vector<Point> points;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j)
        for (int k = 0; k < 7; ++k)
          points.emplace_back(0.3 * i + jitter * unit(random), 0.3 * j + jitter * unit(random),
                              0.3 * k + jitter * unit(random));
    return points;
  };
  std::vector<Point> scattered, slab; // the slab's cells are slivers: their spheres are ill-conditioned
  for (int i = 0; i < 400; ++i)
  {
    scattered.emplace_back(unit(random), unit(random), unit(random));
    slab.emplace_back(unit(random), unit(random), 1e-5 * unit(random));
  }
  long wrong = 0, answered = 0;
  long clear = 0, clearAnswered = 0; // queries 1e-4 of the radius or more off a scattered cell's sphere
  long near = 0, nearUndecided = 0;  // queries within 1e-12 of the radius
  // Last, the random cells again with their centres moved by 1e-6 of the radius: the
  // bound holds for any centre, and this is where its first term does the work.
  int set = 0;
  for (const std::vector<Point>& points : {scattered, lattice(1e-13), lattice(0), slab, scattered})
  {
    const double offCentre = ++set == 5 ? 1e-6 : 0;
    Delaunay tr(points.begin(), points.end());
    for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    {
      CellInfo& info = c->info();
      info.valid = true;
      const Point center = robustCircumcenter(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                                              c->vertex(3)->point());
      const double off = offCentre * std::sqrt(CGAL::squared_distance(center, c->vertex(0)->point()));
      info.circumcenter = Point(center.x() + off * unit(random), center.y() + off * unit(random),
                                center.z() + off * unit(random));
      certifySphere(info, c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                    c->vertex(3)->point(), info.circumcenter);
    }
    for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    {
      std::vector<std::pair<Point, double>> queries; // with their relative distance to the sphere (-1: unknown)
      for (int i = 0; i < 4; ++i)
        if (!tr.is_infinite(c->neighbor(i)))
          queries.emplace_back(c->neighbor(i)->vertex(c->neighbor(i)->index(c))->point(), -1);
      const Point center = robustCircumcenter(c->vertex(0)->point(), c->vertex(1)->point(),
                                              c->vertex(2)->point(), c->vertex(3)->point());
      const double radius = std::sqrt(CGAL::squared_distance(center, c->vertex(0)->point()));
      for (const double relative : {1e-15, 1e-12, 1e-9, 1e-7, 1e-6, 1e-5, 1e-4, 1e-2, 0.5})
        for (const double side : {-1.0, 1.0})
        {
          Vec3 direction{unit(random), unit(random), unit(random)};
          direction = (1 / norm(direction)) * direction;
          const double at = radius * (1 + side * relative);
          queries.emplace_back(Point(center.x() + at * direction[0], center.y() + at * direction[1],
                                     center.z() + at * direction[2]),
                               relative);
        }
      for (const auto& [p, relative] : queries)
      {
        const int cached = cachedSideOfSphere(c->info(), p);
        const int exact = tr.side_of_sphere(c, p, true) == CGAL::ON_BOUNDED_SIDE ? -1 : 1;
        if (cached != 0 && (++answered, cached != exact))
          ++wrong;
        if (set == 1 && relative >= 1e-4)
          ++clear, clearAnswered += cached != 0;
        if (set < 5 && relative >= 0 && relative <= 1e-12)
          ++near, nearUndecided += cached == 0;
      }
    }
  }
  EXPECT_EQ(wrong, 0) << "of " << answered << " answers";
  EXPECT_GT(clearAnswered, 0.99 * clear) << "the cache leaves clear cases to the exact predicate";
  EXPECT_EQ(nearUndecided, near) << "the cache answered within rounding of the sphere";
}
