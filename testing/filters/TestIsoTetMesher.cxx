// vtkIsoTetMesher: the vtkPolyData -> core conversion, the Surface Features output, error
// handling, and (when the core mesher runs) the Tetrahedra and Boundary outputs.
#include "vtkIsoTetMesher.h"

#include "IsoTetSurfaceConversion.h"
#include "TestShapes.h"

#include "isotet/Mesher.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCleanPolyData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{

/// Records the errors and warnings a filter reports (instead of printing them).
class MessageLog
{
public:
  explicit MessageLog(vtkObject* watched)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long event, void* self, void* text) {
      auto* log = static_cast<MessageLog*>(self);
      (event == vtkCommand::ErrorEvent ? log->Errors : log->Warnings)
        .push_back(text ? static_cast<const char*>(text) : "");
    });
    watched->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    watched->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }

  static bool Contains(const std::vector<std::string>& messages, const std::string& part)
  {
    return std::any_of(messages.begin(), messages.end(),
      [&](const std::string& m) { return m.find(part) != std::string::npos; });
  }
  static std::string Join(const std::vector<std::string>& messages)
  {
    std::ostringstream joined;
    for (const auto& m : messages)
      joined << m << "\n";
    return joined.str();
  }

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

int FieldValue(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? static_cast<int>(array->GetTuple1(0)) : -1000;
}

double FieldNumber(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : -1000;
}

/// A closed cube: vtkCubeSource's faces share no points until merged.
vtkSmartPointer<vtkPolyData> ClosedCube(bool triangulate = true)
{
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkCleanPolyData> clean;
  if (triangulate)
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(cube->GetOutputPort());
    clean->SetInputConnection(triangles->GetOutputPort());
  }
  else
  {
    clean->SetInputConnection(cube->GetOutputPort());
  }
  clean->Update();
  vtkSmartPointer<vtkPolyData> result = clean->GetOutput();
  result->GetPointData()->Initialize(); // drop normals: the filter must not need them
  return result;
}

vtkSmartPointer<vtkPolyData> Sphere(int resolution = 16, double radius = 1.0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetRadius(radius);
  sphere->Update();
  return sphere->GetOutput();
}

/// Counts the cells of each kind in the Surface Features output and checks that each
/// array is -1 exactly on the cells it does not describe.
struct FeatureCells
{
  int vertices = 0, lines = 0, triangles = 0;
  std::set<int> patchIds, creaseIds, featureKinds;
};

FeatureCells InspectFeatures(vtkPolyData* features)
{
  FeatureCells cells;
  vtkDataArray* patch = features->GetCellData()->GetArray("PatchId");
  vtkDataArray* crease = features->GetCellData()->GetArray("CreaseId");
  vtkDataArray* kind = features->GetCellData()->GetArray("FeatureKind");
  EXPECT_TRUE(patch && crease && kind);
  if (!patch || !crease || !kind)
    return cells;
  for (vtkIdType c = 0; c < features->GetNumberOfCells(); ++c)
  {
    const int type = features->GetCellType(c);
    const int p = static_cast<int>(patch->GetTuple1(c));
    const int l = static_cast<int>(crease->GetTuple1(c));
    const int k = static_cast<int>(kind->GetTuple1(c));
    if (type == VTK_VERTEX)
    {
      ++cells.vertices;
      EXPECT_EQ(p, -1);
      EXPECT_EQ(l, -1);
      cells.featureKinds.insert(k);
    }
    else if (type == VTK_POLY_LINE || type == VTK_LINE)
    {
      ++cells.lines;
      EXPECT_EQ(p, -1);
      EXPECT_EQ(k, -1);
      cells.creaseIds.insert(l);
    }
    else
    {
      EXPECT_EQ(type, VTK_TRIANGLE);
      ++cells.triangles;
      EXPECT_EQ(l, -1);
      EXPECT_EQ(k, -1);
      cells.patchIds.insert(p);
    }
  }
  return cells;
}

vtkIdType PointNear(vtkPolyData* surface, double x, double y, double z)
{
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    if (std::abs(p[0] - x) < 1e-9 && std::abs(p[1] - y) < 1e-9 && std::abs(p[2] - z) < 1e-9)
      return i;
  }
  ADD_FAILURE() << "no point at " << x << " " << y << " " << z;
  return -1;
}

/// The cube with its top square (z = 0.5) tagged as one closed polyline.
vtkSmartPointer<vtkPolyData> CubeWithTopCreaseOnly()
{
  auto cube = ClosedCube();
  vtkNew<vtkCellArray> lines;
  const double corners[4][2] = { { -0.5, -0.5 }, { 0.5, -0.5 }, { 0.5, 0.5 }, { -0.5, 0.5 } };
  lines->InsertNextCell(5);
  for (int i = 0; i <= 4; ++i)
    lines->InsertCellPoint(PointNear(cube, corners[i % 4][0], corners[i % 4][1], 0.5));
  cube->SetLines(lines);
  return cube;
}

void AnalyseOnly(vtkIsoTetMesher* mesher, vtkPolyData* input)
{
  mesher->SetInputData(input);
  mesher->SetGenerateMesh(false);
  mesher->Update();
}

} // namespace

TEST(IsoTetMesherFeatures, CubeAtFeatureAngle60Has12Creases8Corners6Patches)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  AnalyseOnly(mesher, ClosedCube());
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  EXPECT_EQ(FieldValue(features, "Creases"), 12);
  EXPECT_EQ(FieldValue(features, "Corners"), 8);
  EXPECT_EQ(FieldValue(features, "Patches"), 6);
  EXPECT_EQ(FieldValue(features, "Darts"), 0);
  EXPECT_EQ(FieldValue(features, "Components"), 1);
  EXPECT_EQ(FieldValue(features, "Subdomains"), 1);
  EXPECT_EQ(FieldValue(features, "Triangles"), 12);
  const FeatureCells cells = InspectFeatures(features);
  EXPECT_EQ(cells.vertices, 8);
  EXPECT_EQ(cells.lines, 12);
  EXPECT_EQ(cells.triangles, 12);
  EXPECT_EQ(cells.patchIds, (std::set<int>{ 0, 1, 2, 3, 4, 5 }));
  EXPECT_EQ(cells.creaseIds.size(), 12u);
  EXPECT_EQ(cells.featureKinds, (std::set<int>{ 0 }));
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(mesher->GetBoundaryOutput()->GetNumberOfCells(), 0);
}

