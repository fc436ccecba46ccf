#include "IsoTetFieldProbe.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace isotet_vtk
{

FieldProbe::FieldProbe(
  vtkDataSet* field, vtkDataArray* values, bool cellValues, const std::string& role)
  : Field(field)
  , Values(values)
  , CellValues(cellValues)
{
  const std::string name = values->GetName() ? values->GetName() : "(unnamed)";
  if (values->GetNumberOfTuples() == 0)
    throw std::runtime_error(role + " array '" + name + "' has no values");
  if (values->GetNumberOfComponents() != 1)
    throw std::runtime_error(role + " array '" + name + "' must have one component");
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    const double v = values->GetComponent(i, 0);
    if (!std::isfinite(v) || v <= 0)
      throw std::runtime_error(role + " array '" + name + "' must be positive; value " +
        std::to_string(v) + " at index " + std::to_string(i));
  }
  if (field->GetNumberOfCells() > 0)
  {
    auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    locator->SetDataSet(field);
    locator->BuildLocator();
    this->Cells = locator;
  }
  else if (cellValues)
  {
    throw std::runtime_error(role + " array '" + name + "' is cell data on a dataset without cells");
  }
  if (!cellValues)
  {
    this->Points = vtkSmartPointer<vtkStaticPointLocator>::New();
    this->Points->SetDataSet(field);
    this->Points->BuildLocator();
  }
  this->Weights.resize(std::max(8, field->GetMaxCellSize()));
}

FieldProbe::~FieldProbe() = default;

double FieldProbe::ValueInCell(vtkIdType cellId, const double x[3])
{
  if (this->CellValues)
    return this->Values->GetComponent(cellId, 0);
  this->Field->GetCell(cellId, this->Cell);
  double closest[3], pcoords[3], dist2;
  int subId;
  this->Cell->EvaluatePosition(x, closest, subId, pcoords, dist2, this->Weights.data());
  double value = 0;
  for (vtkIdType i = 0; i < this->Cell->GetNumberOfPoints(); ++i)
    value += this->Weights[i] * this->Values->GetComponent(this->Cell->GetPointId(i), 0);
  return value;
}

double FieldProbe::operator()(const isotet::Vec3& p)
{
  double x[3] = { p[0], p[1], p[2] };
  if (this->Cells)
  {
    int subId;
    double pcoords[3];
    const vtkIdType cellId =
      this->Cells->FindCell(x, 0.0, this->Cell, subId, pcoords, this->Weights.data());
    if (cellId >= 0)
      return this->ValueInCell(cellId, x);
  }
  if (this->Points)
    return this->Values->GetComponent(this->Points->FindClosestPoint(x), 0);
  // Cell values outside every cell: the closest cell's.
  double closest[3], dist2;
  vtkIdType cellId;
  int subId;
  this->Cells->FindClosestPoint(x, closest, this->Cell, cellId, subId, dist2);
  return this->Values->GetComponent(cellId, 0);
}

isotet::ScalarField MakeScalarField(
  vtkDataSet* field, vtkDataArray* values, bool cellValues, const std::string& role)
{
  auto probe = std::make_shared<FieldProbe>(field, values, cellValues, role);
  return [probe](const isotet::Vec3& p) { return (*probe)(p); };
}

} // namespace isotet_vtk
