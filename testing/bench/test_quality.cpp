// The benchmarks' quality routine and mesh readers on tets whose figures are known.
#include "MeshFiles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace isotet;
using namespace isotet::bench;

namespace {

PlainMesh oneTet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return PlainMesh{{a, b, c, d}, {{0, 1, 2, 3}}};
}

PlainMesh regularTet()
{
  return oneTet({1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1});
}

const double Degree = 180.0 / std::acos(-1.0);

} // namespace

TEST(QualityRoutine, RegularTetHasSeventyPointFiveThreeDegrees)
{
  const QualityFigures q = measureQuality(regularTet(), {}, 1.0, std::sqrt(8.0));
  const double expected = std::acos(1.0 / 3.0) * Degree; // 70.5288
  EXPECT_NEAR(q.minDihedral, expected, 1e-9);
  EXPECT_NEAR(q.maxDihedral, expected, 1e-9);
  EXPECT_NEAR(expected, 70.53, 0.005);
  EXPECT_EQ(q.vertices, 4);
  EXPECT_EQ(q.tets, 1);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_EQ(q.boundaryTriangles, 4);
  EXPECT_EQ(q.under15, 0);
  EXPECT_NEAR(q.maxEdgeOverL, 1.0, 1e-12); // every edge is sqrt(8)
}

TEST(QualityRoutine, RightAngledCornerTet)
{
  // The corner of a cube: three dihedral angles of 90 degrees at the corner's edges, and
  // atan(sqrt 2) = 54.74 degrees at the three edges of the slanted face.
  const QualityFigures q = measureQuality(oneTet({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), {}, 1.0, 1.0);
  EXPECT_NEAR(q.maxDihedral, 90.0, 1e-9);
  EXPECT_NEAR(q.minDihedral, std::atan(std::sqrt(2.0)) * Degree, 1e-9);
  EXPECT_NEAR(q.minDihedral, 54.7, 0.05);
}

TEST(QualityRoutine, ASliverIsCountedUnderFiveDegrees)
{
  // Four nearly coplanar points, a square's corners lifted alternately by +-h: dihedral
  // angles near 0 and 180 degrees, while every edge is fine.
  const double h = 0.01;
  const QualityFigures q = measureQuality(oneTet({0, 0, h}, {1, 0, -h}, {1, 1, h}, {0, 1, -h}), {}, 1.0, 1.0);
  EXPECT_LT(q.minDihedral, 5.0);
  EXPECT_GT(q.maxDihedral, 175.0);
  EXPECT_EQ(q.under5, 1);
  EXPECT_EQ(q.under10, 1);
  EXPECT_EQ(q.under15, 1);
  EXPECT_EQ(q.inverted, 0);
}

TEST(QualityRoutine, AnInvertedTetIsReported)
{
  // Two tets glued on a face, one of them with its last two vertices swapped: whatever
  // orientation the file uses, one of the three disagrees.
  PlainMesh m = regularTet();
  m.points.push_back({1.5, 1.5, -1.5}); // beyond the face (1, 2, 0)... any point off it
  m.tets.push_back({0, 1, 2, 4});
  m.tets.push_back({0, 2, 3, 4});
  const auto volume = [&](const std::array<int, 4>& t) {
    return signedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
  };
  // Make the first two agree and the third disagree.
  if ((volume(m.tets[0]) > 0) != (volume(m.tets[1]) > 0))
    std::swap(m.tets[1][2], m.tets[1][3]);
  if ((volume(m.tets[0]) > 0) == (volume(m.tets[2]) > 0))
    std::swap(m.tets[2][2], m.tets[2][3]);
  EXPECT_EQ(measureQuality(m, {}, 1.0, 1.0).inverted, 1);
  // A flat tet counts too.
  PlainMesh flat = oneTet({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0});
  EXPECT_EQ(measureQuality(flat, {}, 1.0, 1.0).inverted, 1);
  // Consistently oriented, either way: nothing inverted.
  PlainMesh mirrored = regularTet();
  std::swap(mirrored.tets[0][0], mirrored.tets[0][1]);
  EXPECT_EQ(measureQuality(mirrored, {}, 1.0, 1.0).inverted, 0);
}

TEST(QualityRoutine, HausdorffAgainstTheInput)
{
  // The mesh's boundary is the tet itself; an input face moved 0.5 away is measured.
  const PlainMesh m = oneTet({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  std::vector<Vec3> points = m.points;
  const std::vector<std::array<int, 3>> faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_NEAR(measureQuality(m, cgalTriangles(points, faces), 1.0, 1.0).hausdorff, 0.0, 1e-12);
  for (auto& p : points)
    p[2] -= 0.5;
  EXPECT_NEAR(measureQuality(m, cgalTriangles(points, faces), 2.0, 1.0).hausdorff, 0.25, 1e-12);
}

TEST(MeshFiles, MeditRoundTripAndTetgen)
{
  const std::string dir = ::testing::TempDir();
  const PlainMesh m = regularTet();
  writeMedit(m, dir + "/tet.mesh");
  const PlainMesh back = readMedit(dir + "/tet.mesh");
  ASSERT_EQ(back.tets.size(), 1u);
  EXPECT_EQ(back.tets[0], m.tets[0]);
  EXPECT_EQ(back.points[2], m.points[2]);
  {
    std::ofstream node(dir + "/tet.node"), ele(dir + "/tet.ele");
    node << "# TetGen, numbered from 1\n4 3 0 1\n1 1 1 1 0\n2 1 -1 -1 0\n3 -1 1 -1 0\n4 -1 -1 1 0\n";
    ele << "1 4 0\n1 1 2 3 4\n";
  }
  const PlainMesh tg = readTetgen(dir + "/tet");
  ASSERT_EQ(tg.tets.size(), 1u);
  EXPECT_EQ(tg.tets[0], (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_NEAR(measureQuality(tg, {}, 1.0, 1.0).minDihedral, std::acos(1.0 / 3.0) * Degree, 1e-9);
  {
    std::ofstream ele(dir + "/bad.ele"), node(dir + "/bad.node");
    node << "1 3 0 0\n1 0 0 0\n";
    ele << "1 4 0\n1 1 2 3 4\n";
  }
  EXPECT_THROW(readTetgen(dir + "/bad"), std::runtime_error);
}
