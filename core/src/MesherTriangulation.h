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
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <array>

namespace isotet::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

struct VertexInfo
{
  VertexKind kind = VertexKind::Interior;
  int index = -1; ///< feature, crease or patch index; -1 for interior and far vertices
  int id = -1;    ///< insertion order: a deterministic key (handles are memory addresses)
};

/// Restricted state of one facet, stored on both cells that share it.
struct FacetRecord
{
  unsigned epoch = 0;      ///< update round that computed it (0: never)
  bool restricted = false; ///< the dual Voronoi edge meets the surface
  int patch = -1;          ///< patch of the chosen surface point
  Point surfacePoint;      ///< farthest intersection from the facet's circumcenter
};

/// Cached restricted state of a cell. A freshly created cell has valid == false: CGAL
/// creates new cells for every insertion, which is how the update finds what changed.
struct CellInfo
{
  bool valid = false;
  int subdomain = 0;  ///< sub-domain of the circumcenter (dual Voronoi vertex), 0 outside
  Point circumcenter; ///< cached, as the refinement and later the optimizer ask often
  std::array<FacetRecord, 4> facets;
  unsigned regionStamp = 0; ///< independent-set construction: which batch claimed this cell
};

using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<VertexInfo, Kernel>;
using CellBase = CGAL::Triangulation_cell_base_with_info_3<CellInfo, Kernel,
                                                           CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

using VertexHandle = Delaunay::Vertex_handle;
using CellHandle = Delaunay::Cell_handle;
using Facet = Delaunay::Facet;
using Edge = Delaunay::Edge;

inline Point toPoint(const Vec3& v) { return Point(v[0], v[1], v[2]); }
inline Vec3 toVec(const Point& p) { return {p.x(), p.y(), p.z()}; }

/// Vertices on creases or at features: the only ones whose edges can be restricted edges.
inline bool isOnCreaseOrFeature(VertexHandle v)
{
  return v->info().kind == VertexKind::Feature || v->info().kind == VertexKind::Crease;
}

/// The three vertices of facet (c, i), in CGAL's order.
inline std::array<VertexHandle, 3> facetVertices(CellHandle c, int i)
{
  return {c->vertex((i + 1) & 3), c->vertex((i + 2) & 3), c->vertex((i + 3) & 3)};
}

} // namespace isotet::detail
