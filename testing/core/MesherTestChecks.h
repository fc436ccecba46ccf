// Mesh checks shared by the mesher tests (header only: each test_*.cpp is its own
// executable). Every function measures; the tests decide the bounds.
#pragma once

#include "isotet/InputComplex.h"
#include "isotet/Mesher.h"
#include "isotet/SurfaceOracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace isotet::testing {

inline double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return dot(b - a, cross(c - a, d - a)) / 6.0;
}

inline std::array<int, 3> sortedTriple(std::array<int, 3> t)
{
  std::sort(t.begin(), t.end());
  return t;
}

inline int countNonPositiveTets(const TetMesh& m)
{
  int bad = 0;
  for (const auto& t : m.tets)
    if (!(signedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) > 0))
      ++bad;
  return bad;
}

/// Facet incidences of the tets: how many facets are shared by != 1, 2 tets, and
/// whether the facets used once are exactly the boundary triangles, oriented outward.
struct FacetReport
{
  int overShared = 0;            ///< facets in three or more tets
  int duplicatedTets = 0;
  int boundaryNotOnce = 0;       ///< boundary triangles not a once-used facet
  int onceNotBoundary = 0;       ///< once-used facets missing from the boundary
  int boundaryInward = 0;        ///< boundary triangles facing into their tet
};

inline FacetReport checkFacets(const TetMesh& m)
{
  FacetReport r;
  std::map<std::array<int, 3>, std::vector<std::pair<int, int>>> uses; // facet -> (tet, opposite vertex)
  std::set<std::array<int, 4>> seen;
  for (size_t t = 0; t < m.tets.size(); ++t)
  {
    auto s = m.tets[t];
    std::sort(s.begin(), s.end());
    if (!seen.insert(s).second)
      ++r.duplicatedTets;
    for (int i = 0; i < 4; ++i)
    {
      std::array<int, 3> f{m.tets[t][(i + 1) % 4], m.tets[t][(i + 2) % 4], m.tets[t][(i + 3) % 4]};
      uses[sortedTriple(f)].push_back({static_cast<int>(t), m.tets[t][i]});
    }
  }
  std::set<std::array<int, 3>> boundary;
  for (size_t b = 0; b < m.boundaryTriangles.size(); ++b)
  {
    const auto& tri = m.boundaryTriangles[b];
    const auto key = sortedTriple(tri);
    boundary.insert(key);
    auto it = uses.find(key);
    if (it == uses.end() || it->second.size() != 1)
    {
      // A facet between two sub-domains is shared by two tets and still on the boundary.
      if (it == uses.end() || it->second.size() != 2 || m.tetSubdomain[it->second[0].first] == m.tetSubdomain[it->second[1].first])
        ++r.boundaryNotOnce;
      continue;
    }
    const Vec3& opposite = m.points[it->second[0].second];
    if (!(signedVolume(m.points[tri[0]], m.points[tri[1]], m.points[tri[2]], opposite) < 0))
      ++r.boundaryInward;
  }
  for (const auto& [f, u] : uses)
  {
    if (u.size() > 2)
      ++r.overShared;
    if (u.size() == 1 && !boundary.count(f))
      ++r.onceNotBoundary;
  }
  return r;
}

