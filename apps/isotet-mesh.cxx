// isotet-mesh: command-line front end of vtkIsoTetMesher, and the example of using the
// filter from C++. Reads a surface, meshes it, writes .vtu (inline binary, which Debian's
// ParaView 5.11 reads; appended data it cannot).
#include "IsoTetSurfaceConversion.h"
#include "vtkIsoTetMesher.h"

#include "isotet/SurfaceIO.h"

#include "vtkAbstractPolyDataReader.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

const char* const Usage =
  "usage: isotet-mesh INPUT -o OUTPUT.vtu [--size L] [--approx E] [--facet-ratio S]\n"
  "         [--tet-ratio S] [--feature-angle DEG] [--optimizer nodt|lloyd|none]\n"
  "         [--opt-iterations N] [--final-opt-iterations N] [--locking MIN MAX]\n"
  "         [--sizing-gradation K] [--perturb|--no-perturb] [--sliver-bound DEG]\n"
  "         [--max-perturbation-rounds N] [--topology] [--manifold] [--seed N]\n"
  "         [--max-vertices N] [--analyze-only] [--estimate-only] [--features OUT.vtp]\n"
  "         [--quiet] [--threads N] [--repair [--repair-tolerance T] [--max-hole-edges N]]\n"
  "         [--sizing-field FIELD --sizing-array NAME [--approx-array NAME]]\n"
  "         [--no-timings]\n"
  "Refinement is interleaved with --optimizer (Natural ODT by default), --opt-iterations\n"
  "passes after each batch and up to --final-opt-iterations at the end; vertices whose\n"
  "tets all have dihedral angles in --locking MIN MAX degrees stay put. Then up to\n"
  "--max-perturbation-rounds passes of sliver perturbation remove tets with a dihedral\n"
  "angle under --sliver-bound degrees (--no-perturb: none).\n"
  "Before meshing it prints the analysis and an estimate of the run (vertices, tets,\n"
  "seconds, megabytes); --estimate-only stops there. Progress goes to stderr unless\n"
  "--quiet. Lengths are absolute, in the input's units (defaults: 5% and 0.2% of the\n"
  "bounding-box diagonal).\n"
  "--no-timings leaves the Seconds* arrays out of OUTPUT, which is then bit-identical\n"
  "for the same input, options and seed, whatever --threads (default 0: every core).\n"
  "--repair fixes a copy of INPUT before meshing: merges vertices closer than\n"
  "--repair-tolerance (default 1e-6 of the bounding-box diagonal), removes degenerate and\n"
  "duplicated triangles, orients, stitches, fills holes of at most --max-hole-edges edges\n"
  "and resolves self-intersections; one warning lists what changed, and --features\n"
  "writes the repaired surface.\n"
  "INPUT: .off .stl .obj .ply .vtp .vtk (polygonal surface; lines tag sharp edges)\n"
  "FIELD: any VTK dataset (.vti .vtu .vtp .vts .vtr .vtk) whose point or cell arrays give\n"
  "       the local maximum edge length (--sizing-array) and approximation error\n";

const char* OptimizerFlag(int optimizer)
{
  switch (optimizer)
  {
    case vtkIsoTetMesher::OPTIMIZER_NATURAL_ODT:
      return "nodt";
    case vtkIsoTetMesher::OPTIMIZER_LLOYD:
      return "lloyd";
    default:
      return "none";
  }
}

/// The usage, then the defaults of the optimization and perturbation flags: the filter's.
void PrintUsage()
{
  vtkNew<vtkIsoTetMesher> defaults;
  std::cout << Usage << "defaults: --optimizer " << OptimizerFlag(defaults->GetOptimizer())
            << " --opt-iterations " << defaults->GetOptimizationIterations()
            << " --final-opt-iterations " << defaults->GetFinalOptimizationIterations()
            << "\n          --locking " << defaults->GetLockingInterval()[0] << " "
            << defaults->GetLockingInterval()[1] << " --sizing-gradation "
            << defaults->GetSizingGradation() << " "
            << (defaults->GetPerturbSlivers() ? "--perturb" : "--no-perturb")
            << " --sliver-bound " << defaults->GetSliverBound()
            << " --max-hole-edges " << defaults->GetMaxHoleEdges()
            << "\n          --max-perturbation-rounds " << defaults->GetMaxPerturbationRounds()
            << "\n";
}

