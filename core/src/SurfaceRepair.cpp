// Opt-in input repair (issue 12) with CGAL's Polygon Mesh Processing. The one CGAL
// translation unit of the repair: the soup steps (merge, degenerate and duplicated
// triangles) work on indices so that an input needing no repair comes back untouched;
// the mesh steps work on a Surface_mesh whose vertex i is input point i, so that vertex
// numbers survive for sharp edges and feature vertices.
#include "isotet/SurfaceRepair.h"

#include "CgalMesh.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/exceptions.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

namespace isotet {

bool isRepairable(InputErrorKind kind)
{
  switch (kind)
  {
    case InputErrorKind::DegenerateTriangle:
    case InputErrorKind::DuplicateTriangle:
    case InputErrorKind::OpenBoundary:
    case InputErrorKind::NonManifoldEdge:
    case InputErrorKind::NonManifoldVertex:
    case InputErrorKind::InconsistentOrientation:
    case InputErrorKind::SelfIntersection:
    case InputErrorKind::NearlyCoincidentFeatures: // the merge tolerance is the same bound
      return true;
    default:
      return false;
  }
}

bool RepairReport::changed() const
{
  return verticesMerged || degenerateTrianglesRemoved || duplicateTrianglesRemoved || trianglesReoriented ||
         verticesSplit || bordersStitched || holesFilled || intersectionsResolved || intersectionsLeft ||
         sharpEdgesDropped || featureVerticesDropped;
}

std::string RepairReport::summary() const
{
  std::ostringstream s;
  s << "Repair Input changed the surface (" << trianglesBefore << " triangles in, " << trianglesAfter << " out):";
  const char* sep = " ";
  auto item = [&](int count, const char* what) {
    if (count == 0)
      return;
    s << sep << what << " " << count;
    sep = ", ";
  };
  item(verticesMerged, "vertices merged");
  item(degenerateTrianglesRemoved, "degenerate triangles removed");
  item(duplicateTrianglesRemoved, "duplicated triangles removed");
  item(trianglesReoriented, "triangles reoriented");
  item(verticesSplit, "vertices split at non-manifold points");
  item(bordersStitched, "border edges stitched");
  item(holesFilled, "holes filled");
  item(holeTrianglesAdded, "triangles added in holes");
  item(intersectionsResolved, "intersecting triangle pairs resolved");
  item(intersectionsLeft, "intersecting triangle pairs left");
  item(sharpEdgesDropped, "sharp edges dropped");
  item(featureVerticesDropped, "feature vertices dropped");
  s << " (merge tolerance " << toleranceUsed << ")";
  return s.str();
}

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = detail::CgalKernel;
using Mesh = detail::CgalSurfaceMesh;
using VertexIndex = Mesh::Vertex_index;
using FaceIndex = Mesh::Face_index;
using HalfedgeIndex = Mesh::Halfedge_index;
using Triangle = std::array<std::size_t, 3>;

/// Union-find over point indices; the root is the smallest index of its set.
class Clusters
{
public:
  explicit Clusters(std::size_t n) : Parent(n) { std::iota(Parent.begin(), Parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t i)
  {
    while (Parent[i] != i)
      i = Parent[i] = Parent[Parent[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      Parent[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<std::size_t> Parent;
};

/// Whether the repair can read the input at all; what it cannot read InputComplex::build
/// refuses with its usual message.
bool readable(const SurfaceInput& s)
{
  const long n = static_cast<long>(s.points.size());
  if (n == 0 || s.faces.empty())
    return false;
  for (const auto& p : s.points)
    for (double c : p)
      if (!std::isfinite(c))
        return false;
  for (const auto& f : s.faces)
  {
    if (f.size() != 3)
      return false;
    for (int v : f)
      if (v < 0 || v >= n)
        return false;
  }
  for (const auto& e : s.sharpEdges)
    if (e[0] < 0 || e[0] >= n || e[1] < 0 || e[1] >= n)
      return false;
  for (int v : s.userFeatureVertices)
    if (v < 0 || v >= n)
      return false;
  return s.patchIds.empty() || s.patchIds.size() == s.faces.size();
}

/// Maps every point used by a face to the smallest-index point of its cluster of points
/// closer than `tolerance` (exact duplicates always merge). A hash grid of cells of the
/// tolerance's size finds the candidates.
std::vector<std::size_t> mergeClosePoints(const SurfaceInput& s, double tolerance, int& merged)
{
  const std::size_t n = s.points.size();
  std::vector<bool> used(n, false);
  for (const auto& f : s.faces)
    for (int v : f)
      used[v] = true;
  Clusters clusters(n);
  const double tol2 = tolerance * tolerance;
  if (tolerance > 0)
  {
    auto cell = [&](const Vec3& p) {
      return std::array<long long, 3>{static_cast<long long>(std::floor(p[0] / tolerance)),
                                      static_cast<long long>(std::floor(p[1] / tolerance)),
                                      static_cast<long long>(std::floor(p[2] / tolerance))};
    };
    std::map<std::array<long long, 3>, std::vector<std::size_t>> grid;
    for (std::size_t i = 0; i < n; ++i)
      if (used[i])
        grid[cell(s.points[i])].push_back(i);
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!used[i])
        continue;
      const auto c = cell(s.points[i]);
      for (long long dx = -1; dx <= 1; ++dx)
        for (long long dy = -1; dy <= 1; ++dy)
          for (long long dz = -1; dz <= 1; ++dz)
          {
            auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == grid.end())
              continue;
            for (std::size_t j : it->second)
              if (j > i)
              {
                const Vec3 d = s.points[j] - s.points[i];
                if (dot(d, d) <= tol2)
                  clusters.unite(i, j);
              }
          }
    }
  }
  else
  {
    std::map<Vec3, std::size_t> first;
    for (std::size_t i = 0; i < n; ++i)
      if (used[i])
      {
        auto [it, inserted] = first.emplace(s.points[i], i);
        if (!inserted)
          clusters.unite(it->second, i);
      }
  }
  std::vector<std::size_t> representative(n);
  merged = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    representative[i] = clusters.find(i);
    merged += used[i] && representative[i] != i ? 1 : 0;
  }
  return representative;
}

/// Counts the orientation flips orient_polygon_soup makes, and the points it duplicates.
struct OrientationVisitor : PMP::Default_orientation_visitor
{
  std::vector<char>* flipped = nullptr;
  void polygon_orientation_reversed(std::size_t id) { (*flipped)[id] ^= 1; }
};

/// Autorefinement splits faces and edges: new faces take their parent's patch. (Split
/// sharp edges stay sharp through the edge_is_constrained_map.)
struct PatchKeepingVisitor : PMP::Corefinement::Default_visitor<Mesh>
{
  Mesh::Property_map<FaceIndex, int> patch;
  Mesh::Property_map<FaceIndex, char> flipped;
  int parentPatch = -1;
  char parentFlipped = 0;
  void before_subface_creations(FaceIndex parent, Mesh&)
  {
    parentPatch = patch[parent];
    parentFlipped = flipped[parent];
  }
  void after_subface_created(FaceIndex child, Mesh&)
  {
    patch[child] = parentPatch;
    flipped[child] = parentFlipped;
  }
};

double signedVolume(const Mesh& mesh, const std::vector<FaceIndex>& faces)
{
  // Relative to one vertex of the component, to keep the sum well conditioned.
  const K::Point_3 o = mesh.point(mesh.target(mesh.halfedge(faces.front())));
  double v = 0;
  for (FaceIndex f : faces)
  {
    const HalfedgeIndex h = mesh.halfedge(f);
    const auto a = mesh.point(mesh.source(h)) - o;
    const auto b = mesh.point(mesh.target(h)) - o;
    const auto c = mesh.point(mesh.target(mesh.next(h))) - o;
    v += CGAL::scalar_product(a, CGAL::cross_product(b, c)) / 6.0;
  }
  return v;
}

Mesh componentMesh(const Mesh& mesh, const std::vector<FaceIndex>& faces)
{
  Mesh part;
  std::map<VertexIndex, VertexIndex> copy;
  for (FaceIndex f : faces)
  {
    std::array<VertexIndex, 3> vs;
    int k = 0;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      auto [it, inserted] = copy.emplace(v, VertexIndex());
      if (inserted)
        it->second = part.add_vertex(mesh.point(v));
      vs[k++] = it->second;
    }
    part.add_face(vs[0], vs[1], vs[2]);
  }
  return part;
}

class SurfaceRepairer
{
public:
  SurfaceRepairer(SurfaceInput& surface, const RepairOptions& options) : Surface(surface), Options(options) {}

