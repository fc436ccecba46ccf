#include "IsoTetGather.h"

#include "vtkAppendFilter.h"
#include "vtkAppendPolyData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <vector>

namespace isotet_vtk
{
namespace
{

constexpr int SurfaceTag = 7310;
constexpr int FieldTag = 7311;

/// Every rank sends its piece to rank 0; rank 0 returns the non-empty pieces, its own first.
std::vector<vtkSmartPointer<vtkDataObject>> CollectPieces(
  vtkMultiProcessController* controller, vtkDataObject* local, int tag)
{
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  if (controller->GetLocalProcessId() != 0)
  {
    controller->Send(local, 0, tag);
    return pieces;
  }
  auto keep = [&](vtkSmartPointer<vtkDataObject> piece) {
    auto* data = vtkDataSet::SafeDownCast(piece);
    if (data && data->GetNumberOfPoints() > 0)
      pieces.push_back(piece);
  };
  keep(local);
  for (int rank = 1; rank < controller->GetNumberOfProcesses(); ++rank)
    keep(vtk::TakeSmartPointer(controller->ReceiveDataObject(rank, tag)));
  return pieces;
}

} // namespace

bool IsDistributed(vtkMultiProcessController* controller)
{
  return controller && controller->GetNumberOfProcesses() > 1;
}

vtkSmartPointer<vtkPolyData> GatherSurfaceOnRoot(
  vtkMultiProcessController* controller, vtkPolyData* local)
{
  const auto pieces = CollectPieces(controller, local, SurfaceTag);
  if (controller->GetLocalProcessId() != 0)
    return nullptr;
  if (pieces.empty())
    return vtkSmartPointer<vtkPolyData>::New();
  if (pieces.size() == 1)
    return vtkPolyData::SafeDownCast(pieces.front());
  vtkNew<vtkAppendPolyData> append;
  for (const auto& piece : pieces)
    append->AddInputData(vtkPolyData::SafeDownCast(piece));
  // Pieces repeat the points on their common borders, not always bit for bit (sources
  // compute them per piece, often in float): merge points closer than a millionth of the
  // bounding-box diagonal, and change nothing else.
  vtkNew<vtkCleanPolyData> merge;
  merge->SetInputConnection(append->GetOutputPort());
  merge->ToleranceIsAbsoluteOff();
  merge->SetTolerance(1e-6);
  merge->ConvertLinesToPointsOff();
  merge->ConvertPolysToLinesOff();
  merge->ConvertStripsToPolysOff();
  merge->Update();
  return merge->GetOutput();
}

vtkSmartPointer<vtkDataSet> GatherFieldOnRoot(vtkMultiProcessController* controller, vtkDataSet* local)
{
  const auto pieces = CollectPieces(controller, local, FieldTag);
  if (controller->GetLocalProcessId() != 0)
    return nullptr;
  if (pieces.empty())
    return vtkSmartPointer<vtkDataSet>(local);
  if (pieces.size() == 1)
    return vtkDataSet::SafeDownCast(pieces.front());
  vtkNew<vtkAppendFilter> append;
  for (const auto& piece : pieces)
    append->AddInputData(piece);
  append->Update();
  return vtkSmartPointer<vtkDataSet>(append->GetOutput());
}

} // namespace isotet_vtk
