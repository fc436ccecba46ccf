#include "vtkIsoTetMesher.h"

#include "IsoTetFieldProbe.h"
#include "IsoTetGather.h"
#include "IsoTetOutputConversion.h"
#include "IsoTetSurfaceConversion.h"

#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceRepair.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkIsoTetMesher);

namespace
{

enum Port
{
  TetrahedraPort = 0,
  BoundaryPort = 1,
  SurfaceFeaturesPort = 2
};

enum ArrayIndex
{
  FeatureVertexArray = 0,
  PatchIdArray = 1
};

/// Reports core progress through the algorithm, maps abort requests and warnings.
class ProgressAdapter : public isotet::ProgressMonitor
{
public:
  /// onEstimate: records the estimate in the filter (its setter is private).
  ProgressAdapter(vtkIsoTetMesher* filter, std::function<void(const isotet::SizeEstimate&)> onEstimate)
    : Filter(filter)
    , OnEstimate(std::move(onEstimate))
  {
  }

  void progress(const std::string& phase, int round, double fraction) override
  {
    std::ostringstream text;
    text << "IsoTet: " << phase;
    if (round > 0)
      text << ", round " << round;
    this->Filter->SetProgressText(text.str().c_str());
    // The core's estimate can fall back (new bad elements appear); a progress bar must not.
    this->Fraction = std::max(this->Fraction, std::min(1.0, fraction));
    // The first 5% belong to the input analysis.
    this->Filter->UpdateProgress(0.05 + 0.95 * this->Fraction);
  }

  void estimated(const isotet::SizeEstimate& estimate) override { this->OnEstimate(estimate); }

  bool abortRequested() override { return this->Filter->CheckAbort(); }

  void warning(const std::string& message) override
  {
    vtkWarningWithObjectMacro(this->Filter, << message);
  }

private:
  vtkIsoTetMesher* Filter;
  std::function<void(const isotet::SizeEstimate&)> OnEstimate;
  double Fraction = 0;
};

isotet::Optimizer ToCoreOptimizer(int optimizer)
{
  switch (optimizer)
  {
    case vtkIsoTetMesher::OPTIMIZER_NATURAL_ODT:
      return isotet::Optimizer::NaturalODT;
    case vtkIsoTetMesher::OPTIMIZER_LLOYD:
      return isotet::Optimizer::Lloyd;
    default:
      return isotet::Optimizer::None;
  }
}

int FromCoreOptimizer(isotet::Optimizer optimizer)
{
  switch (optimizer)
  {
    case isotet::Optimizer::NaturalODT:
      return vtkIsoTetMesher::OPTIMIZER_NATURAL_ODT;
    case isotet::Optimizer::Lloyd:
      return vtkIsoTetMesher::OPTIMIZER_LLOYD;
    case isotet::Optimizer::None:
      break;
  }
  return vtkIsoTetMesher::OPTIMIZER_NONE;
}

const char* OptimizerName(int optimizer)
{
  switch (optimizer)
  {
    case vtkIsoTetMesher::OPTIMIZER_NATURAL_ODT:
      return "NaturalODT";
    case vtkIsoTetMesher::OPTIMIZER_LLOYD:
      return "Lloyd";
    default:
      return "None";
  }
}

} // namespace

vtkIsoTetMesher::vtkIsoTetMesher()
{
  // One source of truth for the meshing options' defaults: the core's.
  const isotet::MeshOptions defaults;
  this->MaxVertices = defaults.maxVertices;
  this->MaxRounds = defaults.maxRounds;
  this->Seed = static_cast<int>(defaults.seed);
  this->Threads = defaults.threads;
  this->Optimizer = FromCoreOptimizer(defaults.optimizer);
  this->OptimizationIterations = defaults.optimizationIterations;
  this->FinalOptimizationIterations = defaults.finalOptimizationIterations;
  this->LockingInterval[0] = defaults.lockingMin;
  this->LockingInterval[1] = defaults.lockingMax;
  this->SizingGradation = defaults.sizingGradation;
  this->PerturbSlivers = defaults.perturbSlivers;
  this->SliverBound = defaults.sliverBound;
  this->MaxPerturbationRounds = defaults.maxPerturbationRounds;
  this->MaxHoleEdges = isotet::RepairOptions().maxHoleEdges;

  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  // Optional arrays: "None" keeps an unset selection from logging errors in ParaView.
  this->SetInputArrayToProcess(
    FeatureVertexArray, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "None");
  this->SetInputArrayToProcess(PatchIdArray, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "None");
}

vtkIsoTetMesher::~vtkIsoTetMesher()
{
  this->SetSizingArrayName(nullptr);
  this->SetApproximationArrayName(nullptr);
}

int vtkIsoTetMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return 0;
}

int vtkIsoTetMesher::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == TetrahedraPort)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkUnstructuredGrid");
    return 1;
  }
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
  return 1;
}

vtkPolyData* vtkIsoTetMesher::GetBoundaryOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(BoundaryPort));
}

vtkPolyData* vtkIsoTetMesher::GetSurfaceFeaturesOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(SurfaceFeaturesPort));
}

vtkDataArray* vtkIsoTetMesher::SelectedArray(int index, vtkDataObject* data, int& association)
{
  return data ? this->GetInputArrayToProcess(index, data, association) : nullptr;
}

namespace
{

void RequireAssociation(vtkDataArray* array, int association, int expected, const char* message)
{
  if (array && association != expected)
    throw std::invalid_argument(message);
}

/// The field's point (else cell) array `name`; an empty field, so that the constant
/// criterion applies, when no name is given.
isotet::ScalarField FieldFromArray(vtkDataSet* field, const char* name, const char* role)
{
  if (!name || !*name)
    return {};
  if (vtkDataArray* values = field->GetPointData()->GetArray(name))
    return isotet_vtk::MakeScalarField(field, values, false, role);
  if (vtkDataArray* values = field->GetCellData()->GetArray(name))
    return isotet_vtk::MakeScalarField(field, values, true, role);
  throw std::invalid_argument(
    std::string(role) + " has no point or cell array named '" + name + "'");
}

void RequireValidLockingInterval(const double interval[2])
{
  if (interval[0] >= 0 && interval[0] < interval[1] && interval[1] <= 180)
    return;
  std::ostringstream message;
  message << "LockingInterval (" << interval[0] << ", " << interval[1]
          << ") is invalid: it must satisfy 0 <= min < max <= 180 degrees";
  throw std::invalid_argument(message.str());
}

} // namespace

isotet::SurfaceInput vtkIsoTetMesher::ConvertSurface(vtkPolyData* input,
  vtkDataArray* featureFlags, vtkDataArray* patchIds, bool& sharpEdgesDetected)
{
  isotet_vtk::SurfaceConversionReport report;
  isotet::SurfaceInput surface = isotet_vtk::SurfaceInputFromPolyData(
    input, featureFlags, patchIds, this->FeatureAngle, report);
  if (report.triangulatedPolygons > 0)
    vtkWarningMacro("Triangulated " << report.triangulatedPolygons
                                    << " non-triangle polygon(s) of the input.");
  if (report.triangulatedStrips > 0)
    vtkWarningMacro("Triangulated " << report.triangulatedStrips << " triangle strip(s).");
  if (report.skippedDegenerateCells > 0)
    vtkWarningMacro("Skipped " << report.skippedDegenerateCells
                               << " polygon(s) with fewer than three points.");
  if (report.ignoredVertexCells > 0)
    vtkWarningMacro("Ignored " << report.ignoredVertexCells << " vertex cell(s).");
  sharpEdgesDetected = report.sharpEdgesDetected;
  return surface;
}

isotet::RepairReport vtkIsoTetMesher::RepairSurface(
  isotet::SurfaceInput& surface, bool sharpEdgesDetected)
{
  isotet::RepairOptions options;
  options.tolerance = this->RepairTolerance;
  options.maxHoleEdges = this->MaxHoleEdges;
  // Detected sharp edges belong to the input's triangles: detect them again on the result.
  if (sharpEdgesDetected)
    options.featureAngle = this->FeatureAngle;
  const isotet::RepairReport report = isotet::repairSurface(surface, options);
  if (report.changed())
    vtkWarningMacro(<< report.summary());
  return report;
}

isotet::Criteria vtkIsoTetMesher::MakeCriteria() const
{
  isotet::Criteria criteria;
  criteria.maxEdgeLength = this->MaxEdgeLength;
  criteria.approximationError = this->ApproximationError;
  criteria.facetShapeBound = this->FacetShapeBound;
  criteria.tetShapeBound = this->TetShapeBound;
  criteria.preserveTopology = this->PreserveTopology;
  criteria.manifoldBoundary = this->ManifoldBoundary;
  return criteria;
}

isotet::MeshOptions vtkIsoTetMesher::MakeMeshOptions() const
{
  isotet::MeshOptions options;
  options.optimizer = ToCoreOptimizer(this->Optimizer);
  options.optimizationIterations = this->OptimizationIterations;
  options.finalOptimizationIterations = this->FinalOptimizationIterations;
  options.lockingMin = this->LockingInterval[0];
  options.lockingMax = this->LockingInterval[1];
  options.sizingGradation = this->SizingGradation;
  options.perturbSlivers = this->PerturbSlivers;
  options.sliverBound = this->SliverBound;
  options.maxPerturbationRounds = this->MaxPerturbationRounds;
  options.maxVertices = this->MaxVertices;
  options.maxRounds = this->MaxRounds;
  options.seed = static_cast<unsigned>(this->Seed);
  options.threads = this->Threads;
  return options;
}

int vtkIsoTetMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* tetrahedra = vtkUnstructuredGrid::GetData(outputVector, TetrahedraPort);
  vtkPolyData* boundary = vtkPolyData::GetData(outputVector, BoundaryPort);
  vtkPolyData* features = vtkPolyData::GetData(outputVector, SurfaceFeaturesPort);
  tetrahedra->Initialize();
  boundary->Initialize();
  features->Initialize();

  vtkSmartPointer<vtkPolyData> input = vtkPolyData::GetData(inputVector[0]);
  const bool hasField = inputVector[1]->GetNumberOfInformationObjects() > 0;
  vtkSmartPointer<vtkDataSet> field = hasField ? vtkDataSet::GetData(inputVector[1]) : nullptr;

  // Meshing is serial: with several ranks, rank 0 meshes everything, the others stay empty.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (isotet_vtk::IsDistributed(controller))
  {
    input = isotet_vtk::GatherSurfaceOnRoot(controller, input);
    if (hasField)
      field = isotet_vtk::GatherFieldOnRoot(controller, field);
    if (controller->GetLocalProcessId() != 0)
      return 1;
  }
  // No estimate until this run makes one (a failed run must not show the last one's).
  this->EstimatedVertices = this->EstimatedTets = this->EstimatedSeconds = this->EstimatedMegabytes = -1;
  // Analysis first: its result (Surface Features) is useful even when meshing fails.
  bool analysed = false;
  bool repairedSurfaceShown = false;
  bool repairing = false; // an InputError now comes from the repair itself
  try
  {
    this->SetProgressText("IsoTet: analysing the input surface");
    this->UpdateProgress(0.0);
    int association;
    vtkDataArray* featureFlags = this->SelectedArray(FeatureVertexArray, input, association);
    RequireAssociation(featureFlags, association, vtkDataObject::FIELD_ASSOCIATION_POINTS,
      "The feature vertex array must be point data");
    vtkDataArray* patchIds = this->SelectedArray(PatchIdArray, input, association);
    RequireAssociation(patchIds, association, vtkDataObject::FIELD_ASSOCIATION_CELLS,
      "The patch id array must be cell data");
    bool sharpEdgesDetected = false;
    // A copy: the input dataset is never modified, repaired or not.
    isotet::SurfaceInput surface = this->ConvertSurface(input, featureFlags, patchIds, sharpEdgesDetected);
    isotet::RepairReport repair;
    if (this->RepairInput)
    {
      repairing = true;
      repair = this->RepairSurface(surface, sharpEdgesDetected);
      repairing = false;
    }
    const isotet::InputComplex complex = [&] {
      try
      {
        return isotet::InputComplex::build(surface);
      }
      catch (const isotet::InputError&)
      {
        // What the repair made, for the user to find the elements the error names.
        if (repair.ran && repair.changed())
        {
          isotet_vtk::RepairedSurfaceToPolyData(surface, features);
          isotet_vtk::AddRepairReport(repair, features);
          repairedSurfaceShown = true;
        }
        throw;
      }
    }();
    for (const std::string& warning : complex.warnings())
      vtkWarningMacro(<< warning);
    isotet_vtk::SurfaceFeaturesToPolyData(complex, features);
    if (repair.ran)
      isotet_vtk::AddRepairReport(repair, features);
    analysed = true;
    this->UpdateProgress(0.05);

    // The criteria and options of a run; throws on invalid ones.
    auto prepareRun = [&](isotet::Criteria& criteria, isotet::MeshOptions& options) {
      // vtkSetVector2Macro cannot clamp a pair against itself: checked here, after the
      // analysis, so that Surface Features is still filled.
      RequireValidLockingInterval(this->LockingInterval);
      criteria = this->MakeCriteria();
      if (field)
      {
        criteria.sizingField = FieldFromArray(field, this->SizingArrayName, "Sizing field");
        criteria.approximationField =
          FieldFromArray(field, this->ApproximationArrayName, "Approximation field");
      }
      else if ((this->SizingArrayName && *this->SizingArrayName) ||
        (this->ApproximationArrayName && *this->ApproximationArrayName))
      {
        vtkWarningMacro("A sizing array name is set but no sizing field is connected (port 1).");
      }
      options = this->MakeMeshOptions();
    };
    isotet::Criteria criteria;
    isotet::MeshOptions options;
    if (!this->GenerateMesh)
    {
      // Analysis only never needs the meshing properties; when they are valid, what a run
      // with them would cost is part of the answer.
      try
      {
        prepareRun(criteria, options);
        const isotet::SizeEstimate estimate = isotet::estimateMesh(complex, criteria, options);
        this->SetEstimate(estimate);
        isotet_vtk::AddEstimate(estimate, features);
      }
      catch (const std::exception& error)
      {
        vtkWarningMacro("No estimate of the run: " << error.what());
      }
      this->UpdateProgress(1.0);
      return 1;
    }
    prepareRun(criteria, options);
    // The core estimates the run before it starts (ProgressAdapter::estimated), and warns
    // when it is large.
    ProgressAdapter monitor(this, [this](const isotet::SizeEstimate& e) { this->SetEstimate(e); });
    // The core warns through the monitor when a limit or an abort stopped it.
    const isotet::TetMesh mesh = isotet::generateMesh(complex, criteria, options, &monitor);
    isotet_vtk::AddEstimate(mesh.stats.estimate, features);
    isotet_vtk::TetMeshToUnstructuredGrid(mesh, tetrahedra);
    isotet_vtk::BoundaryToPolyData(mesh, boundary);
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const isotet::InputError& error)
  {
    // Messages are those of the checks, extended: scripts match them.
    if (repairing)
      vtkErrorMacro("Invalid input surface, which Repair Input cannot fix: " << error.what());
    else if (this->RepairInput)
      vtkErrorMacro("Invalid input surface after Repair Input: " << error.what());
    else if (isotet::isRepairable(error.kind()))
      vtkErrorMacro("Invalid input surface: " << error.what() << "; " << isotet::RepairHint);
    else
      vtkErrorMacro("Invalid input surface: " << error.what());
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< (analysed ? "Meshing failed: " : "Input analysis failed: ") << error.what());
  }
  catch (...)
  {
    vtkErrorMacro(<< (analysed ? "Meshing failed" : "Input analysis failed")
                  << " with an unknown exception.");
  }
  // Only reached after an error: leave no half-filled output behind.
  tetrahedra->Initialize();
  boundary->Initialize();
  if (!analysed && !repairedSurfaceShown)
    features->Initialize();
  return 1;
}

