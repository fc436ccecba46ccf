// Reading surface files into the core's input form (OFF, OBJ, PLY, STL via CGAL's IO).
#pragma once

#include "isotet/InputComplex.h"

#include <iosfwd>
#include <string>

namespace isotet {

/// Reads a polygon soup. Throws std::runtime_error naming the file when it is missing,
/// of an unknown format, truncated or unparsable. Polygons are kept as read: validation
/// (triangles only, closed, manifold, ...) is InputComplex::build's job.
SurfaceInput readSurfaceFile(const std::string& path);

/// Reads a polygon soup of the given format ("off", "obj", "ply", "stl") from a stream.
/// `name` only labels error messages. Throws std::runtime_error like readSurfaceFile.
SurfaceInput readSurface(std::istream& in, const std::string& format, const std::string& name = "input");

} // namespace isotet