TEST(IsoTetMesherFeatures, FeatureAngleAboveTheCubesDihedralFindsNoCreases)
{
  vtkNew<vtkIsoTetMesher> mesher;
  mesher->SetFeatureAngle(100);
  AnalyseOnly(mesher, ClosedCube());
  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  EXPECT_EQ(FieldValue(features, "Creases"), 0);
  EXPECT_EQ(FieldValue(features, "Corners"), 0);
  EXPECT_EQ(FieldValue(features, "Patches"), 1);
}

TEST(IsoTetMesherFeatures, SphereHasOnePatchAndNoCreases)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  auto sphere = Sphere();
  AnalyseOnly(mesher, sphere);
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  EXPECT_EQ(FieldValue(features, "Creases"), 0);
  EXPECT_EQ(FieldValue(features, "Patches"), 1);
  EXPECT_EQ(FieldValue(features, "Corners"), 0);
  EXPECT_EQ(FieldValue(features, "Points"), sphere->GetNumberOfPoints());
  EXPECT_EQ(FieldValue(features, "Triangles"), sphere->GetNumberOfPolys());
  const FeatureCells cells = InspectFeatures(features);
  EXPECT_EQ(cells.lines + cells.vertices, 0);
}

TEST(IsoTetMesherFeatures, PolylineCellsReplaceFeatureAngleDetection)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  AnalyseOnly(mesher, CubeWithTopCreaseOnly());
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  // Only the tagged top square is sharp: one closed crease, no corners, top vs the rest.
  EXPECT_EQ(FieldValue(features, "Creases"), 1);
  EXPECT_EQ(FieldValue(features, "Corners"), 0);
  EXPECT_EQ(FieldValue(features, "Patches"), 2);
}

TEST(IsoTetMesherFeatures, PointArraySelectionMarksCusps)
{
  auto cube = CubeWithTopCreaseOnly();
  vtkNew<vtkIntArray> flags;
  flags->SetName("Cusp");
  flags->SetNumberOfTuples(cube->GetNumberOfPoints());
  flags->FillValue(0);
  flags->SetValue(PointNear(cube, 0.5, 0.5, 0.5), 1);
  cube->GetPointData()->AddArray(flags);

  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Cusp");
  AnalyseOnly(mesher, cube);
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  EXPECT_EQ(FieldValue(features, "Cusps"), 1);
  EXPECT_EQ(FieldValue(features, "Creases"), 1);
  EXPECT_EQ(InspectFeatures(features).featureKinds, (std::set<int>{ 3 }));
}

TEST(IsoTetMesherFeatures, CellArraySelectionGivesPatches)
{
  auto sphere = Sphere();
  vtkNew<vtkIntArray> patches;
  patches->SetName("Region");
  patches->SetNumberOfTuples(sphere->GetNumberOfCells());
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    double bounds[6];
    sphere->GetCellBounds(c, bounds);
    patches->SetValue(c, bounds[4] + bounds[5] > 0 ? 1 : 0);
  }
  sphere->GetCellData()->AddArray(patches);

  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Region");
  AnalyseOnly(mesher, sphere);
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "Patches"), 2);
}

TEST(IsoTetMesherConversion, QuadsAreTriangulatedWithAWarning)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  AnalyseOnly(mesher, ClosedCube(/*triangulate=*/false));
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  EXPECT_TRUE(MessageLog::Contains(log.Warnings, "Triangulated 6 non-triangle polygon"))
    << MessageLog::Join(log.Warnings);
  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  EXPECT_EQ(FieldValue(features, "Triangles"), 12);
  EXPECT_EQ(FieldValue(features, "Creases"), 12);
  EXPECT_EQ(FieldValue(features, "Patches"), 6);
}

/// The prism over a polygon (counterclockwise seen from where `offset` points), swept by
/// `offset`: its two caps are single polygons, its sides quads.
vtkSmartPointer<vtkPolyData> PrismOver(const std::vector<std::array<double, 3>>& outline, const double offset[3])
{
  const auto n = static_cast<vtkIdType>(outline.size());
  vtkNew<vtkPoints> points;
  for (double h : { 0.0, 1.0 })
    for (const auto& p : outline)
      points->InsertNextPoint(p[0] + h * offset[0], p[1] + h * offset[1], p[2] + h * offset[2]);
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> bottom, top; // the bottom cap reversed, to face away from the top
  for (vtkIdType i = 0; i < n; ++i)
  {
    bottom.push_back(n - 1 - i);
    top.push_back(n + i);
  }
  polys->InsertNextCell(n, bottom.data());
  polys->InsertNextCell(n, top.data());
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType j = (i + 1) % n;
    const vtkIdType side[4] = { i, j, j + n, i + n };
    polys->InsertNextCell(4, side);
  }
  auto prism = vtkSmartPointer<vtkPolyData>::New();
  prism->SetPoints(points);
  prism->SetPolys(polys);
  return prism;
}

/// An L-shaped prism whose caps are single hexagons, listed from a vertex where a
/// triangle fan would leave the polygon (and overlap the cap's other triangles).
vtkSmartPointer<vtkPolyData> LPrismWithHexagonCaps()
{
  const double up[3] = { 0, 0, 1 };
  return PrismOver({ { 0, 2, 0 }, { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 1, 1, 0 }, { 1, 2, 0 } }, up);
}

TEST(IsoTetMesherConversion, NonConvexPolygonsAreEarClippedNotFanned)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  AnalyseOnly(mesher, LPrismWithHexagonCaps());
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  EXPECT_TRUE(MessageLog::Contains(log.Warnings, "Triangulated 8 non-triangle polygon"))
    << MessageLog::Join(log.Warnings);
  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  EXPECT_EQ(FieldValue(features, "Triangles"), 2 * 4 + 6 * 2);
  EXPECT_EQ(FieldValue(features, "Patches"), 8);
  EXPECT_EQ(FieldValue(features, "Corners"), 12);
  EXPECT_EQ(FieldValue(features, "Creases"), 18);
}

/// A prism over a planar pentagon of CGAL's double-torus example (Data/data/meshes),
/// whose reflex corner is nearly straight and next to a short edge: VTK's ear cut
/// gives it a triangle of the wrong orientation, which folds the cap onto itself.
vtkSmartPointer<vtkPolyData> PrismOverANearlyConvexPentagon()
{
  const double offset[3] = { 0.5 * 0.6376764911010776, 0.5 * 0.5074883623210001, 0.5 * 0.5795034553872535 };
  return PrismOver({ { -2.08027, 1.27659, 2.23891 }, { -1.89394, 0.627623, 2.6022 }, { -1.32934, 0.452132, 2.1346 },
                     { -1.35435, 0.467997, 2.14823 }, { -1.90141, 1.221, 2.09078 } },
    offset);
}