  RepairReport run()
  {
    Report.trianglesBefore = Report.trianglesAfter = static_cast<int>(Surface.faces.size());
    if (!readable(Surface))
      return Report;
    Report.ran = true;
    Report.toleranceUsed = tolerance();
    Representative = mergeClosePoints(Surface, Report.toleranceUsed, Report.verticesMerged);
    buildSoup();
    orientSoup();
    if (!buildMesh())
      return Report; // cannot happen after orient_polygon_soup; build() names the problem
    if (!Options.featureAngle)
      markSharpEdges(); // else detected again on the result
    removeZeroAreaTriangles();
    orientByMajority();
    Report.bordersStitched = static_cast<int>(PMP::stitch_borders(M));
    fillHoles();
    orientOutward();
    for (FaceIndex f : M.faces())
      Report.trianglesReoriented += Flipped[f] ? 1 : 0;
    resolveSelfIntersections();
    if (!Report.changed() && !MeshModified)
      return Report; // nothing to do: the input stays exactly as it was
    writeBack();
    if (IntersectionsProcessed && !Options.secondPass)
      mergeRoundingDuplicates();
    return Report;
  }

  /// Autorefinement rounds its exact intersection points to doubles: some land within
  /// 1e-16 of an input vertex they should be. A second pass, without the intersection
  /// step, merges them and removes what became degenerate.
  void mergeRoundingDuplicates()
  {
    RepairOptions again = Options;
    again.secondPass = true;
    const RepairReport second = SurfaceRepairer(Surface, again).run();
    Report.verticesMerged += second.verticesMerged;
    Report.degenerateTrianglesRemoved += second.degenerateTrianglesRemoved;
    Report.duplicateTrianglesRemoved += second.duplicateTrianglesRemoved;
    Report.holesFilled += second.holesFilled;
    Report.holeTrianglesAdded += second.holeTrianglesAdded;
    Report.intersectionsLeft = second.intersectionsLeft;
    Report.trianglesAfter = second.trianglesAfter;
  }

private:
  SurfaceInput& Surface;
  const RepairOptions& Options;
  RepairReport Report;
  std::vector<std::size_t> Representative;
  std::vector<K::Point_3> Points;
  std::vector<Triangle> Soup;
  std::vector<int> SoupPatch;
  std::vector<char> SoupFlipped;
  Mesh M;
  Mesh::Property_map<FaceIndex, int> Patch;
  Mesh::Property_map<FaceIndex, char> Flipped;
  Mesh::Property_map<Mesh::Edge_index, bool> Sharp;
  std::vector<std::array<std::size_t, 2>> GivenSharp;
  bool MeshModified = false;
  bool IntersectionsProcessed = false;

