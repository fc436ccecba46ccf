// IsoTet against CGAL Mesh_3 (make_mesh_3) on the shared models, side by side: IsoTet's
// refinement alone, interleaved with Lloyd or Natural ODT, and the full pipeline (paper
// 2.2-2.6); CGAL's refinement alone (literal and radius-matched sizes), with ODT, and with
// ODT, perturbation and exudation. Criteria are mapped as printed. Every row goes through
// the same quality routine. Each mesher runs in a forked child so that its time and peak
// memory are its own.
//
//   isotet-bench [--size F] [--approx F] [--ratio S] [--seed N] [--cgal-time-limit T]
//                [--rows LIST] [model.off ...]
// F are fractions of the model's bounding-box diagonal (defaults 0.05, 0.002), S the
// radius-edge bound for facets and tets (default 2), T seconds for each of CGAL's ODT,
// perturbation and exudation (default 0: no limit), LIST comma-separated row names.
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceIO.h"

#include "CgalPeer.h"
#include "MeshQualityRoutine.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace {

using isotet::bench::PlainMesh;

struct Result
{
  bool ok = false;
  long vertices = 0, tets = 0, boundaryTriangles = 0, under5 = 0, under10 = 0, under15 = 0;
  double minDihedral = 180, maxDihedral = 0, maxEdgeOverL = 0;
  double hausdorff = 0; ///< two-sided, over the bbox diagonal
  double seconds = 0;
  long peakKb = 0;
  char message[200] = {};
};

struct Setup
{
  isotet::SurfaceInput surface;
  double diagonal = 0, size = 0, approximation = 0, ratio = 2;
  unsigned seed = 0;
  double cgalTimeLimit = 0;
};

/// The benchmarks' one quality routine (MeshQualityRoutine.h), into a row.
void measure(Result& r, const PlainMesh& m, const Setup& s)
{
  const isotet::bench::QualityFigures q =
      isotet::bench::measureQuality(m, isotet::bench::inputTriangles(s.surface), s.diagonal, s.size);
  r.vertices = q.vertices;
  r.tets = q.tets;
  r.boundaryTriangles = q.boundaryTriangles;
  r.under5 = q.under5;
  r.under10 = q.under10;
  r.under15 = q.under15;
  r.minDihedral = q.minDihedral;
  r.maxDihedral = q.maxDihedral;
  r.maxEdgeOverL = q.maxEdgeOverL;
  r.hausdorff = q.hausdorff;
  r.ok = true;
}

long peakKbNow()
{
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

Result runIsoTet(const Setup& s, const isotet::MeshOptions& options)
{
  Result r;
  const auto start = Clock::now();
  isotet::SurfaceInput input = s.surface;
  input.sharpEdges = isotet::detectSharpEdges(input.points, input.faces, 60);
  const isotet::InputComplex complex = isotet::InputComplex::build(input);
  isotet::Criteria criteria;
  criteria.maxEdgeLength = s.size;
  criteria.approximationError = s.approximation;
  criteria.facetShapeBound = s.ratio;
  criteria.tetShapeBound = s.ratio;
  isotet::TetMesh m = isotet::generateMesh(complex, criteria, options);
  r.seconds = secondsSince(start);
  r.peakKb = peakKbNow();
  PlainMesh plain{std::move(m.points), std::move(m.tets)};
  measure(r, plain, s);
  const auto& st = m.stats;
  if (st.hitVertexLimit || st.hitRoundLimit || st.remainingBadElements)
    std::snprintf(r.message, sizeof r.message, "stopped with %d bad elements%s%s", st.remainingBadElements,
                  st.hitVertexLimit ? ", vertex limit" : "", st.hitRoundLimit ? ", round limit" : "");
  if (st.droppedTets)
  {
    const size_t n = std::strlen(r.message);
    std::snprintf(r.message + n, sizeof r.message - n, "%s%d tets dropped as not positively oriented",
                  n ? "; " : "", st.droppedTets);
  }
  return r;
}

using isotet::bench::CgalStages;
using isotet::bench::facetAngleFor;

/// matchedRadii: CgalSettings::matchedRadii (radii of the equilateral triangle and the
/// regular tet of edge L) or the literal mapping.
Result runCgal(const Setup& s, bool matchedRadii, CgalStages stages)
{
  Result r;
  isotet::bench::CgalSettings settings;
  settings.size = s.size;
  settings.approximation = s.approximation;
  settings.ratio = s.ratio;
  settings.matchedRadii = matchedRadii;
  settings.stages = stages;
  settings.timeLimit = s.cgalTimeLimit;
  settings.seed = s.seed;
  const auto start = Clock::now();
  const PlainMesh m = isotet::bench::runMakeMesh3(s.surface, settings);
  r.seconds = secondsSince(start);
  r.peakKb = peakKbNow();
  measure(r, m, s);
  return r;
}

/// Runs f in a child process; the result comes back through a pipe.
template <class F>
Result inChild(F f)
{
  int fd[2];
  if (pipe(fd) != 0)
    return {};
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fd[0]);
    Result r;
    try
    {
      r = f();
    }
    catch (const std::exception& e)
    {
      r = Result{};
      std::snprintf(r.message, sizeof r.message, "failed: %s", e.what());
    }
    const ssize_t written = write(fd[1], &r, sizeof r);
    _exit(written == static_cast<ssize_t>(sizeof r) ? 0 : 1);
  }
  close(fd[1]);
  Result r;
  const ssize_t got = read(fd[0], &r, sizeof r);
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got != static_cast<ssize_t>(sizeof r))
  {
    r = Result{};
    std::snprintf(r.message, sizeof r.message, "child died (status %d)", status);
  }
  return r;
}