TEST(IsoTetMesherConversion, EachPolygonsTrianglesCoverItWithItsOrientation)
{
  // Converted directly: each cap's three triangles must face the cap's way and add up
  // to its area (a folded triangulation has a triangle facing the other way).
  using namespace isotet; // Vec3's operators
  vtkSmartPointer<vtkPolyData> prism = PrismOverANearlyConvexPentagon();
  isotet_vtk::SurfaceConversionReport report;
  const isotet::SurfaceInput input =
    isotet_vtk::SurfaceInputFromPolyData(prism, nullptr, nullptr, 60, report);
  ASSERT_EQ(input.faces.size(), 2u * 3 + 5 * 2);
  EXPECT_EQ(report.triangulatedPolygons, 7);
  auto areaVector = [&](const std::vector<int>& f) {
    const isotet::Vec3 a = input.points[f[0]], b = input.points[f[1]], c = input.points[f[2]];
    return 0.5 * isotet::cross(b - a, c - a);
  };
  for (int cap = 0; cap < 2; ++cap)
  {
    isotet::Vec3 total{ 0, 0, 0 };
    for (int t = 3 * cap; t < 3 * cap + 3; ++t)
      total = total + areaVector(input.faces[t]);
    const isotet::Vec3 capNormal = (1 / isotet::norm(total)) * total;
    double sum = 0;
    for (int t = 3 * cap; t < 3 * cap + 3; ++t)
    {
      const isotet::Vec3 area = areaVector(input.faces[t]);
      EXPECT_GT(isotet::dot(area, capNormal), 0) << "cap " << cap << ", triangle " << t << " is flipped";
      sum += isotet::norm(area);
    }
    EXPECT_NEAR(sum, isotet::norm(total), 1e-9) << "cap " << cap << "'s triangles overlap";
  }
  // And the filter meshes it.
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  AnalyseOnly(mesher, prism);
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
}

TEST(IsoTetMesherConversion, TriangleStripsAreTriangulatedWithAWarning)
{
  auto sphere = Sphere();
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(sphere);
  stripper->Update();
  ASSERT_GT(stripper->GetOutput()->GetNumberOfStrips(), 0);

  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  AnalyseOnly(mesher, stripper->GetOutput());
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  EXPECT_TRUE(MessageLog::Contains(log.Warnings, "triangle strip"))
    << MessageLog::Join(log.Warnings);
  EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "Triangles"), sphere->GetNumberOfPolys());
  EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "Patches"), 1);
}

TEST(IsoTetMesherErrors, OpenSurfaceIsAnErrorWithEmptyOutputs)
{
  vtkNew<vtkPlaneSource> plane;
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputConnection(triangles->GetOutputPort());
  mesher->Update();
  ASSERT_EQ(log.Errors.size(), 1u) << MessageLog::Join(log.Errors);
  EXPECT_TRUE(MessageLog::Contains(log.Errors, "Invalid input surface: open surface"))
    << log.Errors[0];
  EXPECT_TRUE(MessageLog::Contains(log.Errors,
    "; turn on Repair Input (isotet-mesh --repair) to let IsoTet fix this\n"))
    << log.Errors[0];
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(mesher->GetBoundaryOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(mesher->GetSurfaceFeaturesOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(mesher->GetSurfaceFeaturesOutput()->GetNumberOfPoints(), 0);
}

TEST(IsoTetMesherErrors, EmptyInputIsAnError)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputData(empty);
  mesher->Update();
  EXPECT_EQ(log.Errors.size(), 1u) << MessageLog::Join(log.Errors);
  EXPECT_EQ(mesher->GetSurfaceFeaturesOutput()->GetNumberOfCells(), 0);
}

TEST(IsoTetMesherErrors, RecoversOnTheNextValidInput)
{
  vtkNew<vtkPlaneSource> plane;
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetGenerateMesh(false);
  mesher->SetInputConnection(plane->GetOutputPort());
  mesher->Update();
  EXPECT_EQ(log.Errors.size(), 1u);
  mesher->SetInputData(Sphere());
  mesher->Update();
  EXPECT_EQ(log.Errors.size(), 1u) << MessageLog::Join(log.Errors);
  EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "Patches"), 1);
}

TEST(IsoTetMesherErrors, NonPositiveSizingFieldIsAnErrorButFeaturesRemain)
{
  vtkNew<vtkImageData> field;
  field->SetDimensions(3, 3, 3);
  field->SetOrigin(-1.5, -1.5, -1.5);
  field->SetSpacing(1.5, 1.5, 1.5);
  vtkNew<vtkDoubleArray> size;
  size->SetName("size");
  size->SetNumberOfTuples(27);
  size->FillValue(0.2);
  size->SetValue(13, 0.0);
  field->GetPointData()->AddArray(size);

  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputData(0, Sphere());
  mesher->SetInputData(1, field);
  mesher->SetSizingArrayName("size");
  mesher->Update();
  ASSERT_EQ(log.Errors.size(), 1u) << MessageLog::Join(log.Errors);
  EXPECT_TRUE(MessageLog::Contains(log.Errors, "Meshing failed: Sizing field array 'size' must be positive"))
    << log.Errors[0];
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "Patches"), 1);
}

TEST(IsoTetMesherErrors, UnknownSizingArrayIsAnError)
{
  vtkNew<vtkImageData> field;
  field->SetDimensions(2, 2, 2);
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputData(0, Sphere());
  mesher->SetInputData(1, field);
  mesher->SetSizingArrayName("nothing");
  mesher->Update();
  ASSERT_EQ(log.Errors.size(), 1u) << MessageLog::Join(log.Errors);
  EXPECT_TRUE(MessageLog::Contains(log.Errors, "Sizing field has no point or cell array named 'nothing'"))
    << log.Errors[0];
}

