// The restricted Delaunay triangulation (paper 2.4): tets whose dual Voronoi vertex lies
// in the domain, facets whose dual Voronoi edge meets the surface, edges whose dual
// Voronoi face meets a crease. Kept up to date incrementally: after a batch only the
// cells CGAL created (and the facets and crease edges they touch) are recomputed.
#pragma once

#include "CreaseDistance.h"
#include "KeySort.h"
#include "MesherTriangulation.h"
#include "WorkerPool.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace isotet {
class SurfaceOracle;
class InputComplex;
}

namespace isotet::detail {

/// A restricted edge: the crease point is the intersection of its dual Voronoi face with
/// a crease farthest from the edge's midpoint.
struct EdgeRecord
{
  VertexHandle a, b;
  Point creasePoint;
  int crease = -1;
};

/// Where a restricted facet's dual Voronoi edge meets the surface: the intersection
/// farthest from the facet's circumcenter (its Steiner point), and that point's patch.
struct FacetSurfacePoint
{
  Point point;
  int patch = -1;
};

using EdgeKey = std::pair<int, int>; ///< sorted vertex ids

inline EdgeKey edgeKey(VertexHandle a, VertexHandle b)
{
  return std::minmax(a->info().id, b->info().id);
}

class RestrictedDelaunay
{
public:
  RestrictedDelaunay(Delaunay& tr, const SurfaceOracle& oracle, const InputComplex& complex);

  /// Recomputes the state of every cell created since the last call, of the facets of
  /// those cells and of the crease edges they contain; forgets edges that disappeared.
  /// The cells are found from the vertices noted since (noteInserted, invalidateStar):
  /// a cell an insertion created is incident to the vertex inserted. When vertices were
  /// inserted without a note (the vertex count says so), all cells are scanned instead.
  void update();
  /// Records a vertex just inserted, so the next update() visits its star only.
  void noteInserted(VertexHandle v)
  {
    Pending.push_back(v);
    ++NotedInsertions;
  }

