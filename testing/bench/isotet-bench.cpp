// Refinement alone, IsoTet (paper 2.2-2.4) against CGAL Mesh_3 (make_mesh_3 without
// perturbation and exudation), at criteria mapped as printed. Each mesher runs in a
// forked child so that peak memory (ru_maxrss of the child) is its own.
//
//   isotet-bench-refinement [--size F] [--approx F] [--ratio S] [model.off ...]
// F are fractions of the model's bounding-box diagonal (defaults 0.05, 0.002), S the
// radius-edge bound for facets and tets (default 2).
#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceIO.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace {

struct Result
{
  bool ok = false;
  long vertices = 0, tets = 0, under10 = 0;
  double minDihedral = 180, maxEdgeOverL = 0, seconds = 0;
  long peakKb = 0;
  char message[160] = {};
};

struct Setup
{
  isotet::SurfaceInput surface;
  double diagonal = 0, size = 0, approximation = 0, ratio = 2;
};

void addTet(Result& r, const isotet::Vec3& a, const isotet::Vec3& b, const isotet::Vec3& c, const isotet::Vec3& d,
            double size)
{
  const auto range = isotet::dihedralAngleRange(a, b, c, d);
  r.minDihedral = std::min(r.minDihedral, range[0]);
  r.under10 += range[0] < 10;
  ++r.tets;
  const isotet::Vec3 p[4] = {a, b, c, d};
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      r.maxEdgeOverL = std::max(r.maxEdgeOverL, isotet::distance(p[i], p[j]) / size);
}

Result runIsoTet(const Setup& s)
{
  Result r;
  isotet::SurfaceInput input = s.surface;
  input.sharpEdges = isotet::detectSharpEdges(input.points, input.faces, 60);
  const isotet::InputComplex complex = isotet::InputComplex::build(input);
  isotet::Criteria criteria;
  criteria.maxEdgeLength = s.size;
  criteria.approximationError = s.approximation;
  criteria.facetShapeBound = s.ratio;
  criteria.tetShapeBound = s.ratio;
  const auto start = std::chrono::steady_clock::now();
  const isotet::TetMesh m = isotet::generateMesh(complex, criteria, isotet::MeshOptions{});
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.vertices = static_cast<long>(m.points.size());
  for (const auto& t : m.tets)
    addTet(r, m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]], s.size);
  r.ok = true;
  if (m.stats.hitVertexLimit || m.stats.hitRoundLimit || m.stats.remainingBadElements)
    std::snprintf(r.message, sizeof r.message, "stopped with %d bad elements", m.stats.remainingBadElements);
  return r;
}

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K, SurfaceMesh>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using MeshCriteria = CGAL::Mesh_criteria_3<Tr>;

/// CGAL's facet_angle bounds the smallest angle; a radius-edge ratio s allows down to asin(1 / (2 s)).
double facetAngleFor(double ratio) { return std::asin(1.0 / (2.0 * ratio)) * 180.0 / std::acos(-1.0); }

