// Samples a scalar array of a vtkDataSet at arbitrary points: the sizing and
// approximation fields handed to the core as isotet::ScalarField.
#ifndef IsoTetFieldProbe_h
#define IsoTetFieldProbe_h

#include "isotet/Mesher.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkAbstractCellLocator;
class vtkDataArray;
class vtkDataSet;
class vtkGenericCell;
class vtkStaticPointLocator;

namespace isotet_vtk
{

/// Inside a cell: the cell value (cell data) or the interpolated point values. Outside
/// every cell (or for a point cloud without cells): the value at the closest point or
/// cell, so the field is defined everywhere the mesher may ask. Not thread-safe: the
/// core calls the fields sequentially.
class FieldProbe
{
public:
  /// Throws std::runtime_error naming `role` if the array has no values, several
  /// components, or a value that is not a positive finite number.
  FieldProbe(vtkDataSet* field, vtkDataArray* values, bool cellValues, const std::string& role);
  ~FieldProbe();

  double operator()(const isotet::Vec3& p);

private:
  double ValueInCell(vtkIdType cellId, const double x[3]);

  vtkSmartPointer<vtkDataSet> Field;
  vtkSmartPointer<vtkDataArray> Values;
  bool CellValues;
  vtkSmartPointer<vtkAbstractCellLocator> Cells;   ///< null when the field has no cells
  vtkSmartPointer<vtkStaticPointLocator> Points;   ///< point-data fallback outside cells
  vtkNew<vtkGenericCell> Cell;
  std::vector<double> Weights;
};

/// Wraps a probe (shared, since std::function copies) as a core scalar field.
isotet::ScalarField MakeScalarField(vtkDataSet* field, vtkDataArray* values, bool cellValues,
  const std::string& role);

} // namespace isotet_vtk

#endif