struct Arguments
{
  std::string input;
  std::string output;
  std::string features;
  std::string sizingField;
  std::string sizingArray;
  std::string approxArray;
  double size = 0;
  double approx = 0;
  double facetRatio = 2;
  double tetRatio = 2;
  double featureAngle = 60;
  // Optimization and perturbation: the filter's defaults (ParseArguments).
  int optimizer = 0;
  int optIterations = 0;
  int finalOptIterations = 0;
  double locking[2] = { 0, 0 };
  double sizingGradation = 0;
  bool perturb = false;
  double sliverBound = 0;
  int maxPerturbationRounds = 0;
  bool timings = true;
  bool repair = false;
  double repairTolerance = 0;
  int maxHoleEdges = 0; // the filter's default (ParseArguments)
  bool topology = false;
  bool manifold = false;
  int seed = 0;
  int threads = 0;
  int maxVertices = 1000000;
  bool analyzeOnly = false;
  bool estimateOnly = false;
  bool quiet = false;
  bool help = false;
};

double ParseNumber(const std::string& option, const std::string& text)
{
  size_t used = 0;
  double value = 0;
  try
  {
    value = std::stod(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used != text.size())
    throw std::runtime_error(option + " expects a number, got '" + text + "'");
  return value;
}

int ParseInteger(const std::string& option, const std::string& text)
{
  const double value = ParseNumber(option, text);
  if (value != static_cast<double>(static_cast<long long>(value)) || value < 0 || value > 2147483647.0)
    throw std::runtime_error(option + " expects a non-negative integer, got '" + text + "'");
  return static_cast<int>(value);
}

/// A number in [low, high]; the error names the option and the range.
double ParseNumberIn(const std::string& option, const std::string& text, double low, double high)
{
  const double value = ParseNumber(option, text);
  if (!(value >= low && value <= high))
  {
    std::ostringstream message;
    message << option << " expects a number in [" << low << ", " << high << "], got '" << text
            << "'";
    throw std::runtime_error(message.str());
  }
  return value;
}

int ParseIntegerIn(const std::string& option, const std::string& text, int low, int high)
{
  const double value = ParseNumber(option, text);
  if (value != static_cast<double>(static_cast<long long>(value)) || value < low || value > high)
  {
    throw std::runtime_error(option + " expects an integer in [" + std::to_string(low) + ", " +
      std::to_string(high) + "], got '" + text + "'");
  }
  return static_cast<int>(value);
}

Arguments ParseArguments(int argc, char* argv[])
{
  Arguments args;
  {
    vtkNew<vtkIsoTetMesher> defaults;
    args.optimizer = defaults->GetOptimizer();
    args.optIterations = defaults->GetOptimizationIterations();
    args.finalOptIterations = defaults->GetFinalOptimizationIterations();
    defaults->GetLockingInterval(args.locking);
    args.sizingGradation = defaults->GetSizingGradation();
    args.perturb = defaults->GetPerturbSlivers();
    args.sliverBound = defaults->GetSliverBound();
    args.maxPerturbationRounds = defaults->GetMaxPerturbationRounds();
    args.maxHoleEdges = defaults->GetMaxHoleEdges();
  }
  std::vector<std::string> words(argv + 1, argv + argc);
  for (size_t i = 0; i < words.size(); ++i)
  {
    const std::string& word = words[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= words.size())
        throw std::runtime_error(word + " expects a value");
      return words[++i];
    };
    if (word == "-h" || word == "--help")
      args.help = true;
    else if (word == "-o" || word == "--output")
      args.output = value();
    else if (word == "--size")
      args.size = ParseNumber(word, value());
    else if (word == "--approx")
      args.approx = ParseNumber(word, value());
    else if (word == "--facet-ratio")
      args.facetRatio = ParseNumber(word, value());
    else if (word == "--tet-ratio")
      args.tetRatio = ParseNumber(word, value());
    else if (word == "--feature-angle")
      args.featureAngle = ParseNumber(word, value());
    else if (word == "--optimizer")
    {
      const std::string& name = value();
      if (name == "nodt")
        args.optimizer = vtkIsoTetMesher::OPTIMIZER_NATURAL_ODT;
      else if (name == "lloyd")
        args.optimizer = vtkIsoTetMesher::OPTIMIZER_LLOYD;
      else if (name == "none")
        args.optimizer = vtkIsoTetMesher::OPTIMIZER_NONE;
      else
        throw std::runtime_error("--optimizer expects nodt, lloyd or none, got '" + name + "'");
    }
    else if (word == "--opt-iterations")
      args.optIterations = ParseIntegerIn(word, value(), 0, 100);
    else if (word == "--final-opt-iterations")
      args.finalOptIterations = ParseIntegerIn(word, value(), 0, 1000);
    else if (word == "--locking")
    {
      if (i + 2 >= words.size())
        throw std::runtime_error("--locking expects two values, MIN MAX (degrees)");
      const std::string low = words[++i];
      const std::string high = words[++i];
      args.locking[0] = ParseNumber(word, low);
      args.locking[1] = ParseNumber(word, high);
      if (!(args.locking[0] >= 0 && args.locking[0] < args.locking[1] && args.locking[1] <= 180))
      {
        throw std::runtime_error("--locking expects MIN MAX with 0 <= MIN < MAX <= 180 degrees, got '" +
          low + " " + high + "'");
      }
    }
    else if (word == "--sizing-gradation")
      args.sizingGradation = ParseNumberIn(word, value(), 0.1, 10);
    else if (word == "--sliver-bound")
      args.sliverBound = ParseNumberIn(word, value(), 0, 60);
    else if (word == "--max-perturbation-rounds")
      args.maxPerturbationRounds = ParseIntegerIn(word, value(), 0, 1000);
    else if (word == "--no-perturb")
      args.perturb = false;
    else if (word == "--perturb")
      args.perturb = true;
    else if (word == "--repair")
      args.repair = true;
    else if (word == "--repair-tolerance")
      args.repairTolerance = ParseNumberIn(word, value(), 0, 1e300);
    else if (word == "--max-hole-edges")
      args.maxHoleEdges = ParseInteger(word, value());
    else if (word == "--no-timings")
      args.timings = false;
    else if (word == "--topology")
      args.topology = true;
    else if (word == "--manifold")
      args.manifold = true;
    else if (word == "--seed")
      args.seed = ParseInteger(word, value());
    else if (word == "--threads")
      args.threads = ParseInteger(word, value());
    else if (word == "--max-vertices")
      args.maxVertices = ParseInteger(word, value());
    else if (word == "--analyze-only")
      args.analyzeOnly = true;
    else if (word == "--estimate-only")
      args.estimateOnly = true;
    else if (word == "--features")
      args.features = value();
    else if (word == "--quiet")
      args.quiet = true;
    else if (word == "--sizing-field")
      args.sizingField = value();
    else if (word == "--sizing-array")
      args.sizingArray = value();
    else if (word == "--approx-array")
      args.approxArray = value();
    else if (!word.empty() && word[0] == '-')
      throw std::runtime_error("unknown option " + word);
    else if (args.input.empty())
      args.input = word;
    else
      throw std::runtime_error("more than one input file: " + args.input + ", " + word);
  }
  if (args.help)
    return args;
  if (args.input.empty())
    throw std::runtime_error("no input file");
  if (args.output.empty() && !args.analyzeOnly && !args.estimateOnly)
    throw std::runtime_error("no output file (-o OUTPUT.vtu), and not --analyze-only or --estimate-only");
  if (args.sizingField.empty() != (args.sizingArray.empty() && args.approxArray.empty()))
    throw std::runtime_error("--sizing-field needs --sizing-array or --approx-array, and back");
  return args;
}

