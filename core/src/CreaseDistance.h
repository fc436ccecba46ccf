// Distance from a point to the nearest crease segment, over all creases at once (the
// oracle answers per crease). Used to rule out edges whose dual Voronoi face cannot
// reach a crease before asking the oracle for the intersection.
#pragma once

#include "isotet/Geometry.h"

#include <memory>

namespace isotet {
class InputComplex;
}

namespace isotet::detail {

class CreaseDistance
{
public:
  explicit CreaseDistance(const InputComplex& complex);
  ~CreaseDistance();
  CreaseDistance(const CreaseDistance&) = delete;
  CreaseDistance& operator=(const CreaseDistance&) = delete;

  bool hasCreases() const;
  /// Infinity when the complex has no crease.
  double operator()(const Vec3& p) const;

private:
  struct Tree;
  std::unique_ptr<Tree> T;
};

} // namespace isotet::detail
