// The refinement's central data structure: a CGAL 3D Delaunay triangulation whose
// vertices know where they lie on the input complex and whose cells cache their
// restricted state (paper 2.4, 2.7). Internal to the core; only the mesher's
// translation units include it (it pulls in CGAL).
#pragma once

#include "MesherVertexKind.h"
#include "isotet/Geometry.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_3.h>

#include <algorithm>
#include <array>
#include <cstddef>

namespace isotet::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

struct VertexInfo
{
  VertexKind kind = VertexKind::Interior;
  int index = -1; ///< feature, crease or patch index; -1 for interior and far vertices
  int id = -1;    ///< insertion order: a deterministic key (handles are memory addresses)
  double creaseDistance = -1; ///< distance to the nearest crease; < 0 until first needed
  double surfaceDistance = -1; ///< distance to the surface; < 0 until first needed
  int restrictedEdges = 0;    ///< incident restricted edges: lets most edge look-ups be skipped
  /// At least the distance to the circumcenter of every incident cell (infinite next to
  /// an infinite cell): lets the update rule out crease edges without circulating them.
  double starRadius = 0;
  double sizing = 0;          ///< dynamic K-Lipschitz sizing (paper 2.5); 0 until SizingField::update
  bool locked = false;        ///< not optimized until a neighbour is inserted or moved: its restricted
                              ///< tets are all excellent (paper 2.7), or its last planned move was nil
  bool moveRefused = false;   ///< its last boundary move was taken back: locked until a neighbour is
                              ///< inserted (a neighbour's move seldom changes what refused it)
  /// Whether some incident cell is a mesh tet (hasMeshTet): 1 or 0, or -1 when not known.
  /// Reset when a cell around the vertex gets its sub-domain (every new cell does, in
  /// recomputeFacetsAndEdges) or is restored by an undone trial.
  signed char meshTet = -1;
};

/// Update rounds are counted in the 31 bits a facet record keeps of them.
constexpr unsigned EpochMask = 0x7fffffffu;

/// Restricted state of one facet, stored on both cells that share it. The surface point
/// of a restricted facet lives in RestrictedDelaunay's table (surfacePoint): only a few
/// percent of the facets are restricted, and a point in each record made every cell 96
/// bytes larger (the cells are most of the mesher's memory). The flag shares a word
/// with the round.
struct FacetRecord
{
  FacetRecord()
    : epoch(0)
    , restricted(false)
  {
  }
  unsigned epoch : 31;     ///< update round that computed it (0: never), within EpochMask
  unsigned restricted : 1; ///< the dual Voronoi edge meets the surface
  int surface = -1;        ///< when restricted: its entry in RestrictedDelaunay's surface points
};
static_assert(sizeof(FacetRecord) == 8, "a facet record packs into 8 bytes");

/// sphereSlackExp of a cell whose cached sphere answers nothing (infinite, flat, or not
/// computed): its conflict tests go to the exact predicate.
constexpr signed char NoSphereCertificate = 127;

/// Cached restricted state of a cell. A freshly created cell has valid == false: CGAL
/// creates new cells for every insertion, which is how the update finds what changed.
struct CellInfo
{
  // First, next to CGAL's vertex and neighbour handles: the independent set reads the
  // two stamps of every cell it draws or walks, at random places in memory (at the end
  // of the record they were a cache miss of their own, most of its time per draw).
  unsigned regionStamp = 0; ///< independent-set construction: which batch claimed this cell
  unsigned walkStamp = 0;   ///< conflict walks: which walk visited this cell
  bool valid = false;
  /// The circumsphere's certified slack, 2^sphereSlackExp (CachedSphere.h), or
  /// NoSphereCertificate; with sphereRadius2 it fills padding of the record.
  signed char sphereSlackExp = NoSphereCertificate;
  int subdomain = 0;  ///< sub-domain of the circumcenter (dual Voronoi vertex), 0 outside
  Point circumcenter; ///< cached, as the refinement and later the optimizer ask often
  unsigned badnessToken = 0; ///< criteria the cached tet badness is for (0: none); reset on recompute
  float sphereRadius2 = 0;   ///< squared distance of the first vertex to the circumcenter, rounded
  double badness = 0;
  std::array<FacetRecord, 4> facets;
  /// While the crease edges wait (RestrictedDelaunay::deferCreaseEdges): the last move
  /// that made or rewrote this cell, and the cell's place in that move's cells.
  unsigned edgeMove = 0, edgeMoveOrder = 0;
};

