#include "TestShapes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace isotet::shapes {

SurfaceInput cube(double size, const Vec3& center, int n) { return box({size, size, size}, center, n); }

SurfaceInput box(const Vec3& size, const Vec3& center, int n, bool inward)
{
  SurfaceInput s;
  std::map<std::array<long, 3>, int> index; // grid coordinates -> point, shares face borders
  auto vertex = [&](std::array<long, 3> g) {
    auto it = index.find(g);
    if (it != index.end())
      return it->second;
    Vec3 p;
    for (int k = 0; k < 3; ++k)
      p[k] = center[k] - size[k] / 2 + size[k] * static_cast<double>(g[k]) / n;
    s.points.push_back(p);
    return index[g] = static_cast<int>(s.points.size()) - 1;
  };
  // For each axis and side, a grid in the other two axes, oriented outward.
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
          auto at = [&](int di, int dj) {
            std::array<long, 3> g{};
            g[axis] = side * n;
            g[u] = i + di;
            g[v] = j + dj;
            return vertex(g);
          };
          int a = at(0, 0), b = at(1, 0), c = at(1, 1), d = at(0, 1);
          if ((side == 1) != inward)
          {
            s.faces.push_back({a, b, c});
            s.faces.push_back({a, c, d});
          }
          else
          {
            s.faces.push_back({a, c, b});
            s.faces.push_back({a, d, c});
          }
        }
    }
  }
  // Sharp edges: grid edges where two coordinates are at the extremes.
  for (const auto& [g, id] : index)
  {
    for (int k = 0; k < 3; ++k)
    {
      std::array<long, 3> next = g;
      next[k] += 1;
      auto it = index.find(next);
      if (it == index.end())
        continue;
      int extremes = 0;
      for (int m = 0; m < 3; ++m)
        if (m != k && (g[m] == 0 || g[m] == n))
          ++extremes;
      if (extremes == 2)
        s.sharpEdges.push_back({id, it->second});
    }
  }
  return s;
}

SurfaceInput sphere(double radius, const Vec3& center, int subdivisions, bool inward)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> pts = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> tris = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                          {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                          {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                          {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level)
  {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      pts.push_back(0.5 * (pts[a] + pts[b]));
      return mid[key] = static_cast<int>(pts.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : tris)
    {
      int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    tris.swap(next);
  }
  SurfaceInput s;
  for (const auto& p : pts)
    s.points.push_back(center + (radius / norm(p)) * p);
  for (const auto& f : tris)
  {
    if (inward)
      s.faces.push_back({f[0], f[2], f[1]});
    else
      s.faces.push_back({f[0], f[1], f[2]});
  }
  return s;
}

SurfaceInput cylinder(double radius, double height, int segments, int rings)
{
  SurfaceInput s;
  const double pi = std::acos(-1.0);
  auto ringVertex = [&](int ring, int k) { return ring * segments + (k % segments); };
  for (int ring = 0; ring <= rings; ++ring)
    for (int k = 0; k < segments; ++k)
    {
      const double a = 2 * pi * k / segments;
      s.points.push_back({radius * std::cos(a), radius * std::sin(a), -height / 2 + height * ring / rings});
    }
  const int bottom = static_cast<int>(s.points.size());
  s.points.push_back({0, 0, -height / 2});
  const int top = static_cast<int>(s.points.size());
  s.points.push_back({0, 0, height / 2});
  for (int ring = 0; ring < rings; ++ring)
    for (int k = 0; k < segments; ++k)
    {
      int a = ringVertex(ring, k), b = ringVertex(ring, k + 1);
      int c = ringVertex(ring + 1, k + 1), d = ringVertex(ring + 1, k);
      s.faces.push_back({a, b, c});
      s.faces.push_back({a, c, d});
    }
  for (int k = 0; k < segments; ++k)
  {
    s.faces.push_back({bottom, ringVertex(0, k + 1), ringVertex(0, k)});
    s.faces.push_back({top, ringVertex(rings, k), ringVertex(rings, k + 1)});
    s.sharpEdges.push_back({ringVertex(0, k), ringVertex(0, k + 1)});
    s.sharpEdges.push_back({ringVertex(rings, k), ringVertex(rings, k + 1)});
  }
  return s;
}

SurfaceInput torus(double R, double r, int segments, int tubeSegments)
{
  SurfaceInput s;
  const double pi = std::acos(-1.0);
  auto vertex = [&](int i, int j) { return (i % segments) * tubeSegments + (j % tubeSegments); };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < tubeSegments; ++j)
    {
      const double u = 2 * pi * i / segments, w = 2 * pi * j / tubeSegments;
      s.points.push_back({(R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w)});
    }
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < tubeSegments; ++j)
    {
      const int a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      s.faces.push_back({a, b, c});
      s.faces.push_back({a, c, d});
    }
  return s;
}