/// Collects the errors and warnings VTK objects report, instead of letting them print.
class MessageCollector
{
public:
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    object->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }

  /// live: warnings go to stderr as they come (so a warning about the run's size is seen
  /// before the run); otherwise they wait for PrintWarnings.
  explicit MessageCollector(bool live = false)
    : Live(live)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long event, void* self, void* text) {
      auto* collector = static_cast<MessageCollector*>(self);
      std::string message = text ? static_cast<const char*>(text) : "";
      // Drop VTK's "ERROR: In file, line N\nclass (address): " prefix.
      const size_t colon = message.find("): ");
      if (colon != std::string::npos)
        message = message.substr(colon + 3);
      while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
        message.pop_back();
      if (event == vtkCommand::WarningEvent && collector->Live)
        std::cerr << "warning: " << message << std::endl;
      else
        (event == vtkCommand::ErrorEvent ? collector->Errors : collector->Warnings)
          .push_back(message);
    });
  }

  /// Throws the first error collected so far.
  void ThrowIfError() const
  {
    if (!this->Errors.empty())
      throw std::runtime_error(this->Errors.front());
  }

  void PrintWarnings(bool quiet)
  {
    if (!quiet)
      for (const std::string& warning : this->Warnings)
        std::cerr << "warning: " << warning << "\n";
    this->Warnings.clear();
  }

