// The mesher's public face: criteria in (paper 2.2), a tetrahedral mesh out.
// Algorithm 1: initialize (2.3), then refine by independent sets (2.4) interleaved with
// optimization (2.5), then perturb slivers (2.6).
#pragma once

#include "isotet/Geometry.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace isotet {

class InputComplex;

/// A scalar field over space; an empty function means "use the constant".
using ScalarField = std::function<double(const Vec3&)>;

/// User criteria, paper 2.2. Lengths are absolute, in the input's units.
struct Criteria
{
  double maxEdgeLength = 0;     ///< sizing; <= 0 means 5% of the bbox diagonal
  ScalarField sizingField;      ///< overrides maxEdgeLength where set
  double approximationError = 0; ///< <= 0 means 0.2% of the bbox diagonal
  ScalarField approximationField;
  double facetShapeBound = 2; ///< sigma_f max: circumradius / shortest edge of restricted facets; <= 0: no test
  double tetShapeBound = 2;   ///< sigma_t max: same for restricted tetrahedra; <= 0: no test
  bool preserveTopology = false;
  bool manifoldBoundary = false;
};

enum class Optimizer
{
  None,
  NaturalODT,
  Lloyd,
};

struct MeshOptions
{
  Optimizer optimizer = Optimizer::NaturalODT;
  int optimizationIterations = 1;       ///< optimizer passes after each refinement batch (Algorithm 1)
  int finalOptimizationIterations = 30; ///< passes once the criteria hold; stops earlier when moves get tiny
  /// Paper 2.7: a restricted tet is "excellent" when all its dihedral angles (degrees)
  /// lie in this interval; a vertex whose restricted tets are all excellent is locked.
  double lockingMin = 45, lockingMax = 95;
  double sizingGradation = 1.0; ///< K of the K-Lipschitz sizing that NODT measures in (paper 2.5)
  bool perturbSlivers = true;
  double sliverBound = 20;        ///< degrees: a restricted tet with a smaller dihedral angle is a sliver
  int maxPerturbationRounds = 20; ///< passes over the slivers left
  int maxVertices = 1000000; ///< refinement stops, with a warning, when reached
  int maxRounds = 10000;     ///< refinement batches, likewise
  unsigned seed = 0;         ///< multiple-choice selection and perturbation randomness
  /// Threads for the restricted Delaunay updates (<= 0: all cores). The mesh for a given
  /// seed is the same whatever the count.
  int threads = 0;
};

/// What a run will cost, estimated before it starts from the input and the criteria
/// (estimateMesh). Counts are within a factor two of the run's on the shared models at
/// 5% to 1% of the diagonal; seconds and megabytes are for the reference machine.
struct SizeEstimate
{
  double vertices = 0;
  double tets = 0;
  double seconds = 0;
  double megabytes = 0;
  double volumeVertices = 0;  ///< of `vertices`: inside the volume
  double surfaceVertices = 0; ///< of `vertices`: on the surface and the creases
  /// The smallest factor (>= 1) on every size that brings the estimate within 90% of
  /// MeshOptions::maxVertices; 1 when it fits already. When the approximation bound
  /// alone calls for more vertices, both are scaled: approximationScaleToFit > 1.
  double sizeScaleToFit = 1;
  double approximationScaleToFit = 1;
};

/// Runs at or above this many estimated tets are announced with a warning.
constexpr double LargeRunTets = 1e6;

/// Callbacks for long runs. Called between batches on the calling thread.
class ProgressMonitor
{
public:
  virtual ~ProgressMonitor() = default;
  /// phase: "initialization", "refinement", ...; fraction in [0, 1] is an estimate.
  virtual void progress(const std::string& phase, int round, double fraction) = 0;
  virtual bool abortRequested() { return false; }
  /// The run's estimate, made before its first progress call.
  virtual void estimated(const SizeEstimate&) {}
  virtual void warning(const std::string& message) = 0;
};

struct MeshStatistics
{
  int rounds = 0;          ///< refinement batches, relaxed ones included
  int relaxedRounds = 0;   ///< batches of the relaxed first refinement (paper 2.3)
  int initialVertices = 0; ///< feature vertices and crease / patch samples (no box corners)
  int insertedOnCreases = 0;
  int insertedOnSurface = 0;
  int insertedInVolume = 0;
  double secondsInitialization = 0;
  double secondsRefinement = 0;
  double secondsOptimization = 0;
  double secondsPerturbation = 0;
  /// Where the refinement loop's time goes (all its phases, relaxed one included): the
  /// restricted Delaunay update, finding bad elements, building the independent set,
  /// inserting it. Optimization inside the loop is in secondsOptimization.
  double secondsUpdate = 0;
  double secondsBadElements = 0;
  double secondsIndependentSet = 0;
  double secondsInsertion = 0;
  bool hitVertexLimit = false;
  bool hitRoundLimit = false;
  bool aborted = false;
  int remainingBadElements = 0; ///< bad restricted elements left when refinement stopped
  int optimizationPasses = 0;   ///< optimizer passes, interleaved and final
  long verticesMoved = 0;       ///< vertex moves kept by the optimizer, over all passes
  double lockedFraction = 0;    ///< movable vertices locked (paper 2.7) in the last pass
  int slivers = 0;              ///< restricted tets under the sliver bound before perturbation
  int sliversRemoved = 0;
  int sliversLeft = 0;          ///< still under the bound after perturbation
  int perturbationMoves = 0;    ///< vertex moves kept by the perturbation
  int droppedTets = 0;          ///< restricted tets left out of the output as not positively oriented
  /// The output boundary against the restricted surface (paper 2.4): boundary facets
  /// whose dual Voronoi edge misses the surface, and restricted facets inside the mesh.
  int boundaryFacetsNotRestricted = 0;
  int restrictedFacetsInside = 0;
  SizeEstimate estimate; ///< made before meshing began
};

/// The restricted Delaunay triangulation as plain arrays.
struct TetMesh
{
  std::vector<Vec3> points;
  std::vector<int> pointDimension;    ///< 0 feature vertex, 1 crease, 2 surface, 3 interior
  std::vector<int> pointFeatureIndex; ///< feature / crease / patch index, -1 for interior
  std::vector<std::array<int, 4>> tets; ///< positively oriented
  std::vector<int> tetSubdomain;      ///< 1..InputComplex::subdomainCount()
  /// Facets of the tets towards no tet or a tet of another sub-domain, outward from their
  /// tet; an interface between two sub-domains is listed once, outward from the lower id.
  std::vector<std::array<int, 3>> boundaryTriangles;
  std::vector<int> boundaryPatch; ///< input patch of each boundary triangle
  MeshStatistics stats;
};

/// Meshes the domain bounded by the complex. Throws std::runtime_error on failure;
/// hitting a limit or an abort returns a valid (possibly partial) mesh with stats set.
TetMesh generateMesh(const InputComplex& complex, const Criteria& criteria,
                     const MeshOptions& options, ProgressMonitor* monitor = nullptr);

/// The estimate generateMesh makes before it starts (same input, criteria and options).
/// Throws std::runtime_error for criteria that generateMesh would refuse.
SizeEstimate estimateMesh(const InputComplex& complex, const Criteria& criteria, const MeshOptions& options);

/// Dihedral angles of a tetrahedron, in degrees: minimum and maximum.
std::array<double, 2> dihedralAngleRange(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
/// Circumradius over shortest edge.
double radiusEdgeRatio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

} // namespace isotet