SurfaceInput wedgePrism(double apexDegrees, double h, int n, int levels)
{
  SurfaceInput s;
  const double a = apexDegrees * std::acos(-1.0) / 180;
  const Vec3 corner[3] = {{0, 0, 0}, {2, 0, 0}, {2 * std::cos(a), 2 * std::sin(a), 0}};
  // Rings of 3n points around the triangle, levels + 1 of them up the height.
  const int ring = 3 * n;
  for (int level = 0; level <= levels; ++level)
    for (int side = 0; side < 3; ++side)
      for (int k = 0; k < n; ++k)
      {
        const Vec3 p = corner[side] + (double(k) / n) * (corner[(side + 1) % 3] - corner[side]);
        s.points.push_back({p[0], p[1], h * level / levels});
      }
  auto at = [&](int level, int k) { return level * ring + (k % ring); };
  for (int level = 0; level < levels; ++level)
    for (int k = 0; k < ring; ++k)
    {
      s.faces.push_back({at(level, k), at(level, k + 1), at(level + 1, k + 1)});
      s.faces.push_back({at(level, k), at(level + 1, k + 1), at(level + 1, k)});
    }
  // Caps fanned from their centroids (the triangle is convex).
  const Vec3 middle = (1.0 / 3.0) * (corner[0] + corner[1] + corner[2]);
  const int bottom = static_cast<int>(s.points.size());
  s.points.push_back({middle[0], middle[1], 0});
  const int top = static_cast<int>(s.points.size());
  s.points.push_back({middle[0], middle[1], h});
  for (int k = 0; k < ring; ++k)
  {
    s.faces.push_back({bottom, at(0, k + 1), at(0, k)});
    s.faces.push_back({top, at(levels, k), at(levels, k + 1)});
    s.sharpEdges.push_back({at(0, k), at(0, k + 1)});
    s.sharpEdges.push_back({at(levels, k), at(levels, k + 1)});
  }
  for (int side = 0; side < 3; ++side)
    for (int level = 0; level < levels; ++level)
      s.sharpEdges.push_back({at(level, side * n), at(level + 1, side * n)});
  return s;
}

void append(SurfaceInput& a, const SurfaceInput& b)
{
  const int offset = static_cast<int>(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (auto f : b.faces)
  {
    for (int& i : f)
      i += offset;
    a.faces.push_back(f);
  }
  for (auto e : b.sharpEdges)
    a.sharpEdges.push_back({e[0] + offset, e[1] + offset});
  for (int v : b.userFeatureVertices)
    a.userFeatureVertices.push_back(v + offset);
}

SurfaceInput nestedSpheres(double innerRadius, bool innerBoundsCavity)
{
  SurfaceInput s = sphere(1.0, {0, 0, 0}, 3, false);
  append(s, sphere(innerRadius, {0, 0, 0}, 3, innerBoundsCavity));
  return s;
}

double enclosedVolume(const SurfaceInput& s)
{
  double v = 0;
  for (const auto& f : s.faces)
    v += dot(s.points[f[0]], cross(s.points[f[1]], s.points[f[2]])) / 6.0;
  return v;
}

} // namespace isotet::shapes