private:
  bool Live;
  vtkNew<vtkCallbackCommand> Callback;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

std::string Extension(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool FileExists(const std::string& path)
{
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file)
    std::fclose(file);
  return file != nullptr;
}


template <typename Reader>
vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

/// Runs a reader; its errors become "cannot read PATH: ...".
vtkDataObject* RunReader(vtkAlgorithm* reader, const std::string& path, MessageCollector& messages)
{
  messages.Watch(reader);
  reader->Update();
  try
  {
    messages.ThrowIfError();
  }
  catch (const std::runtime_error& error)
  {
    throw std::runtime_error("cannot read " + path + ": " + error.what());
  }
  return reader->GetOutputDataObject(0);
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path, MessageCollector& messages)
{
  if (!FileExists(path))
    throw std::runtime_error("cannot read " + path + ": no such file or not readable");
  const std::string ext = Extension(path);
  if (ext == "off")
  {
    // VTK 9.2 has no OFF reader: the core's (CGAL IO) reads it.
    return isotet_vtk::PolyDataFromSurfaceInput(isotet::readSurfaceFile(path));
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "stl")
    reader = MakeReader<vtkSTLReader>(path);
  else if (ext == "obj")
    reader = MakeReader<vtkOBJReader>(path);
  else if (ext == "ply")
    reader = MakeReader<vtkPLYReader>(path);
  else if (ext == "vtp")
    reader = MakeReader<vtkXMLPolyDataReader>(path);
  else if (ext == "vtk")
    reader = MakeReader<vtkPolyDataReader>(path);
  else
  {
    throw std::runtime_error(
      "cannot read " + path + ": unknown extension (use .off .stl .obj .ply .vtp .vtk)");
  }
  auto* surface = vtkPolyData::SafeDownCast(RunReader(reader, path, messages));
  if (!surface || surface->GetNumberOfPoints() == 0)
    throw std::runtime_error("cannot read " + path + ": no surface in the file");
  return surface;
}

/// Any VTK dataset file: the XML formats by their header, legacy .vtk by vtkDataSetReader.
vtkSmartPointer<vtkDataSet> ReadField(const std::string& path, MessageCollector& messages)
{
  if (!FileExists(path))
    throw std::runtime_error("cannot read " + path + ": no such file or not readable");
  vtkSmartPointer<vtkAlgorithm> reader = Extension(path) == "vtk"
    ? MakeReader<vtkDataSetReader>(path)
    : MakeReader<vtkXMLGenericDataObjectReader>(path);
  auto* field = vtkDataSet::SafeDownCast(RunReader(reader, path, messages));
  if (!field || field->GetNumberOfPoints() == 0)
    throw std::runtime_error("cannot read " + path + ": no dataset in the file");
  return field;
}

int FieldInt(vtkFieldData* fields, const char* name)
{
  vtkDataArray* array = fields ? fields->GetArray(name) : nullptr;
  return array && array->GetNumberOfTuples() > 0 ? static_cast<int>(array->GetTuple1(0)) : -1;
}

