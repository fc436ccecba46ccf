// Sliver perturbation (paper 2.6): a known sliver removed on an internal mesh, and the
// whole pipeline's output on generated shapes, measured against the input.
#include "../../core/src/SliverPerturber.h"
#include "InternalMeshHarness.h"
#include "MesherTestChecks.h"
#include "TestShapes.h"
#include "isotet/Mesher.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace isotet;
using namespace isotet::detail;
using namespace isotet::testing;

TEST(SliverPerturbation, RemovesAKnownSliverInsideACube)
{
  // Criteria every element of the coarse sample meets, so only slivers matter.
  Criteria loose;
  loose.maxEdgeLength = 10;
  loose.approximationError = 10;
  loose.facetShapeBound = 0;
  loose.tetShapeBound = 0;
  InternalMesh m(shapes::cube(2.0, {0, 0, 0}, 2), 0, 100.0, 1, loose);
  // Four nearly cocircular points: a square with its corners alternately up and down.
  const double a = 0.3, e = 0.004;
  std::vector<SteinerInsertion> sliver{{Point(a, 0, e), VertexKind::Interior, -1},
                                       {Point(-a, 0, e), VertexKind::Interior, -1},
                                       {Point(0, a, -e), VertexKind::Interior, -1},
                                       {Point(0, -a, -e), VertexKind::Interior, -1}};
  insertBatch(m.tr, sliver, m.nextId);
  m.rdt.update();
  SizingField(1.0).update(m.tr, m.criteria);
  std::array<VertexHandle, 4> v;
  int k = 0;
  for (auto it = m.tr.finite_vertices_begin(); it != m.tr.finite_vertices_end(); ++it)
    if (it->info().id >= m.nextId - 4)
      v[k++] = it;
  ASSERT_EQ(k, 4);
  auto sliverCell = [&](CellHandle& c) {
    int i0, i1, i2, i3;
    return m.tr.is_cell(v[0], v[1], v[2], v[3], c, i0, i1, i2, i3);
  };
  CellHandle c;
  ASSERT_TRUE(sliverCell(c)) << "the four points are not a Delaunay tet";
  ASSERT_TRUE(isMeshTet(c));
  ASSERT_LT(minDihedral(c), 5);

  PerturbationSettings settings;
  settings.sliverBound = 15;
  SliverPerturber perturber(m.rdt, m.criteria, settings);
  const PerturbationReport report = perturber.run(nullptr);
  EXPECT_GE(report.found, 1);
  EXPECT_GT(report.moves, 0);
  EXPECT_FALSE(sliverCell(c) && isMeshTet(c) && minDihedral(c) < settings.sliverBound) << "the sliver survived";
  EXPECT_EQ(compareWithFreshComputation(m).total(), 0);
  EXPECT_EQ(report.left, static_cast<int>(findSlivers(m.tr, settings.sliverBound).size()));
}

namespace {

struct Shape
{
  const char* name;
  SurfaceInput input;
};

} // namespace

TEST(SliverPerturbation, ShapesEndWithNoTetUnderTheBoundAndEveryCriterionMet)
{
  const Shape shapesToMesh[] = {
    {"sphere", shapes::sphere(1.0, {0, 0, 0}, 3)},
    {"cube", shapes::cube(1.0, {0, 0, 0}, 3)},
    {"cylinder", shapes::cylinder(0.5, 2.0, 32, 8)},
    {"nested spheres", shapes::nestedSpheres(0.5, true)},
  };
  for (const Shape& s : shapesToMesh)
  {
    SCOPED_TRACE(s.name);
    const InputComplex complex = InputComplex::build(s.input);
    const double diagonal = complex.bounds().diagonal();
    Criteria criteria;
    const MeshOptions options; // the defaults: NODT, then perturbation
    const TetMesh m = generateMesh(complex, criteria, options);
    const SurfaceOracle oracle(complex);
    const double hausdorff = hausdorffDistance(m, complex, oracle);
    std::printf("%s: %zu vertices, %zu tets, worst dihedral %.2f, slivers %d found %d left, Hausdorff %.2f eps\n",
                s.name, m.points.size(), m.tets.size(), worstMinDihedral(m), m.stats.slivers, m.stats.sliversLeft,
                hausdorff / (0.002 * diagonal));
    expectValidMesh(m);
    EXPECT_EQ(m.stats.remainingBadElements, 0);
    EXPECT_EQ(m.stats.sliversLeft, 0);
    EXPECT_GE(worstMinDihedral(m), options.sliverBound);
    EXPECT_EQ(m.stats.droppedTets, 0);
    expectCriteriaMet(m, criteria, 0.05 * diagonal);
    EXPECT_EQ(countVerticesOffTheirSupport(m, complex, oracle, 1e-9 * diagonal), 0);
    // The approximation bound eps holds for the distance from each restricted facet's
    // circumcenter to the surface along its dual edge (paper 2.2); the Hausdorff
    // distance, sampled at vertices, edge midpoints and centroids, may exceed it a little
    // (measured 0.97 - 1.06 eps here), never by half.
    EXPECT_LE(hausdorff, 1.5 * 0.002 * diagonal);
    EXPECT_EQ(m.stats.boundaryFacetsNotRestricted, 0);
  }
}

TEST(SliverPerturbation, TheSameSeedGivesTheSameMesh)
{
  const InputComplex complex = InputComplex::build(shapes::cylinder(0.5, 2.0, 32, 8));
  MeshOptions options;
  options.seed = 7;
  const TetMesh a = generateMesh(complex, Criteria{}, options);
  const TetMesh b = generateMesh(complex, Criteria{}, options);
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_GT(a.stats.perturbationMoves, 0) << "the random moves were not exercised";
}
