// Input complex (paper 2.1): validation of the triangle surface, then its analysis into
// feature vertices, creases, patches and nested components.
#include "isotet/InputComplex.h"

#include "CgalSurfaceChecks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace isotet {

const char* toString(InputErrorKind kind)
{
  switch (kind)
  {
    case InputErrorKind::EmptyInput: return "empty input";
    case InputErrorKind::NotTriangle: return "not a triangle";
    case InputErrorKind::IndexOutOfRange: return "index out of range";
    case InputErrorKind::NonFiniteCoordinate: return "non-finite coordinate";
    case InputErrorKind::DegenerateTriangle: return "degenerate triangle";
    case InputErrorKind::DuplicateTriangle: return "duplicated triangle";
    case InputErrorKind::OpenBoundary: return "open surface";
    case InputErrorKind::NonManifoldEdge: return "non-manifold edge";
    case InputErrorKind::NonManifoldVertex: return "non-manifold vertex";
    case InputErrorKind::InconsistentOrientation: return "inconsistent orientation";
    case InputErrorKind::SelfIntersection: return "self-intersection";
    case InputErrorKind::SharpEdgeNotOnSurface: return "sharp edge not on the surface";
    case InputErrorKind::InvalidFeatureVertex: return "invalid feature vertex";
    case InputErrorKind::InvalidPatchIds: return "invalid patch ids";
    case InputErrorKind::NearlyCoincidentFeatures: return "nearly coincident feature vertices";
    case InputErrorKind::FoldedSurface: return "folded surface";
  }
  return "input error";
}

const char* toString(FeatureKind kind)
{
  switch (kind)
  {
    case FeatureKind::Corner: return "corner";
    case FeatureKind::Dart: return "dart";
    case FeatureKind::Tip: return "tip";
    case FeatureKind::Cusp: return "cusp";
  }
  return "feature";
}

namespace {

using Edge = std::pair<int, int>; // undirected, first < second

Edge undirected(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

std::string edgeName(const Edge& e)
{
  return "(" + std::to_string(e.first) + ", " + std::to_string(e.second) + ")";
}

[[noreturn]] void fail(InputErrorKind kind, const std::string& detail) { throw InputError(kind, detail); }

/// The faces using one undirected edge, with the direction each traverses it.
struct EdgeUse
{
  int face;
  bool forward; // traversed from first to second
};

/// Simple union-find for connected components.
class DisjointSets
{
public:
  explicit DisjointSets(int n) : Parent(n) { std::iota(Parent.begin(), Parent.end(), 0); }
  int find(int i)
  {
    while (Parent[i] != i)
      i = Parent[i] = Parent[Parent[i]];
    return i;
  }
  void unite(int a, int b) { Parent[find(a)] = find(b); }

private:
  std::vector<int> Parent;
};

} // namespace

/// Builds an InputComplex step by step; each step is one concern of paper 2.1.
class InputComplexBuilder
{
public:
  InputComplexBuilder(const SurfaceInput& in, InputComplex& out) : In(in), Out(out) {}

  void run()
  {
    checkShapeOfInput();
    checkTriangles();
    buildEdgeMap();
    checkEdgesAndOrientation();
    checkVertexManifoldness();
    collectSharpEdges();
    checkSelfIntersection();
    computeBounds();
    checkFolds();
    findComponentsAndNesting();
    deriveFeatureVertices();
    checkFeatureSpacing();
    chainCreases();
    numberPatches();
  }

private:
  const SurfaceInput& In;
  InputComplex& Out;
  std::map<Edge, std::vector<EdgeUse>> EdgeFaces;
  std::vector<Edge> EdgeOrder; // undirected edges in order of first appearance
  std::set<Edge> Sharp;

