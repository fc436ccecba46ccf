// What a run will cost, estimated before refinement begins from the input and the
// criteria (no triangulation): a count of vertices from the volume, the surface and the
// creases at the sizes the criteria allow there, then tets, seconds and memory from it.
// CGAL-free; the oracle is only asked where the sizing field must be sampled in volume.
#pragma once

#include "RefinementCriteria.h"
#include "isotet/Mesher.h"

#include <vector>

namespace isotet {

class SurfaceOracle;

namespace detail {

/// The estimate's samples, kept so that the size that would fit a vertex budget can be
/// searched without revisiting the input.
class SizeModel
{
public:
  /// oracle: the inside test of volume samples, needed only when the sizing is a field.
  SizeModel(const InputComplex& complex, const ResolvedCriteria& criteria, const SurfaceOracle* oracle,
            const MeshOptions& options);

  /// The estimate with every size multiplied by `sizeScale` and every approximation
  /// bound by `approximationScale`.
  SizeEstimate estimate(double sizeScale = 1.0, double approximationScale = 1.0) const;
  /// Sets the estimate's sizeScaleToFit and approximationScaleToFit: the smallest size
  /// multiplier (>= 1) whose estimate fits `vertices`, or, when the approximation bound
  /// alone calls for more, the smallest multiplier of both.
  void findScaleToFit(SizeEstimate& estimate, double vertices) const;

private:
  struct Sample
  {
    double measure; ///< area, length or volume the sample stands for
    double size;    ///< the sizing there
    double approximationLength; ///< the edge length the approximation bound allows; inf: none
  };
  std::vector<Sample> Volume, Surface, Creases;
  MeshOptions Options;
};

} // namespace detail
} // namespace isotet