void PrintAnalysis(vtkPolyData* features)
{
  vtkFieldData* f = features->GetFieldData();
  std::cout << "surface: points " << FieldInt(f, "Points") << ", triangles "
            << FieldInt(f, "Triangles") << ", patches " << FieldInt(f, "Patches")
            << ", creases " << FieldInt(f, "Creases") << ", corners " << FieldInt(f, "Corners")
            << ", darts " << FieldInt(f, "Darts") << ", tips " << FieldInt(f, "Tips")
            << ", cusps " << FieldInt(f, "Cusps") << ", components "
            << FieldInt(f, "Components") << ", cavities " << FieldInt(f, "Cavities")
            << ", subdomains " << FieldInt(f, "Subdomains") << "\n";
}

double FieldNumber(vtkFieldData* fields, const char* name)
{
  vtkDataArray* array = fields ? fields->GetArray(name) : nullptr;
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : -1;
}

/// The mesh: line (its leading fields are what scripts grep), then one line for each of
/// the optimization and the perturbation that ran.
void PrintMeshSummary(vtkUnstructuredGrid* mesh, double seconds, bool perturbationRequested)
{
  vtkDataArray* minAngles = mesh->GetCellData()->GetArray("MinDihedralAngle");
  vtkDataArray* maxAngles = mesh->GetCellData()->GetArray("MaxDihedralAngle");
  double minDihedral = 180, maxDihedral = 0;
  vtkIdType under10 = 0, under15 = 0;
  for (vtkIdType t = 0; t < mesh->GetNumberOfCells(); ++t)
  {
    const double lo = minAngles->GetTuple1(t);
    minDihedral = std::min(minDihedral, lo);
    maxDihedral = std::max(maxDihedral, maxAngles->GetTuple1(t));
    under10 += lo < 10 ? 1 : 0;
    under15 += lo < 15 ? 1 : 0;
  }
  vtkFieldData* f = mesh->GetFieldData();
  // The optimizer counts its passes. The perturbation has no counter of its own: a run
  // that stopped early (limit, abort, stall) skips it, and only a run of it takes time.
  const bool perturbed = perturbationRequested && FieldNumber(f, "SecondsPerturbation") > 0;
  const bool optimized = FieldInt(f, "OptimizationPasses") > 0;
  std::printf("mesh: vertices %lld, tets %lld, min dihedral %.2f, max dihedral %.2f, "
              "tets under 10 deg %lld, under 15 deg %lld, seconds %.2f",
    static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfCells()), minDihedral, maxDihedral,
    static_cast<long long>(under10), static_cast<long long>(under15), seconds);
  if (perturbed)
    std::printf(", slivers left %d", FieldInt(f, "SliversLeft"));
  std::printf("\n");
  if (optimized)
  {
    std::printf("optimization: passes %d, moved %lld, locked %.2f, seconds %.2f\n",
      FieldInt(f, "OptimizationPasses"), static_cast<long long>(FieldNumber(f, "VerticesMoved")),
      FieldNumber(f, "LockedFraction"), FieldNumber(f, "SecondsOptimization"));
  }
  if (perturbed)
  {
    std::printf("perturbation: slivers %d, removed %d, left %d, seconds %.2f\n",
      FieldInt(f, "SliversFound"), FieldInt(f, "SliversRemoved"), FieldInt(f, "SliversLeft"),
      FieldNumber(f, "SecondsPerturbation"));
  }
  std::fflush(stdout);
}

/// Where the refinement's time went (with the progress, on stderr): batches, and the
/// seconds of its update, bad elements, independent sets and insertions.
void PrintRefinementProfile(vtkUnstructuredGrid* mesh)
{
  vtkFieldData* f = mesh->GetFieldData();
  std::fprintf(stderr,
    "profile: rounds %d, seconds in update %.2f, bad elements %.2f, independent set %.2f, insertion %.2f, "
    "optimization %.2f, perturbation %.2f\n",
    FieldInt(f, "Rounds"), FieldNumber(f, "SecondsUpdate"), FieldNumber(f, "SecondsBadElements"),
    FieldNumber(f, "SecondsIndependentSet"), FieldNumber(f, "SecondsInsertion"), FieldNumber(f, "SecondsOptimization"),
    FieldNumber(f, "SecondsPerturbation"));
}