  /// Moves a vertex (optimization, perturbation) and brings the restricted state of
  /// everything the move touched up to date at once, so nothing cached goes stale:
  /// when the star stays Delaunay the point is set in place and the star recomputed;
  /// otherwise CGAL re-triangulates and the cells it creates are recomputed. The vertex
  /// is retagged with `kind` and `index` and its cached crease distance reset. Refuses
  /// (returns false, nothing changed) when `p` is already a vertex, so no vertex is
  /// ever removed and no record's handle dangles. `touched`, if given, receives the
  /// cells recomputed (all alive on return).
  bool moveVertex(VertexHandle v, const Point& p, VertexKind kind, int index,
                  std::vector<CellHandle>* touched = nullptr);
  /// Every cell a move of v to p destroys or rewrites, in address order.
  /// With `boundary`, also the facets (c, i) bounding the cells in conflict with p, c in
  /// conflict: moving v makes the cell of c with vertex i replaced by v at p for each
  /// one without v (removing v's old position touches only cells through v).
  std::vector<CellHandle> cellsDestroyedByMove(VertexHandle v, const Point& p,
                                               std::vector<Facet>* boundary = nullptr) const;
  /// A move to try: as moveVertex, keeping what it overwrites so that undoTrialMove()
  /// can put the vertex, the cells and their records back as they were, without a
  /// predicate or an oracle query. `region` must be the cells the move destroys
  /// (cellsDestroyedByMove(v, p)), no more and no fewer: the undo rebuilds exactly
  /// those. The next trial, moveVertex or update() may follow only after
  /// undoTrialMove() or keepTrialMove().
  bool trialMove(VertexHandle v, const Point& p, VertexKind kind, int index, const std::vector<CellHandle>& region,
                 std::vector<CellHandle>* touched);
  /// The first half of trialMove: the vertex is moved and `touched` receives the new
  /// cells, whose records are not computed yet. Then undoTrialMove(), or
  /// completeTrialMove(touched) and the rest as after trialMove. Lets a caller judge a
  /// move by its geometry (trialSubdomain) before paying for its oracle queries: the
  /// sliver perturbation does, and the optimizer's boundary moves (taken back when they
  /// add bad facets) go through computeTrialFacetsAround first.
  bool trialRelocate(VertexHandle v, const Point& p, VertexKind kind, int index,
                     const std::vector<CellHandle>& region, std::vector<CellHandle>* touched);
  /// Computes the records of a relocated trial's new cells.
  void completeTrialMove(const std::vector<CellHandle>& touched);
  /// For a relocated trial, the first part of completeTrialMove: the circumcenters of
  /// the new cells and the records of their facets through the moved vertex, all that
  /// a judge of the vertex's restricted facets reads. completeTrialMove then computes
  /// only the rest, so the records end as one recompute leaves them. Until then a facet
  /// through the vertex that is restricted only because its two sides' sub-domains
  /// differ (a grazing dual edge) is not marked yet: a count of restricted facets (or of
  /// bad ones) can only grow when the trial is completed.
  void computeTrialFacetsAround(const std::vector<CellHandle>& touched);
  static constexpr int UnknownSubdomain = -1;
  /// For a new cell of a relocated trial: the sub-domain of its circumcenter, from the
  /// surface-free ball of one of its interior vertices where that decides it (no query),
  /// else from the oracle's inside test.
  int trialSubdomain(CellHandle fresh) const;
  /// The same for a cell that moving `moved` would create, before the move: its
  /// vertices and points (in any order: both compute in the order of the ids), and the cells the move destroys (`region`, as
  /// cellsDestroyedByMove gives them, records intact).
  int subdomainAfterMove(VertexHandle moved, const std::array<VertexHandle, 4>& vertices,
                         const std::array<Point, 4>& points, const std::vector<CellHandle>& region) const;
  /// Leaves the crease edges of the cells that moves make out of their records until
  /// updateDeferredCreaseEdges(), which computes them at once for the cells then alive:
  /// an optimizer pass moves clustered vertices, and a third of the cells its moves make
  /// are gone again by its end. Meanwhile restrictedEdges() and the vertices' counts of
  /// restricted edges are those of before (the pass's plans read them before any move),
  /// and trial moves leave the edges alone. Not for the perturbation, whose trials judge
  /// the edges.
  void deferCreaseEdges();
  /// Brings the crease edges up to date after deferCreaseEdges(): the records are those
  /// the moves would have left one by one.
  void updateDeferredCreaseEdges();
  /// Takes the last trial move back.
  void undoTrialMove();
  /// Keeps the last trial move.
  void keepTrialMove();
  /// Moving v to p keeps its star's cells (each stays positive and locally Delaunay);
  /// the star walked goes to `star` if given.
  bool starStaysDelaunay(VertexHandle v, const Point& p, std::vector<CellHandle>* star = nullptr) const;
  /// Moves so far that set the point in place (the star stayed Delaunay, no new cells).
  long inPlaceMoves() const { return InPlaceMoves; }
  /// update() calls so far that visited the noted stars only, and that scanned every cell.
  long incrementalUpdates() const { return IncrementalUpdates; }
  long scanningUpdates() const { return ScanningUpdates; }
  /// The crease update takes the edges of at most this many cell edges at once (2^18:
  /// 8 MiB with the sort's buffer); more are taken by ranges of their lower vertex id,
  /// with the same outcome. Settable so that a test can split small updates.
  void setMostEdgeOccurrences(size_t n) { MostEdgeOccurrences = std::max<size_t>(n, 1); }
  /// Crease updates so far that took their edges in more than one range.
  long splitEdgeUpdates() const { return SplitEdgeUpdates; }
  /// Times the table of restricted facets' surface points dropped its unused entries.
  long surfacePointCompactions() const { return SurfacePointCompactions; }
  /// Frees the buffers the updates keep between calls (sized by the largest one so far),
  /// for a caller done updating; a later update allocates them again.
  void releaseUpdateBuffers() { Scratch = UpdateBuffers(); }
  /// Marks the cells incident to v for recomputation by the next update() and resets
  /// the vertex's caches; for a caller that changed v's point itself.
  void invalidateStar(VertexHandle v);

  /// Threads for the per-cell, per-facet and per-edge oracle work of an update (<= 0:
  /// all cores). The state computed is the same whatever the count.
  void setThreads(int threads);
  int threads() const { return Pool.threads(); }
  /// The threads of the update's loops, for other read-only loops over the mesh.
  const WorkerPool& pool() const { return Pool; }

