// Circumcenters that stay finite for nearly flat cells and nearly collinear facets.
// CGAL's Epick constructions divide by a determinant computed in doubles, which can round
// to zero for a cell whose exact orientation is positive (four points of an input's
// slanted planar side, coplanar up to rounding): the result is infinite or NaN, and so is
// everything built on it (dual segments, Voronoi faces, Steiner points). Such cases are
// computed again exactly.
#pragma once

#include "MesherTriangulation.h"

namespace isotet::detail {

/// CGAL's circumcenter, or the exact one rounded to doubles when CGAL's is not finite.
Point robustCircumcenter(const Point& p, const Point& q, const Point& r, const Point& s);
Point robustCircumcenter(const Point& p, const Point& q, const Point& r);

} // namespace isotet::detail