  void checkShapeOfInput()
  {
    if (In.points.empty() || In.faces.empty())
      fail(InputErrorKind::EmptyInput, "the surface has " + std::to_string(In.points.size()) + " points and " +
                                         std::to_string(In.faces.size()) + " faces");
    const int n = static_cast<int>(In.points.size());
    for (size_t f = 0; f < In.faces.size(); ++f)
    {
      if (In.faces[f].size() != 3)
        fail(InputErrorKind::NotTriangle,
             "face " + std::to_string(f) + " has " + std::to_string(In.faces[f].size()) + " vertices");
      for (int v : In.faces[f])
        if (v < 0 || v >= n)
          fail(InputErrorKind::IndexOutOfRange, "face " + std::to_string(f) + " refers to vertex " +
                                                  std::to_string(v) + " but there are " + std::to_string(n) +
                                                  " points");
    }
    for (int i = 0; i < n; ++i)
      for (double c : In.points[i])
        if (!std::isfinite(c))
        {
          std::ostringstream s;
          s << "point " << i << " is (" << In.points[i][0] << ", " << In.points[i][1] << ", " << In.points[i][2]
            << ")";
          fail(InputErrorKind::NonFiniteCoordinate, s.str());
        }
    Out.Points = In.points;
    for (const auto& f : In.faces)
      Out.Triangles.push_back({f[0], f[1], f[2]});
  }

  void checkTriangles()
  {
    std::map<std::array<int, 3>, int> seen;
    for (size_t f = 0; f < Out.Triangles.size(); ++f)
    {
      const auto& t = Out.Triangles[f];
      const std::string name = "triangle " + std::to_string(f) + " (" + std::to_string(t[0]) + ", " +
                               std::to_string(t[1]) + ", " + std::to_string(t[2]) + ")";
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        fail(InputErrorKind::DegenerateTriangle, name + " repeats a vertex");
      if (detail::collinear(Out.Points[t[0]], Out.Points[t[1]], Out.Points[t[2]]))
        fail(InputErrorKind::DegenerateTriangle, name + " has zero area");
      std::array<int, 3> key = t;
      std::sort(key.begin(), key.end());
      auto [it, inserted] = seen.emplace(key, static_cast<int>(f));
      if (!inserted)
        fail(InputErrorKind::DuplicateTriangle, name + " duplicates triangle " + std::to_string(it->second));
    }
  }

  void buildEdgeMap()
  {
    for (size_t f = 0; f < Out.Triangles.size(); ++f)
      for (int k = 0; k < 3; ++k)
      {
        const int a = Out.Triangles[f][k], b = Out.Triangles[f][(k + 1) % 3];
        const Edge e = undirected(a, b);
        auto& uses = EdgeFaces[e];
        if (uses.empty())
          EdgeOrder.push_back(e);
        uses.push_back({static_cast<int>(f), a == e.first});
      }
  }

  void checkEdgesAndOrientation()
  {
    for (const Edge& e : EdgeOrder)
    {
      const auto& uses = EdgeFaces[e];
      if (uses.size() == 1)
        fail(InputErrorKind::OpenBoundary, "edge " + edgeName(e) + " belongs to triangle " +
                                             std::to_string(uses[0].face) + " only");
      if (uses.size() > 2)
      {
        std::string faces;
        for (const auto& u : uses)
          faces += (faces.empty() ? "" : ", ") + std::to_string(u.face);
        fail(InputErrorKind::NonManifoldEdge,
             "edge " + edgeName(e) + " is shared by " + std::to_string(uses.size()) + " triangles (" + faces + ")");
      }
    }
    for (const Edge& e : EdgeOrder)
    {
      const auto& uses = EdgeFaces[e];
      if (uses[0].forward == uses[1].forward)
        fail(InputErrorKind::InconsistentOrientation, "triangles " + std::to_string(uses[0].face) + " and " +
                                                        std::to_string(uses[1].face) +
                                                        " traverse edge " + edgeName(e) + " in the same direction");
    }
  }

