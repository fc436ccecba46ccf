// Sliver removal by explicit perturbation (paper 2.6, after Li 2000 and Tournois 2009):
// each vertex of a sliver, worst sliver first, tries a move along the gradient of the
// sliver's squared circumradius, then of its volume, then random moves; crease and
// surface vertices stay on their crease or surface; a sliver that resists all four is
// attacked from outside, by moving a neighbour into its circumsphere. A move is kept only when the
// region it re-triangulates has fewer slivers (or, as many, a better worst one) and the
// restricted triangulation there stays valid: same restricted facets and crease edges
// in number, and every criterion of 2.2 still met.
#pragma once

#include "MesherTriangulation.h"
#include "RefinementCriteria.h"
#include "RestrictedDelaunay.h"
#include "VertexProjection.h"

#include <random>
#include <set>
#include <vector>

namespace isotet {
class ProgressMonitor;
}

namespace isotet::detail {

struct PerturbationSettings
{
  double sliverBound = 20; ///< degrees
  int maxRounds = 20;
  unsigned seed = 0;
  bool preserveTopology = false;
};

struct PerturbationReport
{
  int found = 0;  ///< slivers before the first round
  int left = 0;   ///< slivers after the last
  int moves = 0;  ///< moves kept
  int rounds = 0;
  double worstBefore = 180, worstAfter = 180; ///< smallest dihedral angle of a mesh tet
};

/// Smallest dihedral angle of a tet, degrees.
double minDihedral(CellHandle c);
/// Mesh tets (restricted, no far corner) with a dihedral angle under the bound.
std::vector<CellHandle> findSlivers(const Delaunay& tr, double bound);

class SliverPerturber
{
public:
  SliverPerturber(RestrictedDelaunay& rdt, const ResolvedCriteria& criteria, const PerturbationSettings& settings);

  /// Rounds over the slivers until none is left, a round keeps no move, the round
  /// limit is reached or the monitor asks to abort.
  PerturbationReport run(ProgressMonitor* monitor);

private:
  /// Slivers and worst angle of the mesh tets among some cells.
  struct Quality
  {
    int slivers = 0;
    double worst = 180;
    void add(double angle, double sliverBound);
    /// Fewer slivers, or as many and a worst angle better by a clear margin (tiny gains
    /// would spend the rounds without removing slivers).
    bool improvesOn(const Quality& before) const;
  };
  /// What must not change under a kept move, over the re-triangulated region.
  struct RestrictedState
  {
    int facetHalves = 0;       ///< restricted facets, counted twice inside the region, once on its border
    int oneSided = 0;          ///< restricted facets with one sub-domain on both sides, same counting
    std::vector<EdgeKey> edges; ///< restricted crease edges between region vertices
  };

  bool perturbVertex(VertexHandle v, CellHandle sliver);
  bool perturbNeighbourInto(CellHandle sliver, std::set<int>& tried);
  bool tryMove(VertexHandle v, const VertexSupport& support, const Vec3& to);
  /// A move that keeps v's star: true when its mesh tets with v at `to` are no better
  /// than they are now.
  bool previewRejects(VertexHandle v, const Vec3& to) const;
  /// After a trial's relocation, before its records: true when the move is no better
  /// than `before` (the test tryMove makes again on the records).
  bool relocatedRejects(const std::vector<CellHandle>& fresh, const Quality& before) const;
  /// Before a trial, from the facets bounding the cells in conflict with `to`: true
  /// when the cells the move surely creates already make relocatedRejects refuse it.
  bool sureCellsReject(VertexHandle v, const Point& to, const std::vector<Facet>& boundary,
                       const std::vector<CellHandle>& region, const Quality& before) const;
  Quality quality(const std::vector<CellHandle>& cells) const;
  RestrictedState restrictedState(const std::vector<CellHandle>& cells) const;
  bool meetsCriteria(const std::vector<CellHandle>& cells) const;

  RestrictedDelaunay& Rdt;
  const ResolvedCriteria& Criteria;
  PerturbationSettings Settings;
  VertexProjection Projection;
  std::mt19937 Random;
};

} // namespace isotet::detail
