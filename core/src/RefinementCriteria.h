// The user criteria of paper 2.2, resolved against the input (defaults scaled to its
// bounding box) and evaluated pointwise. Free of CGAL: the tests of 2.4 build on it.
#pragma once

#include "isotet/Mesher.h"

namespace isotet {

class InputComplex;

namespace detail {

struct ResolvedCriteria
{
  double sizeConstant = 0;   ///< maximum edge length where no field is given
  ScalarField sizeField;     ///< overrides the constant where it returns > 0
  double approximationConstant = 0;
  ScalarField approximationField;
  double facetShapeBound = 0; ///< sigma_f; <= 0 disables the facet shape test
  double tetShapeBound = 0;   ///< sigma_t; <= 0 disables the tet shape test
  bool preserveTopology = false;
  bool manifoldBoundary = false;
  double scale = 1; ///< multiplies sizes, bounds and sigmas: 2 for the relaxed start (2.3)

  double sizeAt(const Vec3& p) const;
  double approximationAt(const Vec3& p) const;
  double facetShape() const { return facetShapeBound * scale; }
  double tetShape() const { return tetShapeBound * scale; }
  /// The topological disk condition is checked whenever a manifold boundary or the input
  /// topology is asked for.
  bool diskCondition() const { return manifoldBoundary || preserveTopology; }
  /// Same criteria with every parameter loosened by `factor` (paper 2.3: factor two).
  ResolvedCriteria relaxed(double factor) const;
};

/// Defaults: sizing 5% and approximation 0.2% of the bounding-box diagonal.
/// Throws std::runtime_error for a degenerate input box or non-finite parameters.
ResolvedCriteria resolveCriteria(const Criteria& criteria, const InputComplex& complex);

} // namespace detail
} // namespace isotet