  double tolerance() const
  {
    if (Options.tolerance > 0)
      return Options.tolerance;
    Vec3 lo = Surface.points[Surface.faces[0][0]], hi = lo;
    for (const auto& f : Surface.faces)
      for (int v : f)
        for (int k = 0; k < 3; ++k)
        {
          lo[k] = std::min(lo[k], Surface.points[v][k]);
          hi[k] = std::max(hi[k], Surface.points[v][k]);
        }
    return 1e-6 * norm(hi - lo);
  }

  /// Merged indices; triangles that repeat a vertex, or repeat another triangle's vertex
  /// set (whatever its orientation), are removed.
  void buildSoup()
  {
    Points.reserve(Surface.points.size());
    for (const auto& p : Surface.points)
      Points.push_back(detail::toCgal(p));
    std::set<Triangle> seen;
    for (std::size_t f = 0; f < Surface.faces.size(); ++f)
    {
      Triangle t;
      for (int k = 0; k < 3; ++k)
        t[k] = Representative[Surface.faces[f][k]];
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      {
        ++Report.degenerateTrianglesRemoved;
        continue;
      }
      Triangle key = t;
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second)
      {
        ++Report.duplicateTrianglesRemoved;
        continue;
      }
      Soup.push_back(t);
      SoupPatch.push_back(Surface.patchIds.empty() ? -1 : Surface.patchIds[f]);
    }
  }

  /// Consistent orientation per sheet; points where sheets meet non-manifoldly are
  /// duplicated (appended), which separates the sheets.
  void orientSoup()
  {
    SoupFlipped.assign(Soup.size(), 0);
    OrientationVisitor visitor;
    visitor.flipped = &SoupFlipped;
    const std::size_t before = Points.size();
    PMP::orient_polygon_soup(Points, Soup, CGAL::parameters::visitor(visitor));
    Report.verticesSplit = static_cast<int>(Points.size() - before);
  }

