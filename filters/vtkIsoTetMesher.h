/**
 * @class vtkIsoTetMesher
 * @brief Isotropic tetrahedral mesh of the volume bounded by a closed triangle surface.
 *
 * Wraps the IsoTet core (Delaunay refinement interleaved with Natural-ODT optimization,
 * then sliver perturbation). The filter only converts data and reports; all meshing
 * happens in the core.
 *
 * Input port 0 (vtkPolyData): triangles bound the domain (closed, 2-manifold, no
 * self-intersection; nested components bound sub-domains or cavities). Polygons and
 * strips are triangulated with a warning. Line and polyline cells tag sharp edges;
 * without any, sharp edges are detected with FeatureAngle. Optional arrays (see
 * SetInputArrayToProcess): index 0, a point array whose nonzero values mark tip and cusp
 * vertices; index 1, a cell array of patch ids.
 *
 * Input port 1 (vtkDataSet, optional): sizing field. Its point or cell array named
 * SizingArrayName is probed as the maximum edge length, ApproximationArrayName as the
 * approximation error.
 *
 * Output port 0 "Tetrahedra" (vtkUnstructuredGrid of VTK_TETRA): cell arrays SubdomainId,
 * MinDihedralAngle and
 * MaxDihedralAngle (degrees), RadiusEdgeRatio; point arrays Dimension (0 feature vertex,
 * 1 crease, 2 surface, 3 interior) and FeatureIndex; the run statistics as field data.
 * Output port 1 "Boundary" (vtkPolyData): the restricted boundary triangles with PatchId.
 * Output port 2 "Surface Features" (vtkPolyData): the analysed input, filled even when
 * meshing fails or GenerateMesh is off: triangles with PatchId, one polyline per crease
 * with CreaseId, one vertex cell per feature vertex with FeatureKind (0 corner, 1 dart,
 * 2 tip, 3 cusp); each array is -1 on the other cell types. Field data holds the counts
 * and the estimate of the run (EstimatedVertices, EstimatedTets, EstimatedSeconds,
 * EstimatedMegabytes).
 *
 * RepairInput (off by default) repairs a copy of the input first (isotet::repairSurface:
 * merge vertices closer than RepairTolerance, remove degenerate and duplicated triangles,
 * orient, stitch, fill holes of at most MaxHoleEdges edges, resolve self-intersections);
 * one warning lists what changed, Surface Features then shows the repaired surface, and
 * its field data holds the counts (Repair*). When the repaired surface still fails the
 * input checks, Surface Features holds its bare triangles so the user can find the
 * offending elements the error names. Without RepairInput, errors about problems the
 * repair fixes end with isotet::RepairHint. The input dataset is never modified.
 *
 * Errors (invalid surface, meshing failure) are reported with vtkErrorMacro; the affected
 * outputs are left empty and RequestData still succeeds, so pipelines never crash.
 */
#ifndef vtkIsoTetMesher_h
#define vtkIsoTetMesher_h

#include "IsoTetFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class vtkDataArray;
class vtkPolyData;

#ifndef __VTK_WRAP__
namespace isotet
{
struct Criteria;
struct SizeEstimate;
struct MeshOptions;
struct SurfaceInput;
struct RepairReport;
}
#endif

