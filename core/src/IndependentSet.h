// Steiner point placement with the encroachment rules of paper 2.4, and the
// independent set of conflict regions of Algorithm 2 that one refinement batch inserts.
#pragma once

#include "BadElements.h"
#include "MesherTriangulation.h"
#include "RestrictedDelaunay.h"

#include <random>
#include <vector>

namespace isotet::detail {

/// One point of a batch, with where it lies on the input complex.
struct SteinerInsertion
{
  Point point;
  VertexKind kind = VertexKind::Interior;
  int index = -1;
};

/// Encroachment (paper 2.4): a tet's Steiner point inside the restricted Delaunay ball
/// of a restricted facet (centred at the facet's surface point, through its vertices)
/// is replaced by that facet's Steiner point; a facet's Steiner point inside the ball of
/// a restricted edge (centred at its crease point, through its endpoints) by the edge's.
/// Such balls are inside the union of the circumballs of the primitive's cells, so only
/// primitives of the cells in conflict with the point need checking.
class SteinerPlacement
{
public:
  explicit SteinerPlacement(const RestrictedDelaunay& rdt)
    : Rdt(rdt)
  {
  }

  /// Applies the encroachment rules to `c` (updating its point, kind and index) and
  /// returns its conflict region: the cells in conflict plus their facet neighbours.
  /// False when the point cannot be inserted (it is already a vertex, or far nearer to
  /// one than its ball's radius), or, as a shortcut for the independent set, when a cell
  /// in conflict with the original point already carries the stamp `claimed` (non-zero).
  bool place(SteinerCandidate& c, std::vector<CellHandle>& region, unsigned claimed = 0) const;

private:
  /// Locates p from `hint`; false when it is already a vertex, else conflictsFrom.
  bool conflicts(const Point& p, CellHandle hint, std::vector<CellHandle>& cells, unsigned claimed = 0) const;
  /// The cells in conflict with p, from `start` (the cell containing p), in the order
  /// CGAL's find_conflicts gives them. With `claimed` non-zero, false as soon as one of
  /// them carries that stamp, before the rest of the region is searched.
  bool conflictsFrom(const Point& p, CellHandle start, std::vector<CellHandle>& cells, unsigned claimed = 0) const;
  const FacetRecord* encroachedFacet(const Point& p, const std::vector<CellHandle>& cells, CellHandle& on,
                                     int& index) const;
  /// A Steiner point on its primitive's dual is the centre of an empty ball through the
  /// primitive's vertices: no vertex is nearer than the ball's radius. A much nearer
  /// vertex means the point is not on the dual (a grazing, numerically doubtful
  /// intersection); inserting it would start a cascade of ever smaller elements.
  bool clearOfVertices(const SteinerCandidate& c, const std::vector<CellHandle>& cells) const;
  const EdgeRecord* encroachedEdge(const Point& p, const std::vector<CellHandle>& cells) const;

  const RestrictedDelaunay& Rdt;
  mutable unsigned Walk = 0;                 ///< stamp of the current conflict walk
  mutable std::vector<CellHandle> WalkStack; ///< reused between walks
};

/// Algorithm 2: bad crease edges then bad facets, worst first, each taken when its
/// conflict region overlaps none already taken; then bad tets by multiple choice among
/// `choices` random non-conflicted candidates until none is left.
class IndependentSetBuilder
{
public:
  IndependentSetBuilder(const RestrictedDelaunay& rdt, std::mt19937& random, int choices = 20)
    : Placement(rdt)
    , Random(random)
    , Choices(choices)
  {
  }

  /// At most `capacity` insertions (the vertex budget left).
  std::vector<SteinerInsertion> build(const BadElements& bad, size_t capacity);

private:
  bool isFree(const std::vector<CellHandle>& region) const;
  void claim(const std::vector<CellHandle>& region, SteinerCandidate& c, std::vector<SteinerInsertion>& out);
  void addSorted(const std::vector<SteinerCandidate>& sorted, size_t capacity, std::vector<SteinerInsertion>& out);
  void addTetsByMultipleChoice(const std::vector<BadTet>& tets, size_t capacity, std::vector<SteinerInsertion>& out);
  /// The order in which the multiple choice draws the tets from `pool` with `engine`.
  static std::vector<BadTet> drawOrder(std::vector<BadTet> pool, std::mt19937& engine);

  SteinerPlacement Placement;
  std::mt19937& Random;
  int Choices;
  unsigned Stamp = 0;
};

/// Inserts the batch (spatially sorted, sequentially) and tags the new vertices.
/// Returns how many were new; `nextId` numbers them.
struct BatchCounts
{
  int crease = 0, surface = 0, interior = 0;
  int total() const { return crease + surface + interior; }
};
BatchCounts insertBatch(Delaunay& tr, const std::vector<SteinerInsertion>& batch, int& nextId,
                        std::vector<VertexHandle>* inserted = nullptr);
/// The same, noting each new vertex in `rdt` so that its next update() visits their
/// stars only; the new vertices, in insertion order, go to `inserted` if given.
BatchCounts insertBatch(RestrictedDelaunay& rdt, const std::vector<SteinerInsertion>& batch, int& nextId,
                        std::vector<VertexHandle>* inserted = nullptr);

} // namespace isotet::detail
