// libFuzzer target over the whole input path: bytes -> OFF reader -> (Repair Input, for
// inputs of odd length) -> input complex validation -> oracle -> a tiny meshing run
// under a small vertex bound.
// Any crash, leak, hang or uncaught exception other than the documented errors is a bug.
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceIO.h"
#include "isotet/SurfaceOracle.h"
#include "isotet/SurfaceRepair.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  isotet::SurfaceInput surface;
  try
  {
    surface = isotet::readSurface(in, "off", "fuzz.off");
  }
  catch (const std::runtime_error&)
  {
    return 0; // refused with a message: the expected outcome for most inputs
  }
  if (surface.faces.size() > 2000)
    return 0; // keep each run fast; size is not what is being fuzzed
  surface.sharpEdges = isotet::detectSharpEdges(surface.points, surface.faces, 60);
  try
  {
    // About half the inputs go through the repair, as with isotet-mesh --repair (the
    // length decides: a trailing space turns it on); its refusals are InputErrors, its
    // CGAL failures runtime_errors.
    if (size % 2 == 1)
    {
      isotet::RepairOptions repair;
      repair.featureAngle = 60;
      // CGAL's experimental autorefinement crashes on some of what the fuzzer makes
      // (autorefine-crashes/): every other repair step is fuzzed.
      repair.resolveSelfIntersections = false;
      isotet::repairSurface(surface, repair);
    }
    const isotet::InputComplex complex = isotet::InputComplex::build(surface);
    const isotet::SurfaceOracle oracle(complex);
    oracle.subdomainAt(complex.points()[complex.triangles()[0][0]]);
    isotet::MeshOptions options;
    options.maxVertices = 60;
    options.maxRounds = 20;
    isotet::generateMesh(complex, isotet::Criteria{}, options);
  }
  catch (const isotet::InputError&)
  {
  }
  catch (const std::runtime_error&)
  {
    // The mesher reports failures (for example a surface too small to sample) this way.
  }
  return 0;
}