  /// Back to a copy of the mesh; the property maps are handles into the mesh: fetched again.
  void restore(const Mesh& copy)
  {
    M = copy;
    attachProperties();
  }

  void attachProperties()
  {
    Patch = M.add_property_map<FaceIndex, int>("f:isotet_patch", -1).first;
    Flipped = M.add_property_map<FaceIndex, char>("f:isotet_flipped", 0).first;
    Sharp = M.add_property_map<Mesh::Edge_index, bool>("e:isotet_sharp", false).first;
  }

  bool buildMesh()
  {
    for (const auto& p : Points)
      M.add_vertex(p);
    attachProperties();
    for (std::size_t i = 0; i < Soup.size(); ++i)
    {
      const auto& t = Soup[i];
      const FaceIndex f = M.add_face(VertexIndex(t[0]), VertexIndex(t[1]), VertexIndex(t[2]));
      if (f == Mesh::null_face())
        return false;
      Patch[f] = SoupPatch[i];
      Flipped[f] = SoupFlipped[i];
    }
    return true;
  }

  void markSharpEdges()
  {
    std::set<std::array<std::size_t, 2>> given;
    for (const auto& e : Surface.sharpEdges)
    {
      std::size_t a = Representative[e[0]], b = Representative[e[1]];
      if (a == b)
      {
        ++Report.sharpEdgesDropped;
        continue;
      }
      if (!given.insert({std::min(a, b), std::max(a, b)}).second)
        continue;
      const HalfedgeIndex h = M.halfedge(VertexIndex(a), VertexIndex(b));
      if (h == Mesh::null_halfedge())
      {
        ++Report.sharpEdgesDropped;
        continue;
      }
      Sharp[M.edge(h)] = true;
      GivenSharp.push_back({a, b});
    }
  }

  void removeZeroAreaTriangles()
  {
    std::vector<FaceIndex> degenerate;
    PMP::degenerate_faces(M, std::back_inserter(degenerate));
    if (degenerate.empty())
      return;
    Report.degenerateTrianglesRemoved += static_cast<int>(degenerate.size());
    MeshModified = true;
    PMP::remove_degenerate_faces(M);
  }

  /// orient_polygon_soup starts each sheet from an arbitrary triangle: keep the
  /// orientation most of the sheet's triangles had.
  void orientByMajority()
  {
    for (const auto& faces : sheets())
    {
      const auto flips = std::count_if(faces.begin(), faces.end(), [&](FaceIndex f) { return Flipped[f] != 0; });
      if (2 * static_cast<std::size_t>(flips) > faces.size())
        reverse(faces);
    }
  }

  /// Closed outermost sheets face outward (after hole filling closed them); an inward
  /// inner sheet is a cavity and an outward one a sub-domain: both kept.
  void orientOutward()
  {
    const auto components = sheets();
    std::vector<std::size_t> inward;
    for (std::size_t c = 0; c < components.size(); ++c)
      if (closed(components[c]) && signedVolume(M, components[c]) < 0)
        inward.push_back(c);
    for (std::size_t c : inward)
      if (!enclosedByAnother(components, c))
        reverse(components[c]);
  }

  std::vector<std::vector<FaceIndex>> sheets()
  {
    auto ids = M.add_property_map<FaceIndex, std::size_t>("f:isotet_sheet", 0).first;
    const std::size_t n = PMP::connected_components(M, ids);
    std::vector<std::vector<FaceIndex>> faces(n);
    for (FaceIndex f : M.faces())
      faces[ids[f]].push_back(f);
    M.remove_property_map(ids);
    return faces;
  }

  void reverse(const std::vector<FaceIndex>& faces)
  {
    PMP::reverse_face_orientations(faces, M);
    for (FaceIndex f : faces)
      Flipped[f] ^= 1;
  }

  bool closed(const std::vector<FaceIndex>& faces) const
  {
    for (FaceIndex f : faces)
      for (HalfedgeIndex h : CGAL::halfedges_around_face(M.halfedge(f), M))
        if (M.is_border(M.opposite(h)))
          return false;
    return true;
  }

