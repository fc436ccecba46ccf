// Mesh optimization between refinement batches (paper 2.5, 2.7): one Jacobi pass moves
// every unlocked vertex towards the target of a move rule, Natural ODT (the paper's) or
// Lloyd (for comparison), measured in the dynamic sizing's metric, projected back onto
// the crease or surface it belongs to, through RestrictedDelaunay::moveVertex so that the
// restricted state stays true after every move.
#pragma once

#include "MesherTriangulation.h"
#include "RefinementCriteria.h"
#include "StarWalk.h"
#include "VertexProjection.h"
#include "isotet/Mesher.h"

#include <optional>
#include <vector>

namespace isotet::detail {

class RestrictedDelaunay;

struct OptimizerSettings
{
  Optimizer rule = Optimizer::NaturalODT;
  double lockingMin = 45, lockingMax = 95; ///< degrees: the "excellent" tet interval (2.7)
  bool preserveTopology = false;
  /// Moves shorter than this fraction of the vertex's sizing are not made: they change
  /// no element noticeably and cost a restricted update each.
  double smallestMove = 0.02;
  /// The same between refinement batches, where the next batch changes the mesh again.
  /// Measured over seeds 1-3 on the shared models: 0.05 makes a third fewer moves, in
  /// 22-27% less time, with the same vertex counts (within 0.3%) and worst angles.
  double smallestMoveBetweenBatches = 0.05;
};

struct PassReport
{
  int movable = 0;          ///< vertices with restricted tets that may move (no feature vertices)
  int locked = 0;           ///< of those, locked: excellent (2.7) or settled by an earlier pass
  int moved = 0;            ///< moves kept
  int takenBack = 0;        ///< boundary moves undone: more bad restricted facets around
  double largestMove = 0;   ///< largest move over the vertex's sizing
};

/// The star of a vertex as the move rules see it: its restricted tets, and the facets of
/// those through the vertex that bound the restricted region (boundary triangles).
struct VertexRing
{
  std::vector<CellHandle> star; ///< every incident cell, as incident_cells lists them
  std::vector<CellHandle> tets;
  struct Triangle
  {
    Vec3 p, q;      ///< the two other vertices
    Vec3 inward;    ///< area-weighted normal pointing into its tet
    double sizing;  ///< mean sizing of its three vertices
  };
  std::vector<Triangle> boundary;
  StarWalk walk; ///< scratch of the star's walk (a ring per thread makes it thread-safe)
};

VertexRing restrictedRing(const Delaunay& tr, VertexHandle v);
/// The same into `ring`, whose vectors are cleared first (and keep their capacity).
void restrictedRing(const Delaunay& tr, VertexHandle v, VertexRing& ring);

/// Whether v is a vertex of some mesh tet, without building its ring; cached in
/// VertexInfo::meshTet until a cell around v changes.
bool hasMeshTet(const Delaunay& tr, VertexHandle v);
/// The same, always walking the star (the cache's reference).
bool hasMeshTetUncached(const Delaunay& tr, VertexHandle v);

/// Natural ODT target (paper 2.5): (sum w_T c_T - B/2) / sum w_T, with w_T = |T| / h_T^3
/// and B = 1/6 sum_(i,p,q) N_ipq (|x_i - x_p|^2 + |x_i - x_q|^2) / h^3 over the boundary
/// triangles. `lambda` multiplies B instead of -1/2 (tests use it to show the sign matters).
std::optional<Vec3> naturalOdtTarget(VertexHandle v, const VertexRing& ring, double lambda = -0.5);
/// Lloyd target: centroid of the vertex's Voronoi cell, only for a complete ring of
/// restricted tets (boundary vertices stay fixed).
std::optional<Vec3> lloydTarget(const Delaunay& tr, VertexHandle v, const VertexRing& ring);
/// ODT energy of eq. (1) over the given tets, |T| sum of squared edge lengths / 20 each,
/// with v placed at x and weighted by 1 / h_T^3; +infinity if one is not positive.
double localOdtEnergy(VertexHandle v, const Vec3& x, const std::vector<CellHandle>& tets);

class MeshOptimizer
{
public:
  MeshOptimizer(RestrictedDelaunay& rdt, const OptimizerSettings& settings);

  /// One pass: targets for every unlocked movable vertex from the current positions,
  /// then the moves. Each is shortened by halves, up to three times, while it would
  /// invert a restricted tet of its ring, raise an interior vertex's ODT energy, or
  /// stretch an edge of its ring past the sizing of `criteria` (optimization that
  /// breaks the size criterion only makes refinement insert more vertices).
  PassReport pass(const ResolvedCriteria& criteria, bool betweenBatches = false);
  /// Refinement inserted v: its neighbours may need optimizing again, those whose move
  /// was refused too.
  void unlockAround(VertexHandle v);

private:
  struct Move
  {
    VertexHandle vertex;
    ProjectedPoint to;
    double relative;
  };
  /// The pass moved v: its neighbours may need optimizing again, except those whose
  /// boundary move was refused (measured on the elephant: 85% of such vertices, tried
  /// again after a neighbour moved, were refused again).
  void unlockAfterMove(VertexHandle v);
  bool isExcellent(CellHandle c) const;
  int badFacetsAround(VertexHandle v, const ResolvedCriteria& criteria) const;
  /// Whether a pass may plan its moves on several threads.
  bool plansInParallel(const ResolvedCriteria& criteria) const;
  std::optional<Move> planMove(VertexHandle v, const VertexRing& ring, const ResolvedCriteria& criteria,
                               double smallestMove) const;

  RestrictedDelaunay& Rdt;
  OptimizerSettings Settings;
  VertexProjection Projection;
};

} // namespace isotet::detail