/// radiusFactor scales CGAL's facet and cell size bounds (circumradii): 1 gives the
/// literal mapping; the "matched" run uses the circumradius of an equilateral triangle
/// (L / sqrt 3) and of a regular tet (L sqrt 6 / 4) of edge L.
Result runCgal(const Setup& s, bool matchedRadii)
{
  Result r;
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (const auto& p : s.surface.points)
    v.push_back(sm.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for (const auto& f : s.surface.faces)
    sm.add_face(v[f[0]], v[f[1]], v[f[2]]);
  namespace params = CGAL::parameters;
  const auto start = std::chrono::steady_clock::now();
  Domain domain(sm);
  domain.detect_features(60);
  const double facetSize = matchedRadii ? s.size / std::sqrt(3.0) : s.size;
  const double cellSize = matchedRadii ? s.size * std::sqrt(6.0) / 4 : s.size;
  MeshCriteria criteria(params::edge_size = s.size, params::facet_angle = facetAngleFor(s.ratio),
                        params::facet_size = facetSize, params::facet_distance = s.approximation,
                        params::cell_radius_edge_ratio = s.ratio, params::cell_size = cellSize);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::set<Tr::Vertex_handle> used;
  auto vec = [](const Tr::Bare_point& p) { return isotet::Vec3{p.x(), p.y(), p.z()}; };
  const Tr& tr = c3t3.triangulation();
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
  {
    isotet::Vec3 p[4];
    for (int i = 0; i < 4; ++i)
    {
      used.insert(c->vertex(i));
      p[i] = vec(tr.point(c, i).point());
    }
    addTet(r, p[0], p[1], p[2], p[3], s.size);
  }
  r.vertices = static_cast<long>(used.size());
  r.ok = true;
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
  struct rusage usage;
  wait4(pid, &status, 0, &usage);
  if (got != static_cast<ssize_t>(sizeof r))
  {
    r = Result{};
    std::snprintf(r.message, sizeof r.message, "child died (status %d)", status);
  }
  r.peakKb = usage.ru_maxrss;
  return r;
}

void printRow(const char* who, const Result& r)
{
  if (!r.ok)
  {
    std::printf("  %-8s %s\n", who, r.message);
    return;
  }
  std::printf("  %-8s %9ld %9ld %9.2f %9ld %9.2f %9.2f %9.0f  %s\n", who, r.vertices, r.tets, r.minDihedral,
              r.under10, r.maxEdgeOverL, r.seconds, r.peakKb / 1024.0, r.message);
}

} // namespace

int main(int argc, char** argv)
{
  double sizeFraction = 0.05, approxFraction = 0.002, ratio = 2;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
    {
      std::printf("usage: isotet-bench-refinement [--size F] [--approx F] [--ratio S] [model.off ...]\n"
                  "F: fractions of the bounding-box diagonal (defaults 0.05, 0.002); S: radius-edge bound (2)\n");
      return 0;
    }
    if ((a == "--size" || a == "--approx" || a == "--ratio") && i + 1 < argc)
      (a == "--size" ? sizeFraction : a == "--approx" ? approxFraction : ratio) = std::atof(argv[++i]);
    else
      models.push_back(a);
  }
  if (models.empty())
    for (const char* m : {"fandisk.off", "elephant.off", "part.off"})
      models.push_back(std::string(ISOTET_SHARED_DATA_DIR) + "/" + m);

  std::printf("Refinement only. Our criteria: max edge length L = %.3g diag, approximation eps = %.3g diag,\n"
              "sigma_f = sigma_t = %.3g, sharp edges at 60 degrees. CGAL peer: Polyhedral_mesh_domain_with_features_3,\n"
              "detect_features(60), edge_size = facet_size = cell_size = L (CGAL bounds radii, not edges),\n"
              "facet_distance = eps, facet_angle = asin(1/(2 sigma_f)) = %.1f deg, cell_radius_edge_ratio = sigma_t,\n"
              "no_perturb, no_exude. 'CGAL r': same with radii matched to edge L: facet_size = L/sqrt(3),\n"
              "cell_size = L*sqrt(6)/4. 'max e/L': longest tet edge over L. Memory: child's peak RSS.\n\n",
              sizeFraction, approxFraction, ratio, facetAngleFor(ratio));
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
    isotet::Vec3 lo = s.surface.points.front(), hi = lo;
    for (const auto& p : s.surface.points)
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    s.diagonal = isotet::distance(lo, hi);
    s.size = sizeFraction * s.diagonal;
    s.approximation = approxFraction * s.diagonal;
    s.ratio = ratio;
    std::printf("%s: %zu triangles, diagonal %.4g, L = %.4g, eps = %.4g\n", path.c_str(), s.surface.faces.size(),
                s.diagonal, s.size, s.approximation);
    std::printf("  %-8s %9s %9s %9s %9s %9s %9s %9s\n", "mesher", "vertices", "tets", "min dih", "<10 deg",
                "max e/L", "seconds", "peak MB");
    printRow("IsoTet", inChild([&] { return runIsoTet(s); }));
    printRow("CGAL", inChild([&] { return runCgal(s, false); }));
    printRow("CGAL r", inChild([&] { return runCgal(s, true); }));
    std::printf("\n");
  }
  return 0;
}