  /// Every vertex of sheet c strictly inside one other closed sheet. (Sheets that
  /// intersect are only partly inside each other: they count as outermost.)
  bool enclosedByAnother(const std::vector<std::vector<FaceIndex>>& components, std::size_t c) const
  {
    std::set<VertexIndex> vertices;
    for (FaceIndex f : components[c])
      for (VertexIndex v : CGAL::vertices_around_face(M.halfedge(f), M))
        vertices.insert(v);
    for (std::size_t other = 0; other < components.size(); ++other)
    {
      if (other == c || !closed(components[other]))
        continue;
      const Mesh part = componentMesh(M, components[other]);
      CGAL::Side_of_triangle_mesh<Mesh, K> side(part);
      if (std::all_of(vertices.begin(), vertices.end(),
                      [&](VertexIndex v) { return side(M.point(v)) == CGAL::ON_BOUNDED_SIDE; }))
        return true;
    }
    return false;
  }

  void fillHoles()
  {
    std::vector<HalfedgeIndex> cycles;
    PMP::extract_boundary_cycles(M, std::back_inserter(cycles));
    if (cycles.empty())
      return;
    auto components = sheets();
    std::map<FaceIndex, std::size_t> sheetSize;
    for (const auto& faces : components)
      for (FaceIndex f : faces)
        sheetSize[f] = faces.size();
    for (HalfedgeIndex h : cycles)
    {
      int edges = 0;
      for (HalfedgeIndex g : CGAL::halfedges_around_face(h, M))
      {
        (void)g;
        ++edges;
      }
      const std::size_t faces = sheetSize[M.face(M.opposite(h))];
      const std::string where = "the hole along edge (" + std::to_string(vertexNumber(M.source(h))) + ", " +
                                std::to_string(vertexNumber(M.target(h))) + ") has " + std::to_string(edges) +
                                " boundary edges";
      if (edges > Options.maxHoleEdges)
        throw InputError(InputErrorKind::OpenBoundary,
                         where + ", more than the " + std::to_string(Options.maxHoleEdges) +
                           " that Max Hole Edges (isotet-mesh --max-hole-edges) lets the repair fill");
      // Closing the whole border of a sheet (an open patch, not a hole in a closed
      // surface) would give a sheet that bounds no volume.
      if (static_cast<std::size_t>(edges) >= faces)
        throw InputError(InputErrorKind::OpenBoundary,
                         where + " and its sheet only " + std::to_string(faces) +
                           " triangles: it is an open sheet, not a hole the repair can fill");
      std::vector<FaceIndex> added;
      PMP::triangulate_hole(M, h, std::back_inserter(added));
      if (added.empty())
        continue; // left open: InputComplex::build reports it
      MeshModified = true;
      ++Report.holesFilled;
      Report.holeTrianglesAdded += static_cast<int>(added.size());
      for (FaceIndex f : added)
      {
        Patch[f] = -1;
        Flipped[f] = 0;
      }
    }
  }

  std::vector<std::pair<FaceIndex, FaceIndex>> intersectingPairs() const
  {
    std::vector<std::pair<FaceIndex, FaceIndex>> pairs;
    PMP::self_intersections(M, std::back_inserter(pairs));
    return pairs;
  }

  int countIntersections() const { return static_cast<int>(intersectingPairs().size()); }

  /// CGAL 5.5's autorefinement dereferences a null point (SIGSEGV, found by fuzzing) on
  /// some overlaps of coplanar triangles: such pairs are left to the local remeshing.
  bool anyCoplanar(const std::vector<std::pair<FaceIndex, FaceIndex>>& pairs) const
  {
    for (const auto& [f, g] : pairs)
    {
      std::vector<K::Point_3> p;
      for (FaceIndex h : {f, g})
        for (VertexIndex v : CGAL::vertices_around_face(M.halfedge(h), M))
          p.push_back(M.point(v));
      if (CGAL::coplanar(p[0], p[1], p[2], p[3]) && CGAL::coplanar(p[0], p[1], p[2], p[4]) &&
          CGAL::coplanar(p[0], p[1], p[2], p[5]))
        return true;
    }
    return false;
  }