/// Boundary 2-manifold: every edge in exactly two triangles, every vertex's triangles
/// one edge-connected fan (a single cycle of link edges).
inline int countNonManifoldBoundaryVertices(const TetMesh& m)
{
  std::map<std::pair<int, int>, int> edgeUse;
  std::map<int, std::vector<std::array<int, 2>>> link;
  for (const auto& t : m.boundaryTriangles)
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      ++edgeUse[std::minmax(a, b)];
      link[a].push_back({b, c});
    }
  std::set<int> bad;
  for (const auto& [e, n] : edgeUse)
    if (n != 2)
    {
      bad.insert(e.first);
      bad.insert(e.second);
    }
  for (const auto& [v, edges] : link)
  {
    std::map<int, std::vector<int>> adj;
    for (const auto& e : edges)
    {
      adj[e[0]].push_back(e[1]);
      adj[e[1]].push_back(e[0]);
    }
    bool ok = adj.size() >= 3;
    for (const auto& [w, n] : adj)
      ok = ok && n.size() == 2;
    if (ok)
    {
      int start = adj.begin()->first, prev = start, cur = adj.begin()->second[0];
      size_t steps = 1;
      while (cur != start && steps <= adj.size())
      {
        const auto& n = adj[cur];
        const int next = n[0] != prev ? n[0] : n[1];
        prev = cur;
        cur = next;
        ++steps;
      }
      ok = cur == start && steps == adj.size();
    }
    if (!ok)
      bad.insert(v);
  }
  return static_cast<int>(bad.size());
}

inline double triangleRadiusEdge(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double la = distance(b, c), lb = distance(a, c), lc = distance(a, b);
  const double area2 = norm(cross(b - a, c - a));
  return la * lb * lc / (2 * area2) / std::min({la, lb, lc});
}

inline double meshVolume(const TetMesh& m)
{
  double v = 0;
  for (const auto& t : m.tets)
    v += signedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
  return v;
}

/// Largest ratio edge length / sizing at the midpoint over tet and boundary edges.
inline double worstEdgeOverSizing(const TetMesh& m, const std::function<double(const Vec3&)>& size)
{
  double worst = 0;
  auto edge = [&](int a, int b) {
    const Vec3& p = m.points[a];
    const Vec3& q = m.points[b];
    worst = std::max(worst, distance(p, q) / size(0.5 * (p + q)));
  };
  for (const auto& t : m.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        edge(t[i], t[j]);
  return worst;
}

inline Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

/// The plane projection when it falls inside the triangle, else the nearest edge point.
inline Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 n = cross(b - a, c - a);
  const double n2 = dot(n, n);
  if (n2 > 0)
  {
    const Vec3 q = p - (dot(p - a, n) / n2) * n;
    if (dot(cross(b - a, q - a), n) >= 0 && dot(cross(c - b, q - b), n) >= 0 && dot(cross(a - c, q - c), n) >= 0)
      return q;
  }
  Vec3 best = closestOnSegment(p, a, b);
  for (const Vec3& candidate : {closestOnSegment(p, b, c), closestOnSegment(p, c, a)})
    if (distance(p, candidate) < distance(p, best))
      best = candidate;
  return best;
}

/// Points on triangles: vertices, edge midpoints and centroids.
inline std::vector<Vec3> samplesOf(const std::vector<Vec3>& pts, const std::vector<std::array<int, 3>>& tris)
{
  std::vector<Vec3> s;
  for (const auto& t : tris)
  {
    const Vec3 &a = pts[t[0]], &b = pts[t[1]], &c = pts[t[2]];
    s.push_back(a);
    s.push_back(0.5 * (a + b));
    s.push_back((1.0 / 3.0) * (a + b + c));
  }
  return s;
}

/// Two-sided Hausdorff distance between the mesh boundary and the input surface,
/// estimated on samples: boundary -> input through the oracle, input -> boundary by
/// brute force over the boundary triangles.
inline double hausdorffDistance(const TetMesh& m, const InputComplex& complex, const SurfaceOracle& oracle)
{
  double worst = 0;
  for (const Vec3& p : samplesOf(m.points, m.boundaryTriangles))
    worst = std::max(worst, oracle.closestOnSurface(p).distance);
  for (const Vec3& p : samplesOf(complex.points(), complex.triangles()))
  {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : m.boundaryTriangles)
      best = std::min(best, distance(p, closestOnTriangle(p, m.points[t[0]], m.points[t[1]], m.points[t[2]])));
    worst = std::max(worst, best);
  }
  return worst;
}