TEST(IsoTetMesherProperties, SettersClampToTheirRanges)
{
  vtkNew<vtkIsoTetMesher> mesher;
  mesher->SetFeatureAngle(500);
  EXPECT_EQ(mesher->GetFeatureAngle(), 180);
  mesher->SetMaxEdgeLength(-3);
  EXPECT_EQ(mesher->GetMaxEdgeLength(), 0); // automatic
  mesher->SetOptimizer(7);
  EXPECT_EQ(mesher->GetOptimizer(), vtkIsoTetMesher::OPTIMIZER_LLOYD);
  mesher->SetTetShapeBound(0.1);
  EXPECT_EQ(mesher->GetTetShapeBound(), 1);
  mesher->SetOptimizationIterations(500);
  EXPECT_EQ(mesher->GetOptimizationIterations(), 100);
  mesher->SetFinalOptimizationIterations(-1);
  EXPECT_EQ(mesher->GetFinalOptimizationIterations(), 0);
  mesher->SetSizingGradation(0);
  EXPECT_EQ(mesher->GetSizingGradation(), 0.1);
  mesher->SetSliverBound(90);
  EXPECT_EQ(mesher->GetSliverBound(), 60);
  mesher->SetMaxPerturbationRounds(5000);
  EXPECT_EQ(mesher->GetMaxPerturbationRounds(), 1000);
  mesher->SetLockingInterval(30, 120);
  EXPECT_EQ(mesher->GetLockingInterval()[0], 30);
  EXPECT_EQ(mesher->GetLockingInterval()[1], 120);
  std::ostringstream printed;
  mesher->Print(printed);
  EXPECT_NE(printed.str().find("MaxEdgeLength: 0 (automatic)"), std::string::npos);
  EXPECT_NE(printed.str().find("Optimizer: Lloyd"), std::string::npos);
  for (const char* line : { "OptimizationIterations: 100", "FinalOptimizationIterations: 0",
         "LockingInterval: 30 120", "SizingGradation: 0.1", "SliverBound: 60",
         "MaxPerturbationRounds: 1000" })
    EXPECT_NE(printed.str().find(line), std::string::npos) << line << "\n" << printed.str();
}

TEST(IsoTetMesherProperties, DefaultsAreTheCoresMeshOptions)
{
  const isotet::MeshOptions core;
  vtkNew<vtkIsoTetMesher> mesher;
  EXPECT_EQ(mesher->GetOptimizer(), vtkIsoTetMesher::OPTIMIZER_NATURAL_ODT);
  EXPECT_EQ(core.optimizer, isotet::Optimizer::NaturalODT);
  EXPECT_TRUE(mesher->GetPerturbSlivers());
  EXPECT_EQ(mesher->GetPerturbSlivers(), core.perturbSlivers);
  EXPECT_EQ(mesher->GetOptimizationIterations(), core.optimizationIterations);
  EXPECT_EQ(mesher->GetFinalOptimizationIterations(), core.finalOptimizationIterations);
  EXPECT_EQ(mesher->GetLockingInterval()[0], core.lockingMin);
  EXPECT_EQ(mesher->GetLockingInterval()[1], core.lockingMax);
  EXPECT_EQ(mesher->GetSizingGradation(), core.sizingGradation);
  EXPECT_EQ(mesher->GetSliverBound(), core.sliverBound);
  EXPECT_EQ(mesher->GetMaxPerturbationRounds(), core.maxPerturbationRounds);
  EXPECT_EQ(mesher->GetMaxVertices(), core.maxVertices);
  EXPECT_EQ(mesher->GetMaxRounds(), core.maxRounds);
  EXPECT_EQ(mesher->GetSeed(), static_cast<int>(core.seed));
}

namespace
{
/// The default_values of the XML property `name` (in its start tag), or nothing.
std::vector<double> XmlDefaults(const std::string& xml, const std::string& name)
{
  const size_t at = xml.find("name=\"" + name + "\"");
  if (at == std::string::npos)
    return {};
  const size_t tagEnd = xml.find('>', at);
  const std::string key = "default_values=\"";
  const size_t values = xml.find(key, at);
  if (values == std::string::npos || values > tagEnd)
    return {};
  std::istringstream text(xml.substr(values + key.size(), xml.find('"', values + key.size()) -
      values - key.size()));
  std::vector<double> result;
  for (double v; text >> v;)
    result.push_back(v);
  return result;
}
} // namespace

TEST(IsoTetMesherProperties, ParaViewXmlDefaultsAreTheFiltersDefaults)
{
  std::ifstream file(ISOTET_XML_FILE);
  ASSERT_TRUE(file) << ISOTET_XML_FILE;
  const std::string xml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  vtkNew<vtkIsoTetMesher> m;
  using Values = std::vector<double>;
  const std::map<std::string, Values> filter = {
    { "MaxEdgeLength", { m->GetMaxEdgeLength() } },
    { "ApproximationError", { m->GetApproximationError() } },
    { "FacetShapeBound", { m->GetFacetShapeBound() } },
    { "TetShapeBound", { m->GetTetShapeBound() } },
    { "PreserveTopology", { double(m->GetPreserveTopology()) } },
    { "ManifoldBoundary", { double(m->GetManifoldBoundary()) } },
    { "FeatureAngle", { m->GetFeatureAngle() } },
    { "Optimizer", { double(m->GetOptimizer()) } },
    { "OptimizationIterations", { double(m->GetOptimizationIterations()) } },
    { "FinalOptimizationIterations", { double(m->GetFinalOptimizationIterations()) } },
    { "LockingInterval", { m->GetLockingInterval()[0], m->GetLockingInterval()[1] } },
    { "SizingGradation", { m->GetSizingGradation() } },
    { "PerturbSlivers", { double(m->GetPerturbSlivers()) } },
    { "SliverBound", { m->GetSliverBound() } },
    { "MaxPerturbationRounds", { double(m->GetMaxPerturbationRounds()) } },
    { "MaxVertices", { double(m->GetMaxVertices()) } },
    { "MaxRounds", { double(m->GetMaxRounds()) } },
    { "Seed", { double(m->GetSeed()) } },
    { "GenerateMesh", { double(m->GetGenerateMesh()) } },
    { "RepairInput", { double(m->GetRepairInput()) } },
    { "RepairTolerance", { m->GetRepairTolerance() } },
    { "MaxHoleEdges", { double(m->GetMaxHoleEdges()) } },
  };
  for (const auto& [name, values] : filter)
    EXPECT_EQ(XmlDefaults(xml, name), values) << name;
}

