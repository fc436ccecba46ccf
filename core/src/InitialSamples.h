// Initial vertices of paper 2.3: feature vertices, the eight corners of a large box
// around the input, and a minimal sample on every crease and every surface patch.
// Free of CGAL.
#pragma once

#include "MesherVertexKind.h"
#include "isotet/Geometry.h"

#include <vector>

namespace isotet {
class InputComplex;
}

namespace isotet::detail {

struct InitialSample
{
  Vec3 point;
  VertexKind kind;
  int index; ///< feature, crease or patch index; -1 for the far corners
};

/// Corners of the input's box grown by one diagonal on every side: far enough that no
/// Voronoi face of the refinement is unbounded near the domain.
std::vector<InitialSample> farCorners(const InputComplex& complex);

/// Feature vertices, then per crease points evenly spread by arc length (two inside an
/// open crease, four around a closed one), then per patch a few far-apart triangle
/// centroids (farthest-point sampling). Coinciding samples are kept once.
std::vector<InitialSample> complexSamples(const InputComplex& complex, int samplesPerPatch = 4);

/// The first `count` centroids of a farthest-point sampling of one patch's triangles
/// (fewer if it has fewer triangles); the first k of them do not depend on `count`.
std::vector<InitialSample> patchSamples(const InputComplex& complex, int patch, int count);

} // namespace isotet::detail