struct Row
{
  const char* name;  ///< for --rows
  const char* label; ///< in the table
};

const Row rows[] = {
    {"refine", "IsoTet refinement"},
    {"lloyd", "IsoTet + Lloyd"},
    {"nodt", "IsoTet + NODT"},
    {"full", "IsoTet full (NODT + perturb)"},
    {"cgal-odt", "CGAL ODT"},
    {"cgal-full", "CGAL ODT + perturb + exude"},
    {"cgal", "CGAL refinement"},
    {"cgal-r", "CGAL r refinement"},
};

Result runRow(const std::string& name, const Setup& s)
{
  isotet::MeshOptions options; // defaults: the full pipeline
  options.seed = s.seed;
  if (name == "refine" || name == "lloyd" || name == "nodt")
  {
    options.optimizer = name == "refine" ? isotet::Optimizer::None
                        : name == "lloyd" ? isotet::Optimizer::Lloyd
                                          : isotet::Optimizer::NaturalODT;
    options.perturbSlivers = false;
  }
  if (name == "refine" || name == "lloyd" || name == "nodt" || name == "full")
    return runIsoTet(s, options);
  if (name == "cgal-odt")
    return runCgal(s, false, CgalStages::Odt);
  if (name == "cgal-full")
    return runCgal(s, false, CgalStages::OdtPerturbExude);
  return runCgal(s, name == "cgal-r", CgalStages::Refine);
}

std::string modelName(const std::string& path)
{
  std::string name = path.substr(path.find_last_of('/') + 1);
  return name.substr(0, name.find_last_of('.'));
}

void usage(std::FILE* to)
{
  std::fprintf(to,
               "usage: isotet-bench [--size F] [--approx F] [--ratio S] [--seed N] [--cgal-time-limit T]\n"
               "                    [--rows LIST] [model.off ...]\n"
               "F: fractions of the bounding-box diagonal (defaults 0.05, 0.002); S: radius-edge bound (2);\n"
               "N: MeshOptions::seed and CGAL's default random seed (0); T: seconds for each of CGAL's ODT,\n"
               "perturbation and exudation (0: no limit); LIST: comma-separated rows out of\n"
               "  ");
  for (const Row& row : rows)
    std::fprintf(to, " %s", row.name);
  std::fprintf(to, "\n(default: all). Models default to fandisk, elephant and part in %s.\n", ISOTET_DATA_DIR);
}

} // namespace