TEST(IsoTetMesherErrors, InvalidLockingIntervalIsAnErrorButFeaturesRemain)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double invalid[][2] = { { 95, 45 }, { 45, 45 }, { -1, 95 }, { 45, 181 }, { nan, 95 } };
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputData(Sphere());
  mesher->SetMaxEdgeLength(0.3);
  mesher->SetOptimizerToNone();
  mesher->SetPerturbSlivers(false);
  size_t errors = 0;
  for (const auto& interval : invalid)
  {
    SCOPED_TRACE(std::to_string(interval[0]) + " " + std::to_string(interval[1]));
    mesher->SetLockingInterval(interval[0], interval[1]);
    mesher->Update();
    ASSERT_EQ(log.Errors.size(), ++errors) << MessageLog::Join(log.Errors);
    EXPECT_NE(log.Errors.back().find("LockingInterval"), std::string::npos) << log.Errors.back();
    EXPECT_NE(log.Errors.back().find("0 <= min < max <= 180"), std::string::npos)
      << log.Errors.back();
    EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(mesher->GetBoundaryOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "Patches"), 1);
  }
  // Analysis only never needs the interval.
  mesher->SetGenerateMesh(false);
  mesher->Update();
  EXPECT_EQ(log.Errors.size(), errors) << MessageLog::Join(log.Errors);
  // A valid interval again: meshing recovers.
  mesher->SetGenerateMesh(true);
  mesher->SetLockingInterval(0, 180);
  mesher->Update();
  EXPECT_EQ(log.Errors.size(), errors) << MessageLog::Join(log.Errors);
  EXPECT_GT(mesher->GetOutput()->GetNumberOfCells(), 0);
}

// Meshing proper: needs a working core mesher.
TEST(IsoTetMesherMesh, SphereGivesTetrahedraWithQualityArraysAndBoundary)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputData(Sphere(24));
  mesher->SetMaxEdgeLength(0.3);
  mesher->SetOptimizerToNone();
  mesher->SetPerturbSlivers(false);
  mesher->Update();
  ASSERT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);

  vtkUnstructuredGrid* tets = mesher->GetOutput();
  ASSERT_GT(tets->GetNumberOfCells(), 0);
  for (vtkIdType c = 0; c < tets->GetNumberOfCells(); ++c)
    ASSERT_EQ(tets->GetCellType(c), VTK_TETRA);
  const vtkIdType numTets = tets->GetNumberOfCells();
  for (const char* name : { "SubdomainId", "MinDihedralAngle", "MaxDihedralAngle", "RadiusEdgeRatio" })
  {
    vtkDataArray* array = tets->GetCellData()->GetArray(name);
    ASSERT_TRUE(array) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), numTets) << name;
  }
  for (const char* name : { "Dimension", "FeatureIndex" })
  {
    vtkDataArray* array = tets->GetPointData()->GetArray(name);
    ASSERT_TRUE(array) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), tets->GetNumberOfPoints()) << name;
  }
  double range[2];
  tets->GetCellData()->GetArray("MinDihedralAngle")->GetRange(range);
  EXPECT_GT(range[0], 0.0);
  tets->GetCellData()->GetArray("SubdomainId")->GetRange(range);
  EXPECT_EQ(range[0], 1);
  EXPECT_EQ(range[1], 1);
  EXPECT_TRUE(tets->GetFieldData()->GetArray("Rounds"));
  EXPECT_TRUE(tets->GetFieldData()->GetArray("SecondsRefinement"));

  // Every point lies within the sphere (up to the approximation error); volume near 4/3 pi.
  double volume = 0;
  for (vtkIdType c = 0; c < numTets; ++c)
  {
    double p[4][3];
    for (int k = 0; k < 4; ++k)
      tets->GetPoint(tets->GetCell(c)->GetPointId(k), p[k]);
    double u[3], v[3], w[3];
    for (int i = 0; i < 3; ++i)
    {
      u[i] = p[1][i] - p[0][i];
      v[i] = p[2][i] - p[0][i];
      w[i] = p[3][i] - p[0][i];
    }
    const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
      u[2] * (v[0] * w[1] - v[1] * w[0]);
    EXPECT_GT(det, 0.0) << "tet " << c << " is not positively oriented for VTK";
    volume += det / 6;
  }
  EXPECT_NEAR(volume, 4.0 / 3.0 * std::acos(-1.0), 0.15);

  vtkPolyData* boundary = mesher->GetBoundaryOutput();
  EXPECT_GT(boundary->GetNumberOfPolys(), 0);
  ASSERT_TRUE(boundary->GetCellData()->GetArray("PatchId"));
  EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "Patches"), 1);
}

TEST(IsoTetMesherMesh, SizingFieldRefinesBeyondTheConstant)
{
  auto sphere = Sphere(24);
  vtkNew<vtkImageData> field;
  field->SetDimensions(2, 2, 2);
  field->SetOrigin(-2, -2, -2);
  field->SetSpacing(4, 4, 4);
  vtkNew<vtkDoubleArray> size;
  size->SetName("size");
  size->SetNumberOfTuples(8);
  size->FillValue(0.25);
  field->GetPointData()->AddArray(size);

  auto run = [&](bool withField) {
    vtkNew<vtkIsoTetMesher> mesher;
    mesher->SetInputData(0, sphere);
    if (withField)
    {
      mesher->SetInputData(1, field);
      mesher->SetSizingArrayName("size");
    }
    mesher->SetMaxEdgeLength(0.6);
    mesher->SetOptimizerToNone();
    mesher->SetPerturbSlivers(false);
    mesher->Update();
    return mesher->GetOutput()->GetNumberOfPoints();
  };
  const vtkIdType coarse = run(false);
  const vtkIdType fine = run(true);
  EXPECT_GT(coarse, 0);
  EXPECT_GT(fine, 2 * coarse);
}

TEST(IsoTetMesherMesh, ReportsProgressWithPhaseNames)
{
  vtkNew<vtkIsoTetMesher> mesher;
  std::vector<std::string> texts;
  std::vector<double> fractions;
  vtkNew<vtkCallbackCommand> onProgress;
  struct Record
  {
    vtkIsoTetMesher* mesher;
    std::vector<std::string>* texts;
    std::vector<double>* fractions;
  } record{ mesher, &texts, &fractions };
  onProgress->SetClientData(&record);
  onProgress->SetCallback([](vtkObject*, unsigned long, void* data, void* progress) {
    auto* r = static_cast<Record*>(data);
    r->texts->push_back(r->mesher->GetProgressText() ? r->mesher->GetProgressText() : "");
    r->fractions->push_back(*static_cast<double*>(progress));
  });
  mesher->AddObserver(vtkCommand::ProgressEvent, onProgress);
  mesher->SetInputData(Sphere(24));
  mesher->SetMaxEdgeLength(0.3);
  mesher->SetOptimizerToNone();
  mesher->SetPerturbSlivers(false);
  mesher->Update();
  ASSERT_GT(mesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_TRUE(MessageLog::Contains(texts, "IsoTet: analysing"));
  EXPECT_TRUE(MessageLog::Contains(texts, "IsoTet: refinement, round "));
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);
}

