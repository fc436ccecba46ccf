// Simple closed surfaces generated in code, for fast tests of the core and the filter.
#pragma once

#include "isotet/InputComplex.h"

namespace isotet::shapes {

/// Axis-aligned cube of edge `size` centred at `center`, each face an n x n grid of
/// quads split in two; the 12 cube edges are tagged sharp. Outward oriented.
SurfaceInput cube(double size = 1.0, const Vec3& center = {0, 0, 0}, int n = 2);

/// Axis-aligned box with the given edge lengths, otherwise like cube(); `inward` flips
/// it (an inner sheet that bounds a cavity).
SurfaceInput box(const Vec3& size, const Vec3& center = {0, 0, 0}, int n = 2, bool inward = false);

/// Icosphere (subdivided icosahedron), outward unless `inward`. No sharp edges.
SurfaceInput sphere(double radius = 1.0, const Vec3& center = {0, 0, 0}, int subdivisions = 3,
                    bool inward = false);

/// Closed cylinder along z with fan-triangulated caps; the two rim circles are sharp.
SurfaceInput cylinder(double radius = 0.5, double height = 2.0, int segments = 32, int rings = 8);

/// Outer sphere of radius 1 with an inward-facing inner sphere of radius `innerRadius`:
/// a hollow ball whose inner sheet bounds a cavity.
/// Torus around the z axis (tube radius r about a circle of radius R), smooth: no
/// sharp edges. Its four farthest-apart samples lie around the hole.
SurfaceInput torus(double R = 1.0, double r = 0.3, int segments = 96, int tubeSegments = 32);
/// Prism of height h over the triangle (0,0), (2,0), (2 cos a, 2 sin a), with its
/// 3 x 2 + 3 sharp edges: an apex angle of a degrees, and a slanted side whose sampled
/// points are coplanar only up to rounding. Each side is split in `n` along the triangle
/// and `levels` up the height.
SurfaceInput wedgePrism(double apexDegrees = 35, double h = 0.8, int n = 6, int levels = 5);
SurfaceInput nestedSpheres(double innerRadius = 0.5, bool innerBoundsCavity = true);

/// Appends b to a, shifting b's indices.
void append(SurfaceInput& a, const SurfaceInput& b);

/// Exact volume enclosed by an outward oriented closed triangle surface.
double enclosedVolume(const SurfaceInput& s);

} // namespace isotet::shapes