  void checkVertexManifoldness()
  {
    // With manifold edges, the triangles around a vertex form one or more closed fans;
    // more than one fan means several sheets touch at that vertex.
    std::vector<std::vector<int>> vertexFaces(Out.Points.size());
    for (size_t f = 0; f < Out.Triangles.size(); ++f)
      for (int v : Out.Triangles[f])
        vertexFaces[v].push_back(static_cast<int>(f));
    for (size_t v = 0; v < vertexFaces.size(); ++v)
      if (!vertexFaces[v].empty() && countFans(static_cast<int>(v), vertexFaces[v]) > 1)
        fail(InputErrorKind::NonManifoldVertex,
             "vertex " + std::to_string(v) + " joins separate fans of triangles (sheets touch at a point)");
  }

  int countFans(int v, const std::vector<int>& faces)
  {
    std::set<int> unvisited(faces.begin(), faces.end());
    int fans = 0;
    while (!unvisited.empty())
    {
      ++fans;
      std::vector<int> stack{*unvisited.begin()};
      unvisited.erase(unvisited.begin());
      while (!stack.empty())
      {
        const int f = stack.back();
        stack.pop_back();
        for (int w : Out.Triangles[f])
        {
          if (w == v)
            continue;
          for (const auto& u : EdgeFaces[undirected(v, w)])
            if (unvisited.erase(u.face))
              stack.push_back(u.face);
        }
      }
    }
    return fans;
  }

  void collectSharpEdges()
  {
    const int n = static_cast<int>(Out.Points.size());
    for (size_t i = 0; i < In.sharpEdges.size(); ++i)
    {
      const auto& s = In.sharpEdges[i];
      const std::string name = "sharp edge " + std::to_string(i) + " (" + std::to_string(s[0]) + ", " +
                               std::to_string(s[1]) + ")";
      if (s[0] < 0 || s[0] >= n || s[1] < 0 || s[1] >= n)
        fail(InputErrorKind::IndexOutOfRange, name + " refers to a vertex outside the " + std::to_string(n) +
                                                " points");
      if (!EdgeFaces.count(undirected(s[0], s[1])))
        fail(InputErrorKind::SharpEdgeNotOnSurface, name + " is not an edge of the surface");
      Sharp.insert(undirected(s[0], s[1]));
    }
    for (int v : In.userFeatureVertices)
      if (v < 0 || v >= n)
        fail(InputErrorKind::InvalidFeatureVertex,
             "feature vertex " + std::to_string(v) + " is outside the " + std::to_string(n) + " points");
    if (!In.patchIds.empty())
    {
      if (In.patchIds.size() != Out.Triangles.size())
        fail(InputErrorKind::InvalidPatchIds, std::to_string(In.patchIds.size()) + " patch ids given for " +
                                                std::to_string(Out.Triangles.size()) + " triangles");
      // Where given patches meet, the boundary is a crease: the topology criterion needs
      // every patch border to be one.
      for (const Edge& e : EdgeOrder)
      {
        const auto& uses = EdgeFaces[e];
        if (In.patchIds[uses[0].face] != In.patchIds[uses[1].face])
          Sharp.insert(e);
      }
    }
  }

  void checkSelfIntersection()
  {
    if (auto pair = detail::findSelfIntersection(Out.Points, Out.Triangles))
      fail(InputErrorKind::SelfIntersection,
           "triangles " + std::to_string(pair->first) + " and " + std::to_string(pair->second) + " intersect");
  }

  void computeBounds()
  {
    Box3 box;
    bool first = true;
    for (const auto& t : Out.Triangles)
      for (int v : t)
      {
        const Vec3& p = Out.Points[v];
        for (int k = 0; k < 3; ++k)
        {
          box.min[k] = first ? p[k] : std::min(box.min[k], p[k]);
          box.max[k] = first ? p[k] : std::max(box.max[k], p[k]);
        }
        first = false;
      }
    Out.Bounds = box;
  }

  /// Refinement resolves every feature it is given: two corners 1e-7 apart, or a wedge
  /// of one degree, call for edges that small and the run does not end in useful time
  /// (issue 12). Refused here, with numbers, instead.
  static constexpr double MinFoldDegrees = 2.0;
  static constexpr double MinFeatureSpacing = 1e-6; ///< of the bbox diagonal, Repair Input's tolerance