TEST(IsoTetMesherMesh, AnOverLimitEstimateWarnsBeforeMeshingProgress)
{
  // Warnings and progress texts in the order they come.
  vtkNew<vtkIsoTetMesher> mesher;
  std::vector<std::string> events;
  struct Record
  {
    vtkIsoTetMesher* mesher;
    std::vector<std::string>* events;
  } record{ mesher, &events };
  vtkNew<vtkCallbackCommand> onEvent;
  onEvent->SetClientData(&record);
  onEvent->SetCallback([](vtkObject*, unsigned long event, void* data, void* text) {
    auto* r = static_cast<Record*>(data);
    if (event == vtkCommand::WarningEvent)
      r->events->push_back(std::string("warning: ") + static_cast<const char*>(text));
    else if (r->mesher->GetProgressText())
      r->events->push_back(std::string("progress: ") + r->mesher->GetProgressText());
  });
  mesher->AddObserver(vtkCommand::ProgressEvent, onEvent);
  mesher->AddObserver(vtkCommand::WarningEvent, onEvent);
  mesher->SetInputData(Sphere(24));
  mesher->SetMaxEdgeLength(0.1);
  mesher->SetMaxVertices(300);
  mesher->SetOptimizerToNone();
  mesher->SetPerturbSlivers(false);
  mesher->Update();
  const auto warning = std::find_if(events.begin(), events.end(),
    [](const std::string& e) { return e.find("MaxVertices 300") != std::string::npos; });
  const auto meshing = std::find_if(events.begin(), events.end(),
    [](const std::string& e) { return e.rfind("progress: IsoTet: initialization", 0) == 0; });
  ASSERT_NE(warning, events.end()) << MessageLog::Join(events);
  ASSERT_NE(meshing, events.end()) << MessageLog::Join(events);
  EXPECT_LT(warning - events.begin(), meshing - events.begin()) << MessageLog::Join(events);
  // The estimate is in the filter and in both outputs' field data.
  EXPECT_GT(mesher->GetEstimatedVertices(), 300);
  EXPECT_GT(mesher->GetEstimatedTets(), mesher->GetEstimatedVertices());
  vtkDataArray* onMesh = mesher->GetOutput()->GetFieldData()->GetArray("EstimatedVertices");
  vtkDataArray* onFeatures =
    mesher->GetSurfaceFeaturesOutput()->GetFieldData()->GetArray("EstimatedVertices");
  ASSERT_TRUE(onMesh && onFeatures);
  EXPECT_EQ(onMesh->GetTuple1(0), mesher->GetEstimatedVertices());
  EXPECT_EQ(onFeatures->GetTuple1(0), mesher->GetEstimatedVertices());
}

TEST(IsoTetMesherMesh, AnalysisAloneCarriesTheEstimate)
{
  vtkNew<vtkIsoTetMesher> mesher;
  mesher->SetInputData(Sphere(24));
  mesher->SetMaxEdgeLength(0.2);
  mesher->SetGenerateMesh(false);
  mesher->Update();
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
  vtkFieldData* fields = mesher->GetSurfaceFeaturesOutput()->GetFieldData();
  ASSERT_TRUE(fields->GetArray("EstimatedTets"));
  EXPECT_GT(fields->GetArray("EstimatedVertices")->GetTuple1(0), 100);
  EXPECT_GT(fields->GetArray("EstimatedSeconds")->GetTuple1(0), 0);
  EXPECT_GT(fields->GetArray("EstimatedMegabytes")->GetTuple1(0), 0);
  EXPECT_EQ(fields->GetArray("EstimatedTets")->GetTuple1(0), mesher->GetEstimatedTets());
}

TEST(IsoTetMesherMesh, AbortAfterTheFirstRoundStopsWithoutCrashing)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  vtkNew<vtkCallbackCommand> abortAfterFirstRound;
  abortAfterFirstRound->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
    auto* filter = static_cast<vtkIsoTetMesher*>(caller);
    const char* text = filter->GetProgressText();
    if (text && std::string(text).find(", round ") != std::string::npos)
      filter->SetAbortExecute(1);
  });
  mesher->AddObserver(vtkCommand::ProgressEvent, abortAfterFirstRound);
  mesher->SetInputData(Sphere(24));
  mesher->SetMaxEdgeLength(0.05); // would take long without the abort
  mesher->SetOptimizerToNone();
  mesher->SetPerturbSlivers(false);
  const auto start = std::chrono::steady_clock::now();
  mesher->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  EXPECT_LT(seconds, 20.0);
  // The aborted run must not have refined to the requested size.
  EXPECT_LT(mesher->GetOutput()->GetNumberOfPoints(), 20000);
}

TEST(IsoTetMesherMesh, RefinementOnlyOptionsStillMeshAndReportEveryStatistic)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputData(Sphere(24));
  mesher->SetMaxEdgeLength(0.3);
  mesher->SetOptimizerToNone();
  mesher->SetOptimizationIterations(0);
  mesher->SetFinalOptimizationIterations(0);
  mesher->SetPerturbSlivers(false);
  mesher->Update();
  ASSERT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  vtkUnstructuredGrid* tets = mesher->GetOutput();
  ASSERT_GT(tets->GetNumberOfCells(), 0);
  for (const char* name : { "OptimizationPasses", "VerticesMoved", "LockedFraction",
         "SliversFound", "SliversRemoved", "SliversLeft", "PerturbationMoves", "DroppedTets",
         "SecondsOptimization", "SecondsPerturbation" })
  {
    vtkDataArray* array = tets->GetFieldData()->GetArray(name);
    ASSERT_TRUE(array) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), 1) << name;
  }
  EXPECT_EQ(FieldValue(tets, "OptimizationPasses"), 0);
  EXPECT_EQ(FieldValue(tets, "VerticesMoved"), 0);
  EXPECT_EQ(FieldValue(tets, "PerturbationMoves"), 0);
  EXPECT_EQ(FieldValue(tets, "SliversRemoved"), 0);
}

// Optimization and perturbation: need the core's optimizer and sliver perturbation.