void vtkIsoTetMesher::SetEstimate(const isotet::SizeEstimate& estimate)
{
  this->EstimatedVertices = estimate.vertices;
  this->EstimatedTets = estimate.tets;
  this->EstimatedSeconds = estimate.seconds;
  this->EstimatedMegabytes = estimate.megabytes;
}

void vtkIsoTetMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxEdgeLength: " << this->MaxEdgeLength
     << (this->MaxEdgeLength <= 0 ? " (automatic)" : "") << "\n";
  os << indent << "ApproximationError: " << this->ApproximationError
     << (this->ApproximationError <= 0 ? " (automatic)" : "") << "\n";
  os << indent << "FacetShapeBound: " << this->FacetShapeBound << "\n";
  os << indent << "TetShapeBound: " << this->TetShapeBound << "\n";
  os << indent << "PreserveTopology: " << this->PreserveTopology << "\n";
  os << indent << "ManifoldBoundary: " << this->ManifoldBoundary << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "RepairInput: " << this->RepairInput << "\n";
  os << indent << "RepairTolerance: " << this->RepairTolerance
     << (this->RepairTolerance <= 0 ? " (automatic)" : "") << "\n";
  os << indent << "MaxHoleEdges: " << this->MaxHoleEdges << "\n";
  os << indent << "MaxVertices: " << this->MaxVertices << "\n";
  os << indent << "MaxRounds: " << this->MaxRounds << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Threads: " << this->Threads << "\n";
  os << indent << "Optimizer: " << OptimizerName(this->Optimizer) << "\n";
  os << indent << "OptimizationIterations: " << this->OptimizationIterations << "\n";
  os << indent << "FinalOptimizationIterations: " << this->FinalOptimizationIterations << "\n";
  os << indent << "LockingInterval: " << this->LockingInterval[0] << " "
     << this->LockingInterval[1] << "\n";
  os << indent << "SizingGradation: " << this->SizingGradation << "\n";
  os << indent << "PerturbSlivers: " << this->PerturbSlivers << "\n";
  os << indent << "SliverBound: " << this->SliverBound << "\n";
  os << indent << "MaxPerturbationRounds: " << this->MaxPerturbationRounds << "\n";
  os << indent << "GenerateMesh: " << this->GenerateMesh << "\n";
  os << indent << "SizingArrayName: " << (this->SizingArrayName ? this->SizingArrayName : "(none)")
     << "\n";
  os << indent << "ApproximationArrayName: "
     << (this->ApproximationArrayName ? this->ApproximationArrayName : "(none)") << "\n";
}
