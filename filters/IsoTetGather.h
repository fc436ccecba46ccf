// Distributed inputs (pvserver / pvbatch with MPI): Delaunay meshing is serial, so the
// pieces of the surface and of the sizing field are collected on rank 0, which meshes.
#ifndef IsoTetGather_h
#define IsoTetGather_h

#include "vtkSmartPointer.h"

class vtkDataSet;
class vtkMultiProcessController;
class vtkPolyData;

namespace isotet_vtk
{

/// True when there is more than one process; then every rank must call the gathers,
/// in the same order, or the run deadlocks.
bool IsDistributed(vtkMultiProcessController* controller);

/// Rank 0: the union of all ranks' pieces, with the points that pieces share merged (a
/// single non-empty piece is returned unchanged). Other ranks: null.
vtkSmartPointer<vtkPolyData> GatherSurfaceOnRoot(
  vtkMultiProcessController* controller, vtkPolyData* local);

/// Rank 0: the pieces of a field appended (or the single non-empty piece). Others: null.
vtkSmartPointer<vtkDataSet> GatherFieldOnRoot(
  vtkMultiProcessController* controller, vtkDataSet* local);

} // namespace isotet_vtk

#endif
