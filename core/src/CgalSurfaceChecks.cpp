// The input checks that need CGAL (exact predicates, Polygon Mesh Processing), and file
// reading through CGAL's polygon-soup IO. One translation unit keeps CGAL compile time
// in one place.
#include "CgalSurfaceChecks.h"

#include "isotet/SurfaceIO.h"

#include "CgalMesh.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <cctype>
#include <fstream>
#include <limits>
#include <sstream>
#include <iterator>
#include <stdexcept>

namespace isotet::detail {

namespace {
using K = CgalKernel;
using Point = K::Point_3;
using Mesh = CgalSurfaceMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

std::vector<int> allTriangles(size_t n)
{
  std::vector<int> all(n);
  for (size_t i = 0; i < n; ++i)
    all[i] = static_cast<int>(i);
  return all;
}
} // namespace

bool collinear(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return CGAL::collinear(toCgal(a), toCgal(b), toCgal(c));
}

std::optional<std::pair<int, int>> findSelfIntersection(const std::vector<Vec3>& points,
                                                        const std::vector<std::array<int, 3>>& triangles)
{
  Mesh mesh = makeMesh(points, triangles, allTriangles(triangles.size()));
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  if (pairs.empty())
    return std::nullopt;
  // Report the pair with the smallest indices, so the message does not depend on the
  // order in which the box intersection visits them.
  std::pair<int, int> first{static_cast<int>(triangles.size()), 0};
  for (const auto& [f, g] : pairs)
  {
    std::pair<int, int> p = std::minmax(static_cast<int>(f.idx()), static_cast<int>(g.idx()));
    first = std::min(first, p);
  }
  return first;
}

std::vector<std::vector<bool>> componentEnclosure(const std::vector<Vec3>& points,
                                                  const std::vector<std::array<int, 3>>& triangles,
                                                  const std::vector<std::vector<int>>& componentTriangles)
{
  const size_t n = componentTriangles.size();
  std::vector<std::vector<bool>> encloses(n, std::vector<bool>(n, false));
  if (n < 2)
    return encloses;
  for (size_t a = 0; a < n; ++a)
  {
    Mesh mesh = makeMesh(points, triangles, componentTriangles[a]);
    CGAL::Side_of_triangle_mesh<Mesh, K> side(mesh);
    for (size_t b = 0; b < n; ++b)
    {
      if (a == b)
        continue;
      // Components do not intersect (checked before), so one vertex decides.
      const Vec3& p = points[triangles[componentTriangles[b].front()][0]];
      encloses[a][b] = side(toCgal(p)) == CGAL::ON_BOUNDED_SIDE;
    }
  }
  return encloses;
}

} // namespace isotet::detail

namespace isotet {

namespace {
std::string lowercaseExtension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// CGAL's OFF reader allocates what the header announces before reading: refuse counts
/// that the file cannot hold (each vertex and face takes several bytes), so a corrupt
/// header gives an error instead of an out-of-memory abort.
void checkOffHeaderFitsSize(const std::string& bytes)
{
  std::istringstream probe(bytes);
  CGAL::File_scanner_OFF scanner(probe, false);
  if (probe.fail())
    throw std::runtime_error("not an OFF file (bad header)");
  const double needed = 6.0 * static_cast<double>(scanner.size_of_vertices()) +
                        4.0 * static_cast<double>(scanner.size_of_facets());
  if (needed > static_cast<double>(bytes.size()))
    throw std::runtime_error("its header announces " +
                             std::to_string(scanner.size_of_vertices()) + " vertices and " +
                             std::to_string(scanner.size_of_facets()) + " faces, more than the file holds");
}
} // namespace

/// A polygon for CGAL's readers that refuses absurd sizes: OFF's reader resizes each face
/// to the count it reads before reading the indices, so "4000000000 0 1 2" would
/// otherwise allocate terabytes.
struct BoundedPolygon : std::vector<std::size_t>
{
  static constexpr std::size_t kMaxVertices = 1u << 20;
  void resize(std::size_t n)
  {
    if (n > kMaxVertices)
      throw std::runtime_error("a face has " + std::to_string(n) + " vertices");
    std::vector<std::size_t>::resize(n);
  }
};

SurfaceInput readSurface(std::istream& in, const std::string& format, const std::string& name)
{
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty())
    throw std::runtime_error("'" + name + "' is empty");
  std::vector<detail::CgalKernel::Point_3> pts;
  std::vector<BoundedPolygon> polys;
  bool ok = false;
  try
  {
    std::istringstream is(bytes);
    const auto np = CGAL::parameters::verbose(false);
    if (format == "off")
    {
      checkOffHeaderFitsSize(bytes);
      ok = CGAL::IO::read_OFF(is, pts, polys, np);
    }
    else if (format == "obj")
      ok = CGAL::IO::read_OBJ(is, pts, polys, np);
    else if (format == "ply")
      ok = CGAL::IO::read_PLY(is, pts, polys, np);
    else if (format == "stl")
      ok = CGAL::IO::read_STL(is, pts, polys, np);
    else
      throw std::runtime_error("unknown format '" + format + "' (OFF, OBJ, PLY and STL are read)");
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error("cannot read '" + name + "': " + e.what());
  }
  if (!ok)
    throw std::runtime_error("cannot read '" + name + "': truncated or malformed " + format + " file");
  SurfaceInput s;
  s.points.reserve(pts.size());
  for (const auto& p : pts)
    s.points.push_back({p.x(), p.y(), p.z()});
  s.faces.reserve(polys.size());
  for (const auto& poly : polys)
  {
    std::vector<int> face;
    for (std::size_t v : poly)
      face.push_back(v > static_cast<std::size_t>(std::numeric_limits<int>::max()) ? -1 : static_cast<int>(v));
    s.faces.push_back(face);
  }
  return s;
}

SurfaceInput readSurfaceFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot open '" + path + "'");
  return readSurface(in, lowercaseExtension(path), path);
}

} // namespace isotet