/// A count to two significant digits: what an estimate deserves.
std::string Rough(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", value);
  // %g writes 1.2e+05 for large numbers: print the digits instead.
  return value >= 100 ? std::to_string(static_cast<long long>(std::stod(text))) : text;
}

void PrintEstimate(vtkIsoTetMesher* mesher)
{
  if (mesher->GetEstimatedVertices() < 0)
    return;
  std::cout << "estimate: ~" << Rough(mesher->GetEstimatedVertices()) << " vertices, ~"
            << Rough(mesher->GetEstimatedTets()) << " tets, ~"
            << Rough(mesher->GetEstimatedSeconds()) << " s, ~"
            << Rough(mesher->GetEstimatedMegabytes()) << " MB (2-core reference machine)"
            << std::endl;
}

/// Follows the filter's progress events. When meshing starts (the first event after the
/// analysis) it prints the analysis and the estimate on stdout; then, unless quiet, the
/// phase and the fraction done on stderr: a line when the phase changes, else at most one
/// every few seconds.
class ProgressPrinter
{
public:
  ProgressPrinter(vtkIsoTetMesher* mesher, bool quiet)
    : Mesher(mesher)
    , Quiet(quiet)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* fraction) {
      static_cast<ProgressPrinter*>(self)->OnProgress(*static_cast<double*>(fraction));
    });
    mesher->AddObserver(vtkCommand::ProgressEvent, this->Callback);
  }

  /// Whether the analysis line is out already (else the caller prints it after the run).
  bool MeshingStarted() const { return this->Started; }

private:
  static constexpr double SecondsBetweenLines = 5;

  void OnProgress(double fraction)
  {
    const std::string text = this->Mesher->GetProgressText() ? this->Mesher->GetProgressText() : "";
    const std::string prefix = "IsoTet: ";
    std::string phase = text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : text;
    // The executive's own events carry no text; the analysis comes before meshing.
    if (phase.empty() || phase.rfind("analysing", 0) == 0)
      return;
    if (!this->Started)
    {
      this->Started = true;
      PrintAnalysis(this->Mesher->GetSurfaceFeaturesOutput());
      PrintEstimate(this->Mesher);
    }
    if (this->Quiet)
      return;
    const std::string name = phase.substr(0, phase.find(','));
    const auto now = std::chrono::steady_clock::now();
    const bool finished = fraction >= 1.0 && this->LastFraction < 1.0;
    this->LastFraction = fraction;
    if (name == this->LastPhase && now - this->LastLine < std::chrono::duration<double>(SecondsBetweenLines) &&
      !finished)
      return;
    this->LastPhase = name;
    this->LastLine = now;
    std::fprintf(stderr, "progress: %3.0f%% %s\n", 100.0 * fraction, phase.c_str());
    std::fflush(stderr);
  }

  vtkIsoTetMesher* Mesher;
  bool Quiet;
  bool Started = false;
  std::string LastPhase;
  double LastFraction = 0;
  std::chrono::steady_clock::time_point LastLine;
  vtkNew<vtkCallbackCommand> Callback;
};

/// Drops the field arrays holding seconds, the only part of a run that varies.
void RemoveTimings(vtkFieldData* fields)
{
  for (int i = fields->GetNumberOfArrays() - 1; i >= 0; --i)
  {
    const char* name = fields->GetArrayName(i);
    if (name && std::string(name).rfind("Seconds", 0) == 0)
      fields->RemoveArray(i);
  }
}

template <typename Writer, typename Data>
void WriteBinary(Data* data, const std::string& path, MessageCollector& messages)
{
  vtkNew<Writer> writer;
  messages.Watch(writer);
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary(); // inline binary: appended data breaks Debian's ParaView
  // zlib at level 1 instead of VTK's 5: fandisk at 2% (192 K tets) wrote in 0.23 s
  // against 0.58 s, for a file 2% larger (9.8 against 9.6 MB); same reader, same format.
  writer->SetCompressionLevel(1);
  if (!writer->Write())
    messages.ThrowIfError();
  messages.ThrowIfError();
}