  Delaunay& triangulation() { return Tr; }
  const Delaunay& triangulation() const { return Tr; }
  const SurfaceOracle& oracle() const { return Oracle; }

  /// Sub-domain of the cell's circumcenter; 0 for infinite cells. Requires update().
  static int subdomain(CellHandle c) { return c->info().subdomain; }
  static const FacetRecord& facet(CellHandle c, int i) { return c->info().facets[i]; }
  /// The surface point of a restricted facet (its record says restricted).
  const FacetSurfacePoint& surfacePoint(const FacetRecord& r) const { return SurfacePoints[r.surface]; }
  const FacetSurfacePoint& surfacePoint(CellHandle c, int i) const { return surfacePoint(facet(c, i)); }
  static bool isRestrictedTet(CellHandle c) { return c->info().subdomain > 0; }

  /// Each restricted facet once, as (cell, index) with the cell of the lower address
  /// order as CGAL's finite-facet iteration gives it.
  std::vector<Facet> restrictedFacets() const;
  /// Whether restrictedFacets() lists facet (c, i): restricted, and c not after its
  /// neighbour (a scan of the cells in container order lists them as it does).
  static bool listsFacet(CellHandle c, int i) { return c->info().facets[i].restricted && !(c->neighbor(i) < c); }
  const std::map<EdgeKey, EdgeRecord>& restrictedEdges() const { return Edges; }
  const EdgeRecord* restrictedEdge(VertexHandle a, VertexHandle b) const;

  /// Facet-neighbour test used by the output: a facet lies on the mesh boundary when
  /// the sub-domains on its two sides differ.
  bool separatesSubdomains(CellHandle c, int i) const
  {
    return subdomain(c) != subdomain(c->neighbor(i));
  }