/// Vertex and cell bases carrying the infos above and a time stamp. With time stamps,
/// CGAL orders handles by creation rather than by memory address (e.g. which cell of a
/// facet the facet iterator reports), so that a run is reproducible.
template <class Gt, class Vb = CGAL::Triangulation_vertex_base_3<Gt>>
class MesherVertexBase : public Vb
{
public:
  template <class Tds2>
  struct Rebind_TDS
  {
    using Other = MesherVertexBase<Gt, typename Vb::template Rebind_TDS<Tds2>::Other>;
  };
  using Vb::Vb;
  using Has_timestamp = CGAL::Tag_true;
  // With this flag CGAL's adjacent_vertices marks vertices instead of filling a hash
  // set (same order, a fraction of the cost: the optimizer asks for every move).
  using Has_visited_for_vertex_extractor = bool;
  bool visited_for_vertex_extractor = false;
  std::size_t time_stamp() const { return Stamp; }
  void set_time_stamp(const std::size_t& s) { Stamp = s; }
  VertexInfo& info() { return Info; }
  const VertexInfo& info() const { return Info; }

private:
  VertexInfo Info;
  std::size_t Stamp = std::size_t(-1);
};

template <class Gt, class Cb = CGAL::Delaunay_triangulation_cell_base_3<Gt>>
class MesherCellBase : public Cb
{
public:
  template <class Tds2>
  struct Rebind_TDS
  {
    using Other = MesherCellBase<Gt, typename Cb::template Rebind_TDS<Tds2>::Other>;
  };
  using Cb::Cb;
  using Has_timestamp = CGAL::Tag_true;
  std::size_t time_stamp() const { return Stamp; }
  void set_time_stamp(const std::size_t& s) { Stamp = s; }
  CellInfo& info() { return Info; }
  const CellInfo& info() const { return Info; }

private:
  CellInfo Info;
  std::size_t Stamp = std::size_t(-1);
};

using Tds = CGAL::Triangulation_data_structure_3<MesherVertexBase<Kernel>, MesherCellBase<Kernel>>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

using VertexHandle = Delaunay::Vertex_handle;
using CellHandle = Delaunay::Cell_handle;
using Facet = Delaunay::Facet;
using Edge = Delaunay::Edge;

inline Point toPoint(const Vec3& v) { return Point(v[0], v[1], v[2]); }
inline Vec3 toVec(const Point& p) { return {p.x(), p.y(), p.z()}; }

/// The four points of cell c, with vertex `moved` (if one of them) placed at `at`:
/// how the optimizer and the perturbation evaluate a move before making it.
inline std::array<Vec3, 4> cellPointsWith(CellHandle c, VertexHandle moved = VertexHandle(), const Vec3& at = {})
{
  std::array<Vec3, 4> p;
  for (int i = 0; i < 4; ++i)
    p[i] = c->vertex(i) == moved ? at : toVec(c->vertex(i)->point());
  return p;
}

/// The three vertices of facet (c, i), in CGAL's order.
inline std::array<VertexHandle, 3> facetVertices(CellHandle c, int i)
{
  return {c->vertex((i + 1) & 3), c->vertex((i + 2) & 3), c->vertex((i + 3) & 3)};
}

/// The positions 0-3 of a tet's vertices sorted by vertex id: computing on them in that
/// order gives the same bits whatever order a cell lists its vertices in (a move's new
/// cells are judged before the move and after it, and CGAL orders them its own way).
inline std::array<int, 4> orderById(const std::array<VertexHandle, 4>& vertices)
{
  std::array<int, 4> order{0, 1, 2, 3};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return vertices[a]->info().id < vertices[b]->info().id; });
  return order;
}

} // namespace isotet::detail
