// Meshes a sphere with vtkIsoTetMesher from an installed IsoTet; prints the tet count and
// succeeds only when the mesh has tetrahedra.
#include <vtkIsoTetMesher.h>
#include <vtkNew.h>
#include <vtkSphereSource.h>
#include <vtkUnstructuredGrid.h>

#include <iostream>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(24);

  vtkNew<vtkIsoTetMesher> mesher;
  mesher->SetInputConnection(sphere->GetOutputPort());
  mesher->SetMaxEdgeLength(0.3);
  mesher->SetOptimizerToNone();
  mesher->PerturbSliversOff();
  mesher->Update();

  const vtkIdType tets = mesher->GetOutput()->GetNumberOfCells();
  std::cout << "isotet-external-app: " << tets << " tets" << std::endl;
  return tets > 0 ? 0 : 1;
}