namespace
{
/// The Tetrahedra output of the sphere meshed at edge length 0.3 with `configure` applied.
vtkSmartPointer<vtkUnstructuredGrid> MeshSphere(
  const std::function<void(vtkIsoTetMesher*)>& configure, std::vector<std::string>* progress = nullptr)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(progress);
  onProgress->SetCallback([](vtkObject* caller, unsigned long, void* texts, void*) {
    const char* text = static_cast<vtkIsoTetMesher*>(caller)->GetProgressText();
    static_cast<std::vector<std::string>*>(texts)->push_back(text ? text : "");
  });
  if (progress)
    mesher->AddObserver(vtkCommand::ProgressEvent, onProgress);
  mesher->SetInputData(Sphere(24));
  mesher->SetMaxEdgeLength(0.3);
  configure(mesher);
  mesher->Update();
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  vtkSmartPointer<vtkUnstructuredGrid> result = mesher->GetOutput();
  EXPECT_GT(result->GetNumberOfCells(), 0);
  return result;
}
} // namespace

TEST(IsoTetMesherOptimization, DefaultsOptimizeAndPerturbWithPhaseNames)
{
  std::vector<std::string> texts;
  auto tets = MeshSphere([](vtkIsoTetMesher*) {}, &texts);
  EXPECT_GE(FieldValue(tets, "OptimizationPasses"), 1);
  EXPECT_GE(FieldValue(tets, "SliversFound"), 0);
  EXPECT_LE(FieldValue(tets, "SliversLeft"), FieldValue(tets, "SliversFound"));
  EXPECT_TRUE(MessageLog::Contains(texts, "IsoTet: optimization")) << MessageLog::Join(texts);
  EXPECT_TRUE(MessageLog::Contains(texts, "IsoTet: perturbation")) << MessageLog::Join(texts);
}

TEST(IsoTetMesherOptimization, IterationCountsReachTheCore)
{
  auto none = MeshSphere([](vtkIsoTetMesher* m) {
    m->SetOptimizerToNaturalODT();
    m->SetOptimizationIterations(0);
    m->SetFinalOptimizationIterations(0);
    m->SetPerturbSlivers(false);
  });
  EXPECT_EQ(FieldValue(none, "OptimizationPasses"), 0);
  EXPECT_EQ(FieldValue(none, "VerticesMoved"), 0);
  auto two = MeshSphere([](vtkIsoTetMesher* m) {
    m->SetOptimizerToNaturalODT();
    m->SetOptimizationIterations(0);
    m->SetFinalOptimizationIterations(2);
    m->SetPerturbSlivers(false);
  });
  // No interleaved passes: every pass is a final one.
  EXPECT_GE(FieldValue(two, "OptimizationPasses"), 1);
}

TEST(IsoTetMesherOptimization, LockingIntervalReachesTheCore)
{
  auto lockingInterval = [](double low, double high) {
    return [=](vtkIsoTetMesher* m) {
      m->SetOptimizerToNaturalODT();
      m->SetOptimizationIterations(0);
      m->SetFinalOptimizationIterations(1);
      m->SetPerturbSlivers(false);
      m->SetLockingInterval(low, high);
    };
  };
  // Every tet is excellent in [0, 180]: every vertex locks.
  EXPECT_EQ(FieldNumber(MeshSphere(lockingInterval(0, 180)), "LockedFraction"), 1.0);
  // The upper bound reaches the core too: none is excellent in [0, 0.001], some are in
  // [0, 120]. (Not none locked: a vertex whose move was refused in the first final pass
  // stays locked in the next, after refinement, unless a vertex was inserted next to it.)
  const double none = FieldNumber(MeshSphere(lockingInterval(0, 0.001)), "LockedFraction");
  const double some = FieldNumber(MeshSphere(lockingInterval(0, 120)), "LockedFraction");
  EXPECT_LT(none, some);
  EXPECT_LT(none, 0.5);
}

TEST(IsoTetMesherOptimization, PerturbationOptionsReachTheCore)
{
  auto noRounds = MeshSphere([](vtkIsoTetMesher* m) {
    m->SetOptimizerToNone();
    m->SetPerturbSlivers(true);
    m->SetMaxPerturbationRounds(0);
  });
  EXPECT_EQ(FieldValue(noRounds, "PerturbationMoves"), 0);
  EXPECT_EQ(FieldValue(noRounds, "SliversRemoved"), 0);
  // No dihedral angle is under 0 degrees: no slivers.
  auto noBound = MeshSphere([](vtkIsoTetMesher* m) {
    m->SetOptimizerToNone();
    m->SetPerturbSlivers(true);
    m->SetSliverBound(0);
  });
  EXPECT_EQ(FieldValue(noBound, "SliversFound"), 0);
  EXPECT_EQ(FieldValue(noBound, "PerturbationMoves"), 0);
}

namespace
{

/// Two unit cubes overlapping by 0.7 along each axis, each closed and outward (faces of
/// 2 x 2 squares), no lines: together they self-intersect. The union's volume is
/// 2 - 0.7^3. (Cubes of one square per face make a union whose refinement stalls: see
/// the report of issue 12.)
vtkSmartPointer<vtkPolyData> OverlappingCubes()
{
  isotet::SurfaceInput both = isotet::shapes::cube(1.0, { 0, 0, 0 }, 2);
  isotet::shapes::append(both, isotet::shapes::cube(1.0, { 0.3, 0.3, 0.3 }, 2));
  both.sharpEdges.clear();
  return isotet_vtk::PolyDataFromSurfaceInput(both);
}

std::vector<double> Coordinates(vtkPolyData* data)
{
  std::vector<double> values;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    values.insert(values.end(), p, p + 3);
  }
  return values;
}

std::vector<vtkIdType> Connectivity(vtkPolyData* data)
{
  std::vector<vtkIdType> ids;
  for (vtkCellArray* cells : { data->GetVerts(), data->GetLines(), data->GetPolys(), data->GetStrips() })
  {
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      it->GetCurrentCell(npts, pts);
      ids.push_back(npts);
      ids.insert(ids.end(), pts, pts + npts);
    }
  }
  return ids;
}

double TetVolume(vtkUnstructuredGrid* mesh)
{
  double volume = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double p[4][3];
    vtkIdType npts;
    const vtkIdType* pts;
    mesh->GetCellPoints(c, npts, pts);
    for (int k = 0; k < 4; ++k)
      mesh->GetPoint(pts[k], p[k]);
    double u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k)
    {
      u[k] = p[1][k] - p[0][k];
      v[k] = p[2][k] - p[0][k];
      w[k] = p[3][k] - p[0][k];
    }
    volume += (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0;
  }
  return volume;
}

} // namespace