  /// Intersection of the edge's dual Voronoi face with the creases farthest from the
  /// edge's midpoint, for any finite edge; false when the face misses every crease.
  bool dualCreaseHit(const Edge& e, EdgeRecord& out) const;
  /// Distance from the vertex to the nearest crease, cached in the vertex; after a
  /// short move, a lower bound of it (see relocate). Only for skipping queries.
  double creaseDistance(VertexHandle v) const;
  /// Distance from an interior vertex to the surface (0 for others), cached like
  /// creaseDistance, and likewise possibly a lower bound.
  double surfaceDistance(VertexHandle v) const;

private:
  /// The invalid cells of the pending vertices' stars, in the order of a scan of all
  /// cells (the container's), so that update() computes exactly what a scan would.
  std::vector<CellHandle> pendingCells() const;
  /// Fills the surface (and crease) distance caches of the cells' vertices.
  void cacheVertexDistances(const std::vector<CellHandle>& fresh, bool creases);
  /// The body of update() for a known list of new or invalidated cells (all alive).
  void recompute(const std::vector<CellHandle>& fresh);
  /// recompute's facet part: every facet of the fresh cells not yet computed in this
  /// epoch (all of them, unless computeTrialFacetsAround did some), then the rest.
  void recomputeFacetsAndEdges(const std::vector<CellHandle>& fresh);
  /// Whether facet i of c is yet to be computed in this epoch; if so it is marked, on
  /// both its cells, so that each facet is computed once.
  bool claimFacet(CellHandle c, int i);
  /// The triangulation side of a move: appends the cells it created (or the star, set
  /// in place) to `fresh`, marked invalid; false (nothing changed) if refused.
  /// `inPlace`, if given, tells whether the point was set in place.
  bool relocate(VertexHandle v, const Point& p, VertexKind kind, int index, std::vector<CellHandle>& fresh,
                bool* inPlace = nullptr);
  struct TrialState;
  /// Puts the cells of a trial back as they were saved: in place, the records; after a
  /// re-triangulation, the cells themselves, rebuilt from their saved vertices and
  /// neighbours in place of the new ones (no predicate, no oracle query).
  void restoreTrialCells(const TrialState& trial);
  void computeCell(CellHandle c);
  /// Marks the vertices of the cells as not knowing whether they touch a mesh tet.
  static void forgetMeshTetFlags(const std::vector<CellHandle>& cells);
  /// A radius around the cell's circumcenter that no surface point is inside (0 if none
  /// known). With `unknown`, from the cached distances only (no query), and *unknown is
  /// set when an interior vertex has none (so that the full bound could be larger).
  double surfaceFreeRadius(CellHandle c, bool* unknown = nullptr) const;
  /// Where the facet's dual (segment, or ray on the hull) meets the surface, if it does.
  /// Reads the mesh only (and fills vertices' distance caches): the update runs it on
  /// every facet at once.
  std::optional<FacetSurfacePoint> dualSurfacePoint(CellHandle c, int i) const;
  /// Writes the facet's record on both its cells, its surface point (if any) into the
  /// table.
  void storeFacet(CellHandle c, int i, const std::optional<FacetSurfacePoint>& hit);
  /// Drops the table's entries no record refers to any more, once they outnumber the
  /// entries kept the last time twice over: moves and insertions rewrite the facets of
  /// the cells they make, and the entries of the facets they destroyed stay behind.
  /// Amortized, as a scan of the cells is made only after as many new entries as the
  /// last one kept. Not during a trial, whose saved records refer to entries.
  void compactSurfacePoints();
  void resolveSubdomains(const std::vector<CellHandle>& fresh);
  void restrictSeparatingFacets(const std::vector<CellHandle>& fresh);
  /// trialSubdomain's rule, with `knownNear(u, radius)` giving the sub-domain of a cell
  /// of u (as it was before the move) whose circumcenter is nearer to u than radius.
  template <class KnownNear>
  int subdomainByFreeBalls(VertexHandle moved, const std::array<VertexHandle, 4>& vertices,
                           const std::array<Point, 4>& points, KnownNear&& knownNear) const;
  /// Raises each vertex's starRadius to the fresh cells' circumradii.
  void raiseStarRadii(const std::vector<CellHandle>& fresh);
  /// The edge's dual face surely misses every crease, by its endpoints' star radii.
  bool creaseOutOfReach(const Edge& e) const;
  /// Whether edge ab is not a restricted edge now (an endpoint has none) and cannot be
  /// one after (creaseOutOfReach's test, from crease distances already known): its
  /// update would change nothing, so it is left out before the dirty edges are sorted.
  bool staysUnrestricted(VertexHandle a, VertexHandle b) const;
  void countIncident(const EdgeRecord& e, int change);
  /// recomputeFacetsAndEdges' edge part: the crease edges of the fresh cells, and those
  /// that went, between their vertices.
  void updateCreaseEdges(const std::vector<CellHandle>& fresh);
  /// What the edge update reads of the fresh cells' vertices, read once (in parallel):
  /// the passes below then read two small arrays in order instead of four vertex records
  /// at random places in memory each (after an optimizer pass, a million cells). It
  /// lives for one update only: after an optimizer pass it is 18 bytes a cell.
  struct FreshCellSummary
  {
    std::vector<std::array<int, 4>> ids; ///< each fresh cell's vertex ids
    /// Its flags (CellFlags in the .cpp): infinite; which edges stay unrestricted; which
    /// vertices are corners (have restricted edges, before any count changes).
    std::vector<std::uint16_t> flags;
  };
  FreshCellSummary summarizeFreshCells(const std::vector<CellHandle>& fresh) const;
  /// Ranges [from, to) of lower vertex ids that split the fresh cells' edges into parts
  /// of at most MostEdgeOccurrences (one range for all, when they are fewer).
  std::vector<std::pair<int, int>> edgeKeyRanges(const FreshCellSummary& summary) const;
  /// updateCreaseEdges for the edges whose lower id is in [from, to), met in `cells` (the
  /// indices in `fresh` of the cells with such edges, in order; null: all of them). With
  /// `collectCorners`, it also collects the corners; otherwise the caller has.
  void updateCreaseEdgesFrom(const std::vector<CellHandle>& fresh, const FreshCellSummary& summary,
                             const std::vector<std::uint32_t>* cells, int from, int to, bool collectCorners);
  /// Stores a restricted edge's record (new or changed).
  void keepEdge(const EdgeKey& key, const EdgeRecord& record);
  std::map<EdgeKey, EdgeRecord>::iterator forget(std::map<EdgeKey, EdgeRecord>::iterator it);