  void resolveSelfIntersections()
  {
    const auto pairs = intersectingPairs();
    const int before = static_cast<int>(pairs.size());
    if (before == 0)
      return;
    if (Options.secondPass || !Options.resolveSelfIntersections)
    {
      Report.intersectionsLeft = before;
      return;
    }
    IntersectionsProcessed = true;
    // Autorefinement decides what is inside from the orientation: only for closed sheets.
    if (CGAL::is_closed(M))
    {
      MeshModified = true;
      // Both CGAL steps are experimental and throw on configurations they do not handle
      // (e.g. "Non-handled triple intersection"): each starts from the mesh as it was.
      const Mesh before = M;
      bool fixed = false;
      if (!anyCoplanar(pairs))
      {
        try
        {
          PatchKeepingVisitor visitor;
          visitor.patch = Patch;
          visitor.flipped = Flipped;
          fixed = PMP::experimental::autorefine_and_remove_self_intersections(
                    M, CGAL::parameters::visitor(visitor).edge_is_constrained_map(Sharp)) ||
                  countIntersections() == 0;
        }
        catch (const std::exception&)
        {
        }
      }
      if (!fixed)
      {
        restore(before);
        try
        {
          PMP::experimental::remove_self_intersections(M);
        }
        catch (const std::exception&)
        {
          restore(before);
        }
      }
    }
    Report.intersectionsLeft = countIntersections();
    Report.intersectionsResolved = Report.intersectionsLeft == 0 ? before : 0;
  }

  /// Input point numbers survive in the mesh (vertex i is point i); duplicates appended
  /// by the orientation and points made by the repair get numbers after them.
  std::size_t vertexNumber(VertexIndex v) const { return static_cast<std::size_t>(v.idx()); }

  void writeBack()
  {
    // Patch ids of new faces (filled holes) from their neighbours, sweep after sweep.
    for (bool again = true; again;)
    {
      again = false;
      for (FaceIndex f : M.faces())
        if (Patch[f] < 0)
          for (HalfedgeIndex h : CGAL::halfedges_around_face(M.halfedge(f), M))
          {
            const FaceIndex g = M.face(M.opposite(h));
            if (g != Mesh::null_face() && Patch[g] >= 0)
            {
              Patch[f] = Patch[g];
              again = true;
              break;
            }
          }
    }
    std::map<VertexIndex, int> number;
    SurfaceInput out;
    auto index = [&](VertexIndex v) {
      auto [it, inserted] = number.emplace(v, static_cast<int>(out.points.size()));
      if (inserted)
        out.points.push_back(detail::fromCgal(M.point(v)));
      return it->second;
    };
    // Numbered in the order of the input's points (std::map on the index).
    std::set<VertexIndex> used;
    for (FaceIndex f : M.faces())
      for (VertexIndex v : CGAL::vertices_around_face(M.halfedge(f), M))
        used.insert(v);
    for (VertexIndex v : used)
      index(v);
    for (FaceIndex f : M.faces())
    {
      std::vector<int> face;
      for (VertexIndex v : CGAL::vertices_around_face(M.halfedge(f), M))
        face.push_back(number.at(v));
      out.faces.push_back(face);
      if (!Surface.patchIds.empty())
        out.patchIds.push_back(std::max(Patch[f], 0));
    }
    if (Options.featureAngle)
    {
      out.sharpEdges = detectSharpEdges(out.points, out.faces, *Options.featureAngle);
    }
    else
    {
      for (Mesh::Edge_index e : M.edges())
        if (Sharp[e])
        {
          const VertexIndex a = M.vertex(e, 0), b = M.vertex(e, 1);
          if (used.count(a) && used.count(b))
            out.sharpEdges.push_back({number.at(a), number.at(b)});
        }
      // A given edge whose endpoint is gone is dropped; one split by the autorefinement
      // survives as its pieces.
      for (const auto& [a, b] : GivenSharp)
        if (!used.count(VertexIndex(a)) || !used.count(VertexIndex(b)))
          ++Report.sharpEdgesDropped;
    }
    std::set<int> features;
    for (int v : Surface.userFeatureVertices)
    {
      auto it = number.find(VertexIndex(Representative[v]));
      if (it == number.end())
        ++Report.featureVerticesDropped;
      else if (features.insert(it->second).second)
        out.userFeatureVertices.push_back(it->second);
    }
    Report.trianglesAfter = static_cast<int>(out.faces.size());
    Surface = std::move(out);
  }
};

} // namespace

RepairReport repairSurface(SurfaceInput& surface, const RepairOptions& options)
{
  // CGAL reports the configurations a step cannot handle by throwing (preconditions,
  // assertions): the input is left as it was and the caller gets a plain error.
  SurfaceInput work = surface;
  try
  {
    const RepairReport report = SurfaceRepairer(work, options).run();
    surface = std::move(work);
    return report;
  }
  catch (const CGAL::Failure_exception& e)
  {
    const std::string detail = e.message().empty() ? e.expression() : e.expression() + ": " + e.message();
    throw std::runtime_error("Repair Input failed inside CGAL (" + detail + "); the input is left unrepaired");
  }
}

} // namespace isotet
