// relocateVertex against CGAL's move_if_no_collision: the same moves on two copies of a
// triangulation must leave the same cells, report the same new cells and keep the data
// structure valid, also on a grid where nearly every move meets cospherical points.
// StarWalk against CGAL's incident_cells and finite_adjacent_vertices: the same lists in
// the same order (the optimizer's sums over a star must round alike).
#include "../../core/src/StarWalk.h"
#include "../../core/src/VertexRelocation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <vector>

using namespace isotet::detail;

namespace {

using Quad = std::array<int, 4>;

Quad idsOf(CellHandle c)
{
  Quad q;
  for (int i = 0; i < 4; ++i)
    q[i] = c->vertex(i)->info().id; // the infinite vertex has id -1
  std::sort(q.begin(), q.end());
  return q;
}

std::multiset<Quad> cellsOf(const Delaunay& tr)
{
  std::multiset<Quad> cells;
  for (auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c)
    cells.insert(idsOf(c));
  return cells;
}

std::multiset<Quad> idsOf(const std::vector<CellHandle>& cells)
{
  std::multiset<Quad> out;
  for (CellHandle c : cells)
    out.insert(idsOf(c));
  return out;
}

/// Two identical triangulations of `points`, with ids in insertion order.
struct Twins
{
  Delaunay cgal, ours;
  std::vector<VertexHandle> cgalVertices, ourVertices;

  explicit Twins(const std::vector<Point>& points)
  {
    for (const Point& p : points)
    {
      const VertexHandle a = cgal.insert(p), b = ours.insert(p);
      a->info().id = b->info().id = static_cast<int>(cgalVertices.size());
      cgalVertices.push_back(a);
      ourVertices.push_back(b);
    }
  }

  /// Moves vertex k to p in both; expects the same answer, cells and new cells.
  void move(size_t k, const Point& p)
  {
    std::vector<CellHandle> cgalFresh, ourFresh;
    const bool cgalMoved = cgal.move_if_no_collision_and_give_new_cells(cgalVertices[k], p,
                                                                         std::back_inserter(cgalFresh)) ==
                           cgalVertices[k];
    const bool ourMoved = relocateVertex(ours, ourVertices[k], p, ourFresh);
    ASSERT_EQ(cgalMoved, ourMoved) << "vertex " << k;
    if (!cgalMoved)
      cgalFresh.clear();
    ASSERT_EQ(idsOf(cgalFresh), idsOf(ourFresh)) << "vertex " << k;
    ASSERT_EQ(ourVertices[k]->point(), cgalVertices[k]->point());
  }

  void expectSame() const
  {
    EXPECT_TRUE(ours.is_valid(false));
    EXPECT_EQ(ours.number_of_vertices(), cgal.number_of_vertices());
    EXPECT_EQ(cellsOf(ours), cellsOf(cgal));
  }
};

std::vector<Point> farCorners(double r)
{
  std::vector<Point> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back(i & 1 ? r : -r, i & 2 ? r : -r, i & 4 ? r : -r);
  return corners;
}

} // namespace

TEST(VertexRelocation, RandomMovesGiveCgalsTriangulation)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Point> points = farCorners(10);
  for (int i = 0; i < 300; ++i)
    points.emplace_back(unit(random), unit(random), unit(random));
  Twins twins(points);
  std::uniform_int_distribution<size_t> pick(8, points.size() - 1);
  std::normal_distribution<double> step(0, 0.1);
  for (int m = 0; m < 2000; ++m)
  {
    const size_t k = pick(random);
    const Point& x = twins.cgalVertices[k]->point();
    // Mostly short moves (the optimizer's), some across the cloud.
    const double s = m % 10 == 0 ? 10 : 1;
    twins.move(k, Point(x.x() + s * step(random), x.y() + s * step(random), x.z() + s * step(random)));
    if (::testing::Test::HasFatalFailure())
      return;
  }
  twins.expectSame();
}

TEST(VertexRelocation, GridMovesThroughCosphericalPointsGiveCgalsTriangulation)
{
  // Integer points: almost every cell has cospherical neighbours, so the new cells are
  // decided by the symbolic perturbation; moving onto a taken grid point is a collision.
  std::vector<Point> points = farCorners(100);
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      for (int z = 0; z < 6; ++z)
        if ((x + 2 * y + 3 * z) % 4 != 0) // leave free places to move to
          points.emplace_back(x, y, z);
  Twins twins(points);
  std::mt19937 random(11);
  std::uniform_int_distribution<size_t> pick(8, points.size() - 1);
  std::uniform_int_distribution<int> coordinate(0, 10); // half steps: also midpoints
  int collisions = 0;
  for (int m = 0; m < 3000; ++m)
  {
    const size_t k = pick(random);
    const Point p(0.5 * coordinate(random), 0.5 * coordinate(random), 0.5 * coordinate(random));
    twins.move(k, p);
    if (::testing::Test::HasFatalFailure())
      return;
    collisions += twins.cgalVertices[k]->point() != p;
  }
  EXPECT_GT(collisions, 0); // the collision case was met
  twins.expectSame();
}

TEST(VertexRelocation, AHullVertexMovesAsCgalMovesIt)
{
  // No far corners: moves of hull vertices take CGAL's path, the others ours.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Point> points;
  for (int i = 0; i < 60; ++i)
    points.emplace_back(unit(random), unit(random), unit(random));
  Twins twins(points);
  std::uniform_int_distribution<size_t> pick(0, points.size() - 1);
  for (int m = 0; m < 500; ++m)
  {
    twins.move(pick(random), Point(1.2 * unit(random) - 0.1, 1.2 * unit(random) - 0.1, 1.2 * unit(random) - 0.1));
    if (::testing::Test::HasFatalFailure())
      return;
  }
  twins.expectSame();
}

TEST(StarWalk, ListsTheStarAndTheAdjacentVerticesInCgalsOrder)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  Delaunay tr;
  for (int i = 0; i < 3000; ++i)
    tr.insert(Point(unit(random), unit(random), unit(random)))->info().id = i;
  StarWalk walk;
  std::vector<CellHandle> ours, cgal;
  std::vector<VertexHandle> ourAdjacent, cgalAdjacent;
  size_t longest = 0;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
  {
    walk.incidentCells(v, ours);
    cgal.clear();
    tr.incident_cells(v, std::back_inserter(cgal));
    ASSERT_EQ(ours, cgal) << "vertex " << v->info().id;
    walk.adjacentVertices(tr, v, ours, ourAdjacent);
    cgalAdjacent.clear();
    tr.finite_adjacent_vertices(v, std::back_inserter(cgalAdjacent));
    ASSERT_EQ(ourAdjacent, cgalAdjacent) << "vertex " << v->info().id;
    longest = std::max(longest, ours.size());
  }
  EXPECT_GT(longest, 64u); // the visited set grew past its first size (hull vertices have long stars)
}
