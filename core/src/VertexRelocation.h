// Moving a vertex of the mesher's Delaunay triangulation to a new point when its star
// does not stay Delaunay (the optimizer's and the perturbation's moves). The result is
// the triangulation CGAL's move_if_no_collision gives (the Delaunay triangulation of the
// moved point set, ties broken by the same symbolic perturbation); the removal of the
// old position is done with flat arrays instead of CGAL's maps and sets, which were
// most of a move's cost (paper 2.5-2.6 make tens of thousands of moves per model).
#pragma once

#include "MesherTriangulation.h"

#include <vector>

namespace isotet::detail {

/// Moves v to p: inserts p, then removes v's old position by triangulating the link of
/// v anew (a small Delaunay triangulation of its vertices, whose cells inside the hole
/// are the new ones); the vertex handle v stays, at p. Appends the cells created to
/// `fresh` and returns true, or returns false with nothing changed when p is already a
/// vertex. Falls back to CGAL's move next to the infinite vertex.
bool relocateVertex(Delaunay& tr, VertexHandle v, const Point& p, std::vector<CellHandle>& fresh);

} // namespace isotet::detail