  void checkFolds()
  {
    const double limit = -std::cos(MinFoldDegrees * std::acos(-1.0) / 180.0);
    auto normal = [&](int f) {
      const auto& t = Out.Triangles[f];
      const Vec3 n = cross(Out.Points[t[1]] - Out.Points[t[0]], Out.Points[t[2]] - Out.Points[t[0]]);
      return (1.0 / norm(n)) * n;
    };
    for (const Edge& e : EdgeOrder)
    {
      const auto& uses = EdgeFaces[e];
      const double c = dot(normal(uses[0].face), normal(uses[1].face));
      if (c < limit)
      {
        std::ostringstream s;
        s << "triangles " << uses[0].face << " and " << uses[1].face << " meet at edge " << edgeName(e)
          << " at a dihedral angle of " << std::acos(std::max(-1.0, -c)) * 180.0 / std::acos(-1.0)
          << " degrees (or its complement to 360); IsoTet meshes angles of at least " << MinFoldDegrees
          << " degrees";
        fail(InputErrorKind::FoldedSurface, s.str());
      }
    }
  }

  void checkFeatureSpacing()
  {
    // Sorted by x, each feature vertex is compared with those within the bound in x.
    const double bound = MinFeatureSpacing * Out.Bounds.diagonal();
    std::vector<int> order;
    for (const auto& f : Out.Features)
      order.push_back(f.vertex);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return Out.Points[a][0] < Out.Points[b][0]; });
    for (size_t i = 0; i < order.size(); ++i)
      for (size_t j = i + 1; j < order.size() && Out.Points[order[j]][0] - Out.Points[order[i]][0] <= bound; ++j)
      {
        const double d = distance(Out.Points[order[i]], Out.Points[order[j]]);
        if (d <= bound)
        {
          std::ostringstream s;
          s << "vertices " << std::min(order[i], order[j]) << " and " << std::max(order[i], order[j]) << " are "
            << d << " apart, less than " << MinFeatureSpacing << " of the bounding-box diagonal";
          fail(InputErrorKind::NearlyCoincidentFeatures, s.str());
        }
      }
  }

  double signedVolume(const std::vector<int>& triangles) const
  {
    // Relative to the box centre, to keep the sum well conditioned far from the origin.
    const Vec3 o = 0.5 * (Out.Bounds.min + Out.Bounds.max);
    double v = 0;
    for (int f : triangles)
    {
      const auto& t = Out.Triangles[f];
      v += dot(Out.Points[t[0]] - o, cross(Out.Points[t[1]] - o, Out.Points[t[2]] - o)) / 6.0;
    }
    return v;
  }

  void findComponentsAndNesting()
  {
    const int nt = static_cast<int>(Out.Triangles.size());
    DisjointSets sheets(nt);
    for (const Edge& e : EdgeOrder)
      sheets.unite(EdgeFaces[e][0].face, EdgeFaces[e][1].face);
    std::map<int, int> componentOfRoot;
    std::vector<std::vector<int>> members;
    for (int f = 0; f < nt; ++f)
    {
      auto [it, inserted] = componentOfRoot.emplace(sheets.find(f), static_cast<int>(members.size()));
      if (inserted)
        members.emplace_back();
      members[it->second].push_back(f);
    }
    const auto encloses = detail::componentEnclosure(Out.Points, Out.Triangles, members);
    const int nc = static_cast<int>(members.size());
    Out.Components.resize(nc);
    for (int c = 0; c < nc; ++c)
    {
      auto& comp = Out.Components[c];
      comp.triangles = members[c];
      comp.enclosedVolume = signedVolume(members[c]);
      for (int a = 0; a < nc; ++a)
        if (a != c && encloses[a][c])
        {
          ++comp.depth;
          if (comp.parent < 0 || std::abs(signedVolume(members[a])) < std::abs(signedVolume(members[comp.parent])))
            comp.parent = a;
        }
    }
    // An outermost sheet facing inward would describe an unbounded domain: flip it.
    for (int c = 0; c < nc; ++c)
    {
      auto& comp = Out.Components[c];
      if (comp.parent < 0 && comp.enclosedVolume < 0)
      {
        for (int f : comp.triangles)
          std::swap(Out.Triangles[f][1], Out.Triangles[f][2]);
        comp.enclosedVolume = -comp.enclosedVolume;
        Out.Warnings.push_back("component " + std::to_string(c) +
                               " faced inward; it is outermost, so its orientation was flipped");
      }
    }
    // Inside an outward sheet is material (its own sub-domain); inside an inward inner
    // sheet is a cavity (paper Fig. 8: nested surfaces bound cavities or sub-domains).
    for (int c = 0; c < nc; ++c)
    {
      auto& comp = Out.Components[c];
      comp.boundsCavity = comp.enclosedVolume < 0;
      comp.insideSubdomain = comp.boundsCavity ? 0 : ++Out.SubdomainCount;
    }
  }

  void deriveFeatureVertices()
  {
    const size_t n = Out.Points.size();
    std::vector<int> valence(n, 0);
    for (const Edge& e : Sharp)
    {
      ++valence[e.first];
      ++valence[e.second];
    }
    Out.VertexFeature.assign(n, -1);
    std::set<int> user(In.userFeatureVertices.begin(), In.userFeatureVertices.end());
    for (size_t v = 0; v < n; ++v)
    {
      FeatureKind kind;
      if (valence[v] >= 3)
        kind = FeatureKind::Corner;
      else if (valence[v] == 1)
        kind = FeatureKind::Dart;
      else if (user.count(static_cast<int>(v)))
        kind = valence[v] == 0 ? FeatureKind::Tip : FeatureKind::Cusp;
      else
        continue;
      Out.VertexFeature[v] = static_cast<int>(Out.Features.size());
      Out.Features.push_back({static_cast<int>(v), kind});
    }
  }

  void chainCreases()
  {
    const size_t n = Out.Points.size();
    std::vector<std::vector<int>> sharpNeighbours(n);
    for (const Edge& e : Sharp)
    {
      sharpNeighbours[e.first].push_back(e.second);
      sharpNeighbours[e.second].push_back(e.first);
    }
    for (auto& nb : sharpNeighbours)
      std::sort(nb.begin(), nb.end());
    std::set<Edge> visited;
    auto walk = [&](int start, int next) {
      Crease crease;
      crease.vertices.push_back(start);
      int prev = start, cur = next;
      visited.insert(undirected(prev, cur));
      while (Out.VertexFeature[cur] < 0 && cur != start)
      {
        crease.vertices.push_back(cur);
        // A non-feature crease vertex has exactly two sharp neighbours.
        const int after = sharpNeighbours[cur][0] == prev ? sharpNeighbours[cur][1] : sharpNeighbours[cur][0];
        prev = cur;
        cur = after;
        visited.insert(undirected(prev, cur));
      }
      if (cur == start && Out.VertexFeature[start] < 0)
        crease.closed = true;
      else
        crease.vertices.push_back(cur);
      return crease;
    };
    // Open creases first, from each feature vertex, in vertex order (deterministic).
    for (const auto& fv : Out.Features)
      for (int w : sharpNeighbours[fv.vertex])
        if (!visited.count(undirected(fv.vertex, w)))
          Out.Creases.push_back(walk(fv.vertex, w));
    // What remains are cycles without feature vertices.
    for (size_t v = 0; v < n; ++v)
      for (int w : sharpNeighbours[v])
        if (!visited.count(undirected(static_cast<int>(v), w)))
          Out.Creases.push_back(walk(static_cast<int>(v), w));

    Out.VertexCrease.assign(n, -1);
    Out.VertexLocations.assign(n, VertexLocation::Surface);
    for (size_t c = 0; c < Out.Creases.size(); ++c)
    {
      const Crease& crease = Out.Creases[c];
      for (int i = 0; i < crease.segmentCount(); ++i)
      {
        const auto s = crease.segment(i);
        Out.SharpEdges.push_back({s, static_cast<int>(c)});
      }
      for (int v : crease.vertices)
        if (Out.VertexFeature[v] < 0)
        {
          Out.VertexCrease[v] = static_cast<int>(c);
          Out.VertexLocations[v] = VertexLocation::Crease;
        }
    }
    for (const auto& fv : Out.Features)
      Out.VertexLocations[fv.vertex] = VertexLocation::Feature;
  }

  void numberPatches()
  {
    const int nt = static_cast<int>(Out.Triangles.size());
    Out.TrianglePatch.assign(nt, -1);
    if (!In.patchIds.empty())
    {
      // Given ids are kept as labels but renumbered densely, in order of appearance; a
      // label used by two disconnected regions still names one patch.
      std::map<int, int> dense;
      for (int f = 0; f < nt; ++f)
      {
        auto [it, inserted] = dense.emplace(In.patchIds[f], static_cast<int>(dense.size()));
        Out.TrianglePatch[f] = it->second;
      }
      Out.PatchCount = static_cast<int>(dense.size());
      return;
    }
    DisjointSets patches(nt);
    for (const Edge& e : EdgeOrder)
      if (!Sharp.count(e))
        patches.unite(EdgeFaces[e][0].face, EdgeFaces[e][1].face);
    std::map<int, int> dense;
    for (int f = 0; f < nt; ++f)
    {
      auto [it, inserted] = dense.emplace(patches.find(f), static_cast<int>(dense.size()));
      Out.TrianglePatch[f] = it->second;
    }
    Out.PatchCount = static_cast<int>(dense.size());
  }
};

