#include "vtkIsoTetMesher.h"

#include "IsoTetFieldProbe.h"
#include "IsoTetOutputConversion.h"
#include "IsoTetSurfaceConversion.h"

#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <sstream>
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
  PatchIdArray = 1,
  SizingArray = 2,
  ApproximationArray = 3
};

/// Reports core progress through the algorithm, maps abort requests and warnings.
class ProgressAdapter : public isotet::ProgressMonitor
{
public:
  explicit ProgressAdapter(vtkIsoTetMesher* filter)
    : Filter(filter)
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

  bool abortRequested() override { return this->Filter->CheckAbort(); }

  void warning(const std::string& message) override
  {
    vtkWarningWithObjectMacro(this->Filter, << message);
  }

private:
  vtkIsoTetMesher* Filter;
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
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  // Optional arrays: "None" keeps an unset selection from logging errors in ParaView.
  this->SetInputArrayToProcess(
    FeatureVertexArray, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "None");
  this->SetInputArrayToProcess(PatchIdArray, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "None");
  this->SetInputArrayToProcess(SizingArray, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "None");
  this->SetInputArrayToProcess(
    ApproximationArray, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "None");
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

vtkDataArray* vtkIsoTetMesher::SelectedArray(
  int index, vtkInformationVector** inputs, int port, int& association)
{
  if (inputs[port]->GetNumberOfInformationObjects() == 0)
    return nullptr;
  return this->GetInputArrayToProcess(index, inputs, association);
}

int vtkIsoTetMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkUnstructuredGrid* tetrahedra = vtkUnstructuredGrid::GetData(outputVector, TetrahedraPort);
  vtkPolyData* boundary = vtkPolyData::GetData(outputVector, BoundaryPort);
  vtkPolyData* features = vtkPolyData::GetData(outputVector, SurfaceFeaturesPort);
  tetrahedra->Initialize();
  boundary->Initialize();
  features->Initialize();
  if (!input)
  {
    vtkErrorMacro("Input is not a vtkPolyData.");
    return 1;
  }

  // Analysis first: its result (Surface Features) is useful even when meshing fails.
  bool analysed = false;
  try
  {
    this->SetProgressText("IsoTet: analysing the input surface");
    this->UpdateProgress(0.0);
    int association;
    vtkDataArray* featureFlags = this->SelectedArray(FeatureVertexArray, inputVector, 0, association);
    if (featureFlags && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      vtkErrorMacro("The feature vertex array must be point data.");
      return 1;
    }
    vtkDataArray* patchIds = this->SelectedArray(PatchIdArray, inputVector, 0, association);
    if (patchIds && association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
    {
      vtkErrorMacro("The patch id array must be cell data.");
      return 1;
    }

    isotet_vtk::SurfaceConversionReport report;
    const isotet::SurfaceInput surface = isotet_vtk::SurfaceInputFromPolyData(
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

    const isotet::InputComplex complex = isotet::InputComplex::build(surface);
    for (const std::string& warning : complex.warnings())
      vtkWarningMacro(<< warning);
    isotet_vtk::SurfaceFeaturesToPolyData(complex, features);
    analysed = true;
    this->UpdateProgress(0.05);
    if (!this->GenerateMesh)
    {
      this->UpdateProgress(1.0);
      return 1;
    }

    isotet::Criteria criteria;
    criteria.maxEdgeLength = this->MaxEdgeLength;
    criteria.approximationError = this->ApproximationError;
    criteria.facetShapeBound = this->FacetShapeBound;
    criteria.tetShapeBound = this->TetShapeBound;
    criteria.preserveTopology = this->PreserveTopology;
    criteria.manifoldBoundary = this->ManifoldBoundary;
    if (vtkDataSet* field = vtkDataSet::GetData(inputVector[1]))
    {
      if (vtkDataArray* sizing = this->SelectedArray(SizingArray, inputVector, 1, association))
        criteria.sizingField = isotet_vtk::MakeScalarField(field, sizing,
          association == vtkDataObject::FIELD_ASSOCIATION_CELLS, "Sizing field");
      if (vtkDataArray* approx = this->SelectedArray(ApproximationArray, inputVector, 1, association))
        criteria.approximationField = isotet_vtk::MakeScalarField(field, approx,
          association == vtkDataObject::FIELD_ASSOCIATION_CELLS, "Approximation field");
    }

    isotet::MeshOptions options;
    options.optimizer = ToCoreOptimizer(this->Optimizer);
    options.perturbSlivers = this->PerturbSlivers;
    options.maxVertices = this->MaxVertices;
    options.maxRounds = this->MaxRounds;
    options.seed = static_cast<unsigned>(this->Seed);

    ProgressAdapter monitor(this);
    const isotet::TetMesh mesh = isotet::generateMesh(complex, criteria, options, &monitor);
    // The core warns through the monitor when a limit or an abort stopped it.
    isotet_vtk::TetMeshToUnstructuredGrid(mesh, tetrahedra);
    isotet_vtk::BoundaryToPolyData(mesh, boundary);
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const isotet::InputError& error)
  {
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
  if (!analysed)
    features->Initialize();
  return 1;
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
  os << indent << "MaxVertices: " << this->MaxVertices << "\n";
  os << indent << "MaxRounds: " << this->MaxRounds << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Optimizer: " << OptimizerName(this->Optimizer) << "\n";
  os << indent << "PerturbSlivers: " << this->PerturbSlivers << "\n";
  os << indent << "GenerateMesh: " << this->GenerateMesh << "\n";
}
