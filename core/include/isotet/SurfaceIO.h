// Reading surface files into the core's input form (OFF, OBJ, PLY, STL via CGAL's IO).
#pragma once

#include "isotet/InputComplex.h"

#include <string>

namespace isotet {

/// Reads a polygon soup. Throws std::runtime_error naming the file when it is missing,
/// of an unknown format, truncated or unparsable. Polygons are kept as read: validation
/// (triangles only, closed, manifold, ...) is InputComplex::build's job.
SurfaceInput readSurfaceFile(const std::string& path);

} // namespace isotet