/// Records what the mesher reports.
struct RecordingMonitor : ProgressMonitor
{
  std::vector<std::string> warnings;
  int progressCalls = 0;
  int abortAfterProgress = -1; ///< abort once this many progress calls were made
  void progress(const std::string&, int, double) override { ++progressCalls; }
  bool abortRequested() override { return abortAfterProgress >= 0 && progressCalls >= abortAfterProgress; }
  void warning(const std::string& message) override { warnings.push_back(message); }
};

/// The validity every mesh must have, whatever the criteria: positively oriented tets,
/// interior facets shared by two tets, the boundary exactly the once-used facets facing
/// outward, a sub-domain per tet and a patch per boundary triangle.
inline void expectValidMesh(const TetMesh& m)
{
  ASSERT_FALSE(m.tets.empty());
  EXPECT_EQ(countNonPositiveTets(m), 0);
  const FacetReport f = checkFacets(m);
  EXPECT_EQ(f.overShared, 0);
  EXPECT_EQ(f.duplicatedTets, 0);
  EXPECT_EQ(f.boundaryNotOnce, 0);
  EXPECT_EQ(f.onceNotBoundary, 0);
  EXPECT_EQ(f.boundaryInward, 0);
  EXPECT_EQ(m.tetSubdomain.size(), m.tets.size());
  EXPECT_EQ(m.boundaryPatch.size(), m.boundaryTriangles.size());
}

inline double worstMinDihedral(const TetMesh& m)
{
  double worst = 180;
  for (const auto& t : m.tets)
    worst = std::min(worst, dihedralAngleRange(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]])[0]);
  return worst;
}

inline int countTetsUnder(const TetMesh& m, double degrees)
{
  int n = 0;
  for (const auto& t : m.tets)
    n += dihedralAngleRange(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]])[0] < degrees;
  return n;
}

/// Output vertices against the input: dimension 2 on the surface, 1 on their crease,
/// 0 exactly a feature vertex; within `tolerance`. Returns how many are off.
inline int countVerticesOffTheirSupport(const TetMesh& m, const InputComplex& complex, const SurfaceOracle& oracle,
                                        double tolerance)
{
  int off = 0;
  for (size_t i = 0; i < m.points.size(); ++i)
  {
    const Vec3& x = m.points[i];
    switch (m.pointDimension[i])
    {
    case 2: off += oracle.closestOnSurface(x).distance > tolerance; break;
    case 1: off += oracle.closestOnCrease(x, m.pointFeatureIndex[i]).distance > tolerance; break;
    case 0:
    {
      bool found = false;
      for (const auto& f : complex.featureVertices())
        found |= distance(complex.points()[f.vertex], x) <= tolerance;
      off += !found;
      break;
    }
    default: break;
    }
  }
  return off;
}

/// The criteria of paper 2.2 on the output: no edge longer than the sizing, tets and
/// boundary triangles within their radius-edge bounds.
inline void expectCriteriaMet(const TetMesh& m, const Criteria& criteria, double size)
{
  EXPECT_LE(worstEdgeOverSizing(m, [&](const Vec3& x) { return criteria.sizingField ? criteria.sizingField(x) : size; }),
            1 + 1e-9);
  double worstFacet = 0, worstTet = 0;
  for (const auto& t : m.boundaryTriangles)
    worstFacet = std::max(worstFacet, triangleRadiusEdge(m.points[t[0]], m.points[t[1]], m.points[t[2]]));
  for (const auto& t : m.tets)
    worstTet = std::max(worstTet, radiusEdgeRatio(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]));
  if (criteria.facetShapeBound > 0)
    EXPECT_LE(worstFacet, criteria.facetShapeBound * (1 + 1e-9));
  if (criteria.tetShapeBound > 0)
    EXPECT_LE(worstTet, criteria.tetShapeBound * (1 + 1e-9));
}

} // namespace isotet::testing