int Run(int argc, char* argv[])
{
  const Arguments args = ParseArguments(argc, argv);
  if (args.help)
  {
    PrintUsage();
    return 0;
  }
  MessageCollector messages(!args.quiet);
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(args.input, messages);
  messages.PrintWarnings(args.quiet);

  vtkNew<vtkIsoTetMesher> mesher;
  messages.Watch(mesher);
  mesher->SetInputData(surface);
  if (surface->GetPointData()->GetArray("FeatureVertex"))
    mesher->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "FeatureVertex");
  if (surface->GetCellData()->GetArray("PatchId"))
    mesher->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "PatchId");
  mesher->SetMaxEdgeLength(args.size);
  mesher->SetApproximationError(args.approx);
  mesher->SetFacetShapeBound(args.facetRatio);
  mesher->SetTetShapeBound(args.tetRatio);
  mesher->SetFeatureAngle(args.featureAngle);
  mesher->SetRepairInput(args.repair);
  mesher->SetRepairTolerance(args.repairTolerance);
  mesher->SetMaxHoleEdges(args.maxHoleEdges);
  mesher->SetOptimizer(args.optimizer);
  mesher->SetOptimizationIterations(args.optIterations);
  mesher->SetFinalOptimizationIterations(args.finalOptIterations);
  mesher->SetLockingInterval(args.locking);
  mesher->SetSizingGradation(args.sizingGradation);
  mesher->SetPerturbSlivers(args.perturb);
  mesher->SetSliverBound(args.sliverBound);
  mesher->SetMaxPerturbationRounds(args.maxPerturbationRounds);
  mesher->SetPreserveTopology(args.topology);
  mesher->SetManifoldBoundary(args.manifold);
  mesher->SetSeed(args.seed);
  mesher->SetThreads(args.threads);
  mesher->SetMaxVertices(args.maxVertices);
  mesher->SetGenerateMesh(!args.analyzeOnly && !args.estimateOnly);
  if (!args.sizingField.empty())
  {
    mesher->SetInputData(1, ReadField(args.sizingField, messages));
    mesher->SetSizingArrayName(args.sizingArray.c_str());
    mesher->SetApproximationArrayName(args.approxArray.c_str());
  }

  ProgressPrinter printer(mesher, args.quiet);
  const auto start = std::chrono::steady_clock::now();
  mesher->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  messages.PrintWarnings(args.quiet);
  // The analysis stands even when meshing failed: report and write it before the error.
  vtkPolyData* features = mesher->GetSurfaceFeaturesOutput();
  if (features->GetNumberOfPoints() > 0)
  {
    // A repaired surface that failed the checks has no analysis, only its triangles.
    if (!printer.MeshingStarted() && features->GetFieldData()->GetArray("Triangles"))
      PrintAnalysis(features);
    if (!args.features.empty())
    {
      MessageCollector writerMessages;
      WriteBinary<vtkXMLPolyDataWriter>(features, args.features, writerMessages);
    }
  }
  messages.ThrowIfError();
  if (args.estimateOnly)
  {
    if (mesher->GetEstimatedVertices() < 0)
      throw std::runtime_error("no estimate: the meshing options are invalid (see the warning)");
    PrintEstimate(mesher);
  }
  if (args.analyzeOnly || args.estimateOnly)
    return 0;

  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  if (mesh->GetNumberOfCells() == 0)
    throw std::runtime_error("the mesher produced no tetrahedra");
  PrintMeshSummary(mesh, seconds, args.perturb);
  if (!args.quiet)
    PrintRefinementProfile(mesh);
  if (!args.timings)
    RemoveTimings(mesh->GetFieldData());
  WriteBinary<vtkXMLUnstructuredGridWriter>(mesh, args.output, messages);
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  try
  {
    return Run(argc, argv);
  }
  catch (const std::exception& error)
  {
    std::cerr << "error: " << error.what() << "\n";
  }
  catch (...)
  {
    std::cerr << "error: unknown exception\n";
  }
  return 1;
}