  Delaunay& Tr;
  const SurfaceOracle& Oracle;
  CreaseDistance DistanceToCreases;
  /// The current update round, as facet records keep it (31 bits, never 0 once begun;
  /// after 2^31 - 1 rounds it comes round again, as a 32-bit count did after 2^32).
  unsigned Epoch = 0;
  void beginRound() { Epoch = (Epoch & EpochMask) == EpochMask ? 1 : Epoch + 1; }
  long InPlaceMoves = 0;
  long IncrementalUpdates = 0, ScanningUpdates = 0;
  std::map<EdgeKey, EdgeRecord> Edges;
  /// The surface points of restricted facets (FacetRecord::surface), with entries left
  /// behind by facets that are gone until compactSurfacePoints.
  std::vector<FacetSurfacePoint> SurfacePoints;
  size_t SurfacePointsKept = 0; ///< entries the last compaction kept
  long SurfacePointCompactions = 0;
  size_t MostEdgeOccurrences = size_t(1) << 18;
  long SplitEdgeUpdates = 0;
  /// recomputeFacetsAndEdges' buffers, kept between calls: fresh memory for them every
  /// batch cost a page fault per 4 KiB, 4.6% of refinement's time on fandisk at 2%.
  struct UpdateBuffers
  {
    std::vector<Facet> facets;
    std::vector<std::optional<FacetSurfacePoint>> facetHits; ///< dualSurfacePoint of each facet
    std::vector<KeyedPosition> occurrences, sortBuffer; ///< {packed edge key, fresh cell * 6 + edge}
    std::vector<VertexHandle> corners;
    std::vector<std::pair<EdgeKey, Edge>> dirty;
    std::vector<EdgeRecord> records;
    std::vector<char> restricted;
    std::vector<std::uint32_t> inReach; ///< the dirty edges some crease may reach, by index
  };
  UpdateBuffers Scratch;
  std::vector<VertexHandle> Pending; ///< inserted or invalidated since the last update()
  size_t NotedInsertions = 0;        ///< insertions among them
  size_t KnownVertices = 0;          ///< vertex count at the last update(); 0: never updated
  WorkerPool Pool;                   ///< one thread until setThreads
  bool DeferringEdges = false;
  unsigned EdgeMoves = 0;         ///< moves whose edges were deferred, ever (CellInfo::edgeMove)
  unsigned FirstDeferredMove = 1; ///< the first of them since deferCreaseEdges()
  /// Cells made while deferring, with their time stamps (a slot reused by a later cell
  /// has another): see deferCreaseEdges.
  std::vector<std::pair<CellHandle, std::size_t>> EdgesPending;
  /// A trial move's undo information: the cells it destroys (or, set in place, rewrites)
  /// as they were, with their vertices in order, their neighbours and their records; the
  /// cells it created; and the crease edges its update changed, oldest first (no value:
  /// the edge was not restricted).
  struct SavedCell
  {
    CellHandle cell; ///< its handle before the move (dead after a re-triangulation)
    std::array<VertexHandle, 4> vertices;
    std::array<int, 4> inner;        ///< neighbour i as an index into the saved cells, or -1:
    std::array<CellHandle, 4> outer; ///< then a cell outside the region, which no move touches,
    std::array<int, 4> outerIndex;   ///< and this cell's index in it
    CellInfo info;
  };
  struct TrialState
  {
    VertexHandle vertex;
    Point from;
    VertexKind kind;
    int index;
    double creaseDistance, surfaceDistance, starRadius;
    size_t surfacePoints; ///< entries in SurfacePoints before the trial (all its own come after)
    std::vector<SavedCell> cells; ///< in handle order
    bool inPlace = false;         ///< the point was set in place: the saved handles live on
    std::vector<CellHandle> fresh; ///< the cells the move created (or rewrote)
    std::vector<std::pair<EdgeKey, std::optional<EdgeRecord>>> edges;
    bool facetsAroundComputed = false; ///< computeTrialFacetsAround ran: cells done, epoch open
  };
  std::unique_ptr<TrialState> Trial;
};

} // namespace isotet::detail