TEST(IsoTetMesherRepair, OffByDefaultSelfIntersectionFailsWithTheHint)
{
  vtkNew<vtkIsoTetMesher> mesher;
  EXPECT_FALSE(mesher->GetRepairInput());
  MessageLog log(mesher);
  AnalyseOnly(mesher, OverlappingCubes());
  ASSERT_EQ(log.Errors.size(), 1u) << MessageLog::Join(log.Errors);
  EXPECT_TRUE(MessageLog::Contains(log.Errors, "Invalid input surface: self-intersection: triangles "))
    << log.Errors[0];
  EXPECT_TRUE(MessageLog::Contains(log.Errors,
    "intersect; turn on Repair Input (isotet-mesh --repair) to let IsoTet fix this\n"))
    << log.Errors[0];
}

TEST(IsoTetMesherRepair, OverlappingCubesAreMeshedAsTheirUnionAndTheInputIsUntouched)
{
  auto input = OverlappingCubes();
  const std::vector<double> pointsBefore = Coordinates(input);
  const std::vector<vtkIdType> cellsBefore = Connectivity(input);
  const vtkMTimeType timeBefore = input->GetMTime();

  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputData(input);
  mesher->SetRepairInput(true);
  mesher->SetMaxEdgeLength(0.25);
  mesher->SetOptimizerToNone();
  mesher->SetPerturbSlivers(false);
  mesher->Update();
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  // One warning lists the changes. (Other warnings are the refinement's: it stalled on
  // this union while the autorefinement's rounding duplicates were left in.)
  EXPECT_EQ(std::count_if(log.Warnings.begin(), log.Warnings.end(),
              [](const std::string& w) { return w.find("Repair Input") != std::string::npos; }),
    1)
    << MessageLog::Join(log.Warnings);
  EXPECT_TRUE(MessageLog::Contains(log.Warnings, "Repair Input changed the surface (96 triangles in"))
    << MessageLog::Join(log.Warnings);
  EXPECT_TRUE(MessageLog::Contains(log.Warnings, "intersecting triangle pairs resolved "))
    << MessageLog::Join(log.Warnings);

  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  EXPECT_GT(FieldValue(features, "RepairIntersectionsResolved"), 0);
  EXPECT_EQ(FieldValue(features, "RepairIntersectionsLeft"), 0);
  EXPECT_EQ(FieldValue(features, "Components"), 1);
  const double unionVolume = 2.0 - 0.7 * 0.7 * 0.7;
  EXPECT_NEAR(TetVolume(mesher->GetOutput()), unionVolume, 0.01 * unionVolume);

  EXPECT_EQ(Coordinates(input), pointsBefore);
  EXPECT_EQ(Connectivity(input), cellsBefore);
  EXPECT_EQ(input->GetMTime(), timeBefore);
}

TEST(IsoTetMesherRepair, ValidInputIsMeshedWithoutARepairWarning)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetRepairInput(true);
  AnalyseOnly(mesher, ClosedCube());
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  EXPECT_FALSE(MessageLog::Contains(log.Warnings, "Repair Input")) << MessageLog::Join(log.Warnings);
  EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "RepairVerticesMerged"), 0);
  EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "Creases"), 12);
}

TEST(IsoTetMesherRepair, CubeSourceFacesAreMergedAndTheFeatureAngleAppliesToTheResult)
{
  // vtkCubeSource's six faces share no points: an open surface, unless merged.
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cube->GetOutputPort());
  triangles->Update();
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  AnalyseOnly(mesher, triangles->GetOutput());
  ASSERT_EQ(log.Errors.size(), 1u);
  EXPECT_TRUE(MessageLog::Contains(log.Errors, "open surface")) << log.Errors[0];

  log.Errors.clear();
  mesher->SetRepairInput(true);
  mesher->Update();
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  EXPECT_TRUE(MessageLog::Contains(log.Warnings, "vertices merged 16")) << MessageLog::Join(log.Warnings);
  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  EXPECT_EQ(FieldValue(features, "Points"), 8);
  EXPECT_EQ(FieldValue(features, "Creases"), 12);
  EXPECT_EQ(FieldValue(features, "Corners"), 8);
}

TEST(IsoTetMesherRepair, HoleTooLargeIsAnErrorNamingMaxHoleEdges)
{
  // The cube without its top (two triangles): a hole of four edges.
  auto cube = ClosedCube();
  vtkNew<vtkCellArray> polys;
  auto it = vtk::TakeSmartPointer(cube->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    double z = 0;
    for (vtkIdType k = 0; k < npts; ++k)
      z += cube->GetPoint(pts[k])[2] / npts;
    if (z < 0.49)
      polys->InsertNextCell(npts, pts);
  }
  cube->SetPolys(polys);
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetRepairInput(true);
  mesher->SetMaxHoleEdges(3);
  AnalyseOnly(mesher, cube);
  ASSERT_EQ(log.Errors.size(), 1u) << MessageLog::Join(log.Errors);
  EXPECT_TRUE(MessageLog::Contains(log.Errors,
    "Invalid input surface, which Repair Input cannot fix: open surface: the hole along edge"))
    << log.Errors[0];
  EXPECT_TRUE(MessageLog::Contains(log.Errors, "has 4 boundary edges, more than the 3")) << log.Errors[0];
  EXPECT_FALSE(MessageLog::Contains(log.Errors, "turn on Repair Input")) << log.Errors[0];

  log.Errors.clear();
  mesher->SetMaxHoleEdges(4);
  mesher->Update();
  EXPECT_TRUE(log.Errors.empty()) << MessageLog::Join(log.Errors);
  EXPECT_EQ(FieldValue(mesher->GetSurfaceFeaturesOutput(), "RepairHolesFilled"), 1);
}

TEST(IsoTetMesherRepair, SpikedSurfaceEndsWithAMeshOrAnErrorNotACrash)
{
  // One corner pulled far out: before the oracle refused non-finite points, refinement
  // of this repaired surface died of SIGFPE (a NaN vertex reaching GMP).
  auto input = OverlappingCubes();
  input->GetPoints()->SetPoint(0, 9, 9, 9);
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log(mesher);
  mesher->SetInputData(input);
  mesher->SetRepairInput(true);
  mesher->SetMaxEdgeLength(0.5);
  mesher->SetOptimizerToNone();
  mesher->SetPerturbSlivers(false);
  const auto start = std::chrono::steady_clock::now();
  mesher->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 30.0);
  EXPECT_TRUE(!log.Errors.empty() || mesher->GetOutput()->GetNumberOfCells() > 0);
  std::printf("spiked: %zu errors, %lld tets, %.2f s%s%s\n", log.Errors.size(),
    static_cast<long long>(mesher->GetOutput()->GetNumberOfCells()), seconds,
    log.Errors.empty() ? "" : ": ", log.Errors.empty() ? "" : log.Errors[0].c_str());
}
