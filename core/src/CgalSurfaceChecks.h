// Internal: the few input checks that need CGAL's exact predicates or mesh machinery.
// Kept behind plain types so InputComplex.cpp compiles without CGAL.
#pragma once

#include "isotet/Geometry.h"

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace isotet::detail {

/// Exact test: are the three points collinear (zero-area triangle)?
bool collinear(const Vec3& a, const Vec3& b, const Vec3& c);

/// The first pair of triangles that intersect other than along their shared vertices or
/// edge, or nothing. The triangles must form a manifold, consistently oriented surface.
std::optional<std::pair<int, int>> findSelfIntersection(const std::vector<Vec3>& points,
                                                        const std::vector<std::array<int, 3>>& triangles);

/// Decides, for each closed component, which other components' first vertex it encloses.
/// Returns encloses[a][b] == true when component a strictly encloses component b.
std::vector<std::vector<bool>> componentEnclosure(const std::vector<Vec3>& points,
                                                  const std::vector<std::array<int, 3>>& triangles,
                                                  const std::vector<std::vector<int>>& componentTriangles);

} // namespace isotet::detail