int main(int argc, char** argv)
{
  double sizeFraction = 0.05, approxFraction = 0.002, ratio = 2, cgalTimeLimit = 0;
  unsigned seed = 0;
  std::vector<std::string> models, selected;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--help" || a == "-h")
    {
      usage(stdout);
      return 0;
    }
    if ((a == "--size" || a == "--approx" || a == "--ratio" || a == "--cgal-time-limit") && hasValue)
      (a == "--size" ? sizeFraction : a == "--approx" ? approxFraction : a == "--ratio" ? ratio : cgalTimeLimit) =
          std::atof(argv[++i]);
    else if (a == "--seed" && hasValue)
      seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    else if (a == "--rows" && hasValue)
    {
      std::string list = argv[++i];
      for (size_t begin = 0; begin <= list.size();)
      {
        const size_t end = std::min(list.find(',', begin), list.size());
        const std::string name = list.substr(begin, end - begin);
        if (std::none_of(std::begin(rows), std::end(rows), [&](const Row& r) { return name == r.name; }))
        {
          std::fprintf(stderr, "error: unknown row '%s'\n", name.c_str());
          usage(stderr);
          return 1;
        }
        selected.push_back(name);
        begin = end + 1;
      }
    }
    else if (a.rfind("--", 0) == 0)
    {
      std::fprintf(stderr, "error: unknown or incomplete option '%s'\n", a.c_str());
      usage(stderr);
      return 1;
    }
    else
      models.push_back(a);
  }
  if (selected.empty())
    for (const Row& row : rows)
      selected.push_back(row.name);
  if (models.empty())
    for (const char* m : {"fandisk.off", "elephant.off", "part.off"})
      models.push_back(std::string(ISOTET_DATA_DIR) + "/" + m);

  char limit[32] = "none";
  if (cgalTimeLimit > 0)
    std::snprintf(limit, sizeof limit, "%g s", cgalTimeLimit);
  const isotet::MeshOptions defaults;
  std::printf(
      "Criteria: max edge length L = %g of the bbox diagonal, approximation eps = %g of it, sigma_f = sigma_t = "
      "%g,\nsharp edges at 60 degrees; seed %u (IsoTet's MeshOptions::seed, CGAL's default random).\n"
      "IsoTet rows: MeshOptions defaults (%d optimizer pass per batch, up to %d final passes, locking %g-%g deg,\n"
      "sliver bound %g deg, up to %d perturbation rounds) except: refinement = Optimizer::None, Lloyd = "
      "Optimizer::Lloyd,\nNODT = Optimizer::NaturalODT, all three with perturbSlivers = false; full = the "
      "defaults (NODT + perturbation).\n"
      "CGAL rows: make_mesh_3 on Polyhedral_mesh_domain_with_features_3, detect_features(60), edge_size = "
      "facet_size =\ncell_size = L (CGAL bounds radii, not edges), facet_distance = eps, facet_angle = "
      "asin(1/(2 sigma_f)) = %.1f deg,\ncell_radius_edge_ratio = sigma_t. refinement = no_perturb(), "
      "no_exude(); ODT = odt(time_limit = %g), no_perturb(),\nno_exude(); ODT + perturb + exude = odt(time_limit "
      "= %g), perturb(time_limit = %g), exude(time_limit = %g)\n(time limit: %s; other parameters CGAL's "
      "defaults: ODT up to 1000 iterations, convergence 0.02, freeze_bound 0.01,\nperturb and exude "
      "sliver_bound 0). 'CGAL r': refinement with radii matched to edge L: facet_size = L/sqrt(3),\ncell_size = "
      "L*sqrt(6)/4.\n"
      "Measured alike for every row: vertices of the tets; tets under 5/10/15 degrees (smallest dihedral "
      "angle);\nmin/max dihedral angle; 'max e/L' longest tet edge over L; Hausdorff: two-sided distance, in %% "
      "of the diagonal,\nbetween the input triangles and the mesh's boundary triangles (the facets "
      "of one tet only,\nfor every row alike), sampled at the triangles' vertices and centroids, "
      "closest points by CGAL's AABB_tree;\nseconds from the input triangles (feature detection included) to "
      "the mesh; peak MB: the forked child's peak\nRSS when the mesher returns.\n\n",
      sizeFraction, approxFraction, ratio, seed, defaults.optimizationIterations,
      defaults.finalOptimizationIterations, defaults.lockingMin, defaults.lockingMax, defaults.sliverBound,
      defaults.maxPerturbationRounds, facetAngleFor(ratio), cgalTimeLimit, cgalTimeLimit, cgalTimeLimit,
      cgalTimeLimit, limit);
  std::printf("| model | mesher | vertices | tets | < 5° | < 10° | < 15° | min dihedral | max dihedral | max e/L "
              "| Hausdorff %% | seconds | peak MB |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> notes;
  for (const std::string& path : models)
  {
    Setup s;
    try
    {
      s.surface = isotet::readSurfaceFile(path);
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
    s.diagonal = isotet::bench::boundingDiagonal(s.surface.points);
    s.size = sizeFraction * s.diagonal;
    s.approximation = approxFraction * s.diagonal;
    s.ratio = ratio;
    s.seed = seed;
    s.cgalTimeLimit = cgalTimeLimit;
    const std::string model = modelName(path);
    std::fprintf(stderr, "%s: %zu triangles, diagonal %.4g, L = %.4g, eps = %.4g\n", path.c_str(),
                 s.surface.faces.size(), s.diagonal, s.size, s.approximation);
    bool first = true;
    for (const Row& row : rows)
    {
      if (std::find(selected.begin(), selected.end(), row.name) == selected.end())
        continue;
      std::fprintf(stderr, "  %s ...\n", row.label);
      const Result r = inChild([&] { return runRow(row.name, s); });
      const char* shown = first ? model.c_str() : "";
      first = false;
      if (!r.ok)
        std::printf("| %s | %s | %s | | | | | | | | | | |\n", shown, row.label, r.message);
      else
        std::printf("| %s | %s | %ld | %ld | %ld | %ld | %ld | %.2f | %.2f | %.2f | %.3f | %.2f | %.0f |\n", shown,
                    row.label, r.vertices, r.tets, r.under5, r.under10, r.under15, r.minDihedral, r.maxDihedral,
                    r.maxEdgeOverL, 100 * r.hausdorff, r.seconds, r.peakKb / 1024.0);
      if (r.ok && r.message[0])
        notes.push_back(model + ", " + row.label + ": " + r.message);
    }
  }
  if (!notes.empty())
    std::printf("\n");
  for (const std::string& note : notes)
    std::printf("- %s\n", note.c_str());
  return 0;
}
