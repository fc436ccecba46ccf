// Errors raised while validating an input surface (paper 2.1 requires a watertight,
// 2-manifold, consistently oriented, self-intersection free triangle mesh).
#pragma once

#include <stdexcept>
#include <string>

namespace isotet {

enum class InputErrorKind
{
  EmptyInput,
  NotTriangle,
  IndexOutOfRange,
  NonFiniteCoordinate,
  DegenerateTriangle,
  DuplicateTriangle,
  OpenBoundary,
  NonManifoldEdge,
  NonManifoldVertex,
  InconsistentOrientation,
  SelfIntersection,
  SharpEdgeNotOnSurface,
  InvalidFeatureVertex,
  InvalidPatchIds,
  NearlyCoincidentFeatures, ///< feature vertices closer than the mesher can separate
  FoldedSurface,            ///< adjacent triangles nearly folded onto each other
};

/// Stable, human-readable name of an error kind ("open boundary", ...).
const char* toString(InputErrorKind kind);

/// Thrown by InputComplex::build; the message names the first offending element.
class InputError : public std::runtime_error
{
public:
  InputError(InputErrorKind kind, const std::string& detail)
    : std::runtime_error(std::string(toString(kind)) + ": " + detail)
    , Kind(kind)
  {
  }
  InputErrorKind kind() const { return Kind; }

private:
  InputErrorKind Kind;
};

} // namespace isotet
