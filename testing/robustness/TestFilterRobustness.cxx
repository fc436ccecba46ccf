// Robustness of vtkIsoTetMesher as a pipeline citizen: every bad input of the corpus is
// reported through vtkErrorMacro with its own message and empty outputs; the input is
// never modified; the same input gives a bit-identical output twice in one process.
#include "IsoTetSurfaceConversion.h"
#include "isotet/SurfaceIO.h"
#include "vtkIsoTetMesher.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace {

/// Collects the messages of ErrorEvent / WarningEvent on one object.
struct MessageLog
{
  std::vector<std::string> errors;
  std::vector<std::string> warnings;

  void watch(vtkObject* object)
  {
    for (unsigned long event : {vtkCommand::ErrorEvent, vtkCommand::WarningEvent})
    {
      vtkNew<vtkCallbackCommand> cb;
      cb->SetClientData(this);
      cb->SetCallback([](vtkObject*, unsigned long id, void* self, void* text) {
        auto* log = static_cast<MessageLog*>(self);
        (id == vtkCommand::ErrorEvent ? log->errors : log->warnings).emplace_back(static_cast<const char*>(text));
      });
      object->AddObserver(event, cb);
    }
  }
};

vtkSmartPointer<vtkPolyData> sphere()
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(24);
  source->SetPhiResolution(16);
  source->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(source->GetOutput());
  return out;
}

std::string legacyText(vtkPolyData* data)
{
  vtkNew<vtkPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->WriteToOutputStringOn();
  writer->SetFileTypeToASCII();
  writer->Write();
  return writer->GetOutputStdString();
}

std::string vtuBytes(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->WriteToOutputStringOn();
  writer->SetDataModeToBinary();
  writer->Write();
  return writer->GetOutputString();
}

/// Removes the field-data arrays that hold seconds.
void stripTimings(vtkDataObject* data)
{
  vtkFieldData* fd = data->GetFieldData();
  for (int i = fd->GetNumberOfArrays() - 1; i >= 0; --i)
    if (const char* name = fd->GetArrayName(i))
      if (std::string(name).find("Seconds") != std::string::npos)
        fd->RemoveArray(i);
}

struct BadCase
{
  std::string file;
  std::string expected;
};

std::vector<BadCase> corpus()
{
  std::vector<BadCase> cases;
  std::ifstream in(std::string(ISOTET_TEST_DATA_DIR) + "/bad/expected.txt");
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#')
      cases.push_back({line.substr(0, line.find('\t')), line.substr(line.find('\t') + 1)});
  return cases;
}

/// The corpus file as a vtkPolyData, or null when no reader accepts it (refusals at the
/// reader are isotet-mesh's to report, see the cli.bad.* tests).
vtkSmartPointer<vtkPolyData> readCorpusFile(const std::string& file)
{
  const std::string path = std::string(ISOTET_TEST_DATA_DIR) + "/bad/" + file;
  if (file.size() > 4 && file.substr(file.size() - 4) == ".vtk")
  {
    vtkNew<vtkPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    if (reader->GetErrorCode() != 0 || reader->GetOutput()->GetNumberOfPoints() == 0)
      return nullptr;
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(reader->GetOutput());
    return out;
  }
  try
  {
    return isotet_vtk::PolyDataFromSurfaceInput(isotet::readSurfaceFile(path));
  }
  catch (const std::runtime_error&)
  {
    return nullptr;
  }
}

/// Runs the filter on `input`: its first error must contain `expected`, with no tets out.
void expectRefused(vtkPolyData* input, const std::string& expected)
{
  vtkNew<vtkIsoTetMesher> mesher;
  MessageLog log;
  log.watch(mesher);
  mesher->SetInputData(input);
  mesher->Update();
  ASSERT_FALSE(log.errors.empty());
  EXPECT_NE(log.errors.front().find(expected), std::string::npos) << log.errors.front();
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
}

} // namespace

TEST(FilterRobustness, EveryCorpusFileIsAnErrorNamingTheProblem)
{
  int filtered = 0;
  for (const BadCase& c : corpus())
  {
    SCOPED_TRACE(c.file);
    vtkSmartPointer<vtkPolyData> input = readCorpusFile(c.file);
    if (!input)
      continue;
    if (c.file == "quads.off")
      continue; // the filter triangulates polygons (with a warning) instead of refusing them
    expectRefused(input, c.expected);
    ++filtered;
  }
  EXPECT_GE(filtered, 13);
}

TEST(FilterRobustness, NonFiniteCoordinatesAreAnError)
{
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
  {
    vtkSmartPointer<vtkPolyData> input = sphere();
    input->GetPoints()->SetPoint(5, 0.1, bad, 0.2);
    expectRefused(input, "non-finite coordinate: point 5");
  }
}

TEST(FilterRobustness, TheInputIsNeverModified)
{
  vtkSmartPointer<vtkPolyData> input = sphere();
  const std::string before = legacyText(input);
  const vtkMTimeType mtime = input->GetMTime();
  vtkNew<vtkIsoTetMesher> mesher;
  mesher->SetInputData(input);
  mesher->SetOptimizerToNone();
  mesher->SetPerturbSlivers(false);
  mesher->SetMaxEdgeLength(0.3);
  mesher->Update();
  ASSERT_GT(mesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(input->GetMTime(), mtime);
  EXPECT_EQ(legacyText(input), before);
}

TEST(FilterRobustness, SameInputAndSeedGiveBitIdenticalOutputTwiceInOneProcess)
{
  std::string first;
  for (int run = 0; run < 2; ++run)
  {
    vtkNew<vtkIsoTetMesher> mesher;
    mesher->SetInputData(sphere());
    mesher->SetOptimizerToNone();
    mesher->SetPerturbSlivers(false);
    mesher->SetMaxEdgeLength(0.25);
    mesher->SetSeed(11);
    mesher->Update();
    vtkNew<vtkUnstructuredGrid> grid;
    grid->ShallowCopy(mesher->GetOutput());
    // Timings differ from run to run by nature; everything else must not.
    stripTimings(grid);
    const std::string bytes = vtuBytes(grid);
    ASSERT_GT(mesher->GetOutput()->GetNumberOfCells(), 0);
    if (run == 0)
      first = bytes;
    else
      EXPECT_TRUE(bytes == first) << "the two runs differ";
  }
}