class ISOTETFILTERS_EXPORT vtkIsoTetMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkIsoTetMesher* New();
  vtkTypeMacro(vtkIsoTetMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OptimizerType
  {
    OPTIMIZER_NONE = 0,
    OPTIMIZER_NATURAL_ODT = 1,
    OPTIMIZER_LLOYD = 2
  };

  ///@{
  /**
   * Maximum edge length (sizing), in the input's units. Values <= 0 mean automatic:
   * 5% of the input's bounding-box diagonal. A sizing field overrides it.
   */
  vtkSetClampMacro(MaxEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaxEdgeLength, double);
  ///@}

  ///@{
  /**
   * Maximum distance between restricted facets and the input surface. Values <= 0 mean
   * automatic: 0.2% of the bounding-box diagonal.
   */
  vtkSetClampMacro(ApproximationError, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ApproximationError, double);
  ///@}

  ///@{
  /** Radius-edge bound of boundary facets (circumradius / shortest edge). Default 2. */
  vtkSetClampMacro(FacetShapeBound, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FacetShapeBound, double);
  ///@}

  ///@{
  /** Radius-edge bound of tetrahedra. Default 2. */
  vtkSetClampMacro(TetShapeBound, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TetShapeBound, double);
  ///@}

  ///@{
  /** Refine until the boundary mesh is homeomorphic to the input (paper 2.4). */
  vtkSetMacro(PreserveTopology, bool);
  vtkGetMacro(PreserveTopology, bool);
  vtkBooleanMacro(PreserveTopology, bool);
  ///@}

  ///@{
  /** Refine until every surface vertex has a topological-disk link. */
  vtkSetMacro(ManifoldBoundary, bool);
  vtkGetMacro(ManifoldBoundary, bool);
  vtkBooleanMacro(ManifoldBoundary, bool);
  ///@}

  ///@{
  /**
   * Dihedral angle (degrees) above which a surface edge is sharp. Used only when the
   * input has no line cells. Default 60.
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Repair a copy of the input before meshing (see the class description). Default off:
   * an invalid input is an error.
   */
  vtkSetMacro(RepairInput, bool);
  vtkGetMacro(RepairInput, bool);
  vtkBooleanMacro(RepairInput, bool);
  ///@}

  ///@{
  /**
   * Repair Input merges vertices closer than this, in the input's units. Values <= 0 mean
   * automatic: 1e-6 of the bounding-box diagonal.
   */
  vtkSetClampMacro(RepairTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(RepairTolerance, double);
  ///@}

  ///@{
  /**
   * Repair Input fills holes bounded by at most this many edges and refuses larger ones
   * with an error. Default 20.
   */
  vtkSetClampMacro(MaxHoleEdges, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaxHoleEdges, int);
  ///@}

  ///@{
  /** Refinement stops with a warning when the mesh reaches this many vertices. */
  vtkSetClampMacro(MaxVertices, int, 8, VTK_INT_MAX);
  vtkGetMacro(MaxVertices, int);
  ///@}

  ///@{
  /** Refinement stops with a warning after this many insertion batches. */
  vtkSetClampMacro(MaxRounds, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxRounds, int);
  ///@}

  ///@{
  /** Seed of the multiple-choice selection and perturbation randomness. */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Threads for the restricted Delaunay updates; 0 (the default) uses every core. The
   * mesh for a given seed does not depend on it.
   */
  vtkSetClampMacro(Threads, int, 0, 1024);
  vtkGetMacro(Threads, int);
  ///@}

  // The defaults of the optimization and perturbation properties, and of MaxVertices,
  // MaxRounds and Seed, are those of a default-constructed isotet::MeshOptions.

  ///@{
  /** Optimization interleaved with refinement. Default Natural ODT (the paper's). */
  vtkSetClampMacro(Optimizer, int, OPTIMIZER_NONE, OPTIMIZER_LLOYD);
  vtkGetMacro(Optimizer, int);
  void SetOptimizerToNone() { this->SetOptimizer(OPTIMIZER_NONE); }
  void SetOptimizerToNaturalODT() { this->SetOptimizer(OPTIMIZER_NATURAL_ODT); }
  void SetOptimizerToLloyd() { this->SetOptimizer(OPTIMIZER_LLOYD); }
  ///@}

  ///@{
  /** Optimizer passes after each refinement batch (Algorithm 1). Default 1. */
  vtkSetClampMacro(OptimizationIterations, int, 0, 100);
  vtkGetMacro(OptimizationIterations, int);
  ///@}

  ///@{
  /**
   * Optimizer passes once the criteria hold (again after each re-refinement of what they
   * broke); fewer when the moves become tiny. Default 30.
   */
  vtkSetClampMacro(FinalOptimizationIterations, int, 0, 1000);
  vtkGetMacro(FinalOptimizationIterations, int);
  ///@}

  ///@{
  /**
   * Dihedral angles (degrees, min then max) of an "excellent" tetrahedron (paper 2.7): the
   * optimizer locks a vertex whose tetrahedra are all excellent. Default 45 95. Must
   * satisfy 0 <= min < max <= 180; otherwise meshing reports an error.
   */
  vtkSetVector2Macro(LockingInterval, double);
  vtkGetVector2Macro(LockingInterval, double);
  ///@}

  ///@{
  /** K of the K-Lipschitz sizing that Natural ODT optimizes for (paper 2.5). Default 1. */
  vtkSetClampMacro(SizingGradation, double, 0.1, 10.0);
  vtkGetMacro(SizingGradation, double);
  ///@}

  ///@{
  /** Perturb vertices of slivers after refinement (paper 2.6). Default on. */
  vtkSetMacro(PerturbSlivers, bool);
  vtkGetMacro(PerturbSlivers, bool);
  vtkBooleanMacro(PerturbSlivers, bool);
  ///@}

  ///@{
  /** A tetrahedron with a dihedral angle under this bound (degrees) is a sliver. Default 20. */
  vtkSetClampMacro(SliverBound, double, 0.0, 60.0);
  vtkGetMacro(SliverBound, double);
  ///@}

  ///@{
  /** Passes of the perturbation over the slivers left. Default 20. */
  vtkSetClampMacro(MaxPerturbationRounds, int, 0, 1000);
  vtkGetMacro(MaxPerturbationRounds, int);
  ///@}

  ///@{
  /** Off: only analyse the input (Surface Features output); no tetrahedra. Default on. */
  vtkSetMacro(GenerateMesh, bool);
  vtkGetMacro(GenerateMesh, bool);
  vtkBooleanMacro(GenerateMesh, bool);
  ///@}

  ///@{
  /**
   * Names of the sizing field's point or cell arrays giving the maximum edge length and
   * the approximation error (positive values). Unset or empty: the constants apply.
   * Names rather than array selections: ParaView's array list of an unconnected optional
   * input is empty, which its panel reports as errors.
   */
  vtkSetStringMacro(SizingArrayName);
  vtkGetStringMacro(SizingArrayName);
  vtkSetStringMacro(ApproximationArrayName);
  vtkGetStringMacro(ApproximationArrayName);
  ///@}

  ///@{
  /**
   * What the last run was estimated to cost, before meshing began (-1 before any):
   * vertices, tets, seconds and megabytes on a 2-core reference machine. Set right after
   * the input analysis, also when GenerateMesh is off, so a progress observer can read
   * them when meshing starts. The outputs' field data carries them too (Estimated*).
   */
  vtkGetMacro(EstimatedVertices, double);
  vtkGetMacro(EstimatedTets, double);
  vtkGetMacro(EstimatedSeconds, double);
  vtkGetMacro(EstimatedMegabytes, double);
  ///@}

  /** Connects the optional sizing field (input port 1). */
  void SetSizingFieldConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }

  /** Output port 1 and 2, typed. */
  vtkPolyData* GetBoundaryOutput();
  vtkPolyData* GetSurfaceFeaturesOutput();

protected:
  vtkIsoTetMesher();
  ~vtkIsoTetMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double MaxEdgeLength = 0;
  double ApproximationError = 0;
  double FacetShapeBound = 2;
  double TetShapeBound = 2;
  bool PreserveTopology = false;
  bool ManifoldBoundary = false;
  double FeatureAngle = 60;
  bool RepairInput = false;
  double RepairTolerance = 0;
  int MaxHoleEdges; // isotet::RepairOptions' default
  // Set by the constructor from isotet::MeshOptions' defaults.
  int MaxVertices;
  int MaxRounds;
  int Seed;
  int Threads;
  int Optimizer;
  int OptimizationIterations;
  int FinalOptimizationIterations;
  double LockingInterval[2];
  double SizingGradation;
  bool PerturbSlivers;
  double SliverBound;
  int MaxPerturbationRounds;
  bool GenerateMesh = true;
  char* SizingArrayName = nullptr;
  char* ApproximationArrayName = nullptr;
  double EstimatedVertices = -1;
  double EstimatedTets = -1;
  double EstimatedSeconds = -1;
  double EstimatedMegabytes = -1;

private:
#ifndef __VTK_WRAP__
  /// The input as the core wants it; warns about what the conversion changed.
  isotet::SurfaceInput ConvertSurface(vtkPolyData* input, vtkDataArray* featureFlags,
    vtkDataArray* patchIds, bool& sharpEdgesDetected);
  /// Repairs `surface` (a copy of the input) and warns once about what changed.
  isotet::RepairReport RepairSurface(isotet::SurfaceInput& surface, bool sharpEdgesDetected);
  /// The criteria and options from the properties (sizing fields are added by the caller).
  isotet::Criteria MakeCriteria() const;
  isotet::MeshOptions MakeMeshOptions() const;
  /// Records the estimate of the run (the Estimated* getters); called before meshing.
  void SetEstimate(const isotet::SizeEstimate& estimate);
#endif

  /// The user-selected array `index` of `data`, or null for "None", absent, or no data.
  vtkDataArray* SelectedArray(int index, vtkDataObject* data, int& association);

  vtkIsoTetMesher(const vtkIsoTetMesher&) = delete;
  void operator=(const vtkIsoTetMesher&) = delete;
};

#endif