InputComplex InputComplex::build(const SurfaceInput& input)
{
  InputComplex complex;
  InputComplexBuilder(input, complex).run();
  return complex;
}

Similarity InputComplex::canonicalFrame() const
{
  Similarity frame;
  double extent = 0;
  for (int k = 0; k < 3; ++k)
  {
    frame.origin[k] = 0.5 * (Bounds.min[k] + Bounds.max[k]);
    extent = std::max(extent, Bounds.max[k] - Bounds.min[k]);
  }
  frame.scale = extent > 0 ? extent : 1.0;
  return frame;
}

InputComplex InputComplex::inFrame(const Similarity& frame) const
{
  InputComplex local = *this;
  for (auto& p : local.Points)
    p = frame.toLocal(p);
  local.Bounds = {frame.toLocal(Bounds.min), frame.toLocal(Bounds.max)};
  const double volumeScale = frame.scale * frame.scale * frame.scale;
  for (auto& c : local.Components)
    c.enclosedVolume /= volumeScale;
  return local;
}

std::vector<std::array<int, 2>> detectSharpEdges(const std::vector<Vec3>& points,
                                                 const std::vector<std::vector<int>>& faces, double angleDegrees)
{
  const int n = static_cast<int>(points.size());
  std::map<Edge, std::vector<int>> edgeFaces;
  std::vector<Edge> order;
  std::vector<Vec3> normals(faces.size(), Vec3{0, 0, 0});
  for (size_t f = 0; f < faces.size(); ++f)
  {
    const auto& t = faces[f];
    if (t.size() != 3 || std::any_of(t.begin(), t.end(), [n](int v) { return v < 0 || v >= n; }))
      continue;
    normals[f] = cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    for (int k = 0; k < 3; ++k)
    {
      const Edge e = undirected(t[k], t[(k + 1) % 3]);
      auto& list = edgeFaces[e];
      if (list.empty())
        order.push_back(e);
      list.push_back(static_cast<int>(f));
    }
  }
  const double threshold = std::cos(angleDegrees * std::acos(-1.0) / 180.0);
  std::vector<std::array<int, 2>> sharp;
  for (const Edge& e : order)
  {
    const auto& list = edgeFaces[e];
    if (list.size() != 2)
      continue;
    const Vec3& a = normals[list[0]];
    const Vec3& b = normals[list[1]];
    const double len = norm(a) * norm(b);
    if (len > 0 && dot(a, b) / len < threshold)
      sharp.push_back({e.first, e.second});
  }
  return sharp;
}

} // namespace isotet
