#include "InitialSamples.h"

#include "isotet/InputComplex.h"

#include <algorithm>
#include <limits>
#include <set>

namespace isotet::detail {

namespace {

/// Point at arc length fraction t in [0, 1) along a crease polyline.
Vec3 alongCrease(const InputComplex& complex, const Crease& crease, double t)
{
  const auto& pts = complex.points();
  double total = 0;
  for (int s = 0; s < crease.segmentCount(); ++s)
  {
    const auto seg = crease.segment(s);
    total += distance(pts[seg[0]], pts[seg[1]]);
  }
  double remaining = t * total;
  for (int s = 0; s < crease.segmentCount(); ++s)
  {
    const auto seg = crease.segment(s);
    const double len = distance(pts[seg[0]], pts[seg[1]]);
    if (remaining <= len && len > 0)
      return pts[seg[0]] + (remaining / len) * (pts[seg[1]] - pts[seg[0]]);
    remaining -= len;
  }
  return pts[crease.vertices.back()];
}

Vec3 centroid(const InputComplex& complex, int triangle)
{
  const auto& t = complex.triangles()[triangle];
  const auto& p = complex.points();
  return (1.0 / 3.0) * (p[t[0]] + p[t[1]] + p[t[2]]);
}

} // namespace

std::vector<InitialSample> farCorners(const InputComplex& complex)
{
  const Box3& box = complex.bounds();
  const double margin = box.diagonal();
  std::vector<InitialSample> corners;
  for (int k = 0; k < 8; ++k)
  {
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis)
      p[axis] = (k >> axis) & 1 ? box.max[axis] + margin : box.min[axis] - margin;
    corners.push_back({p, VertexKind::Far, -1});
  }
  return corners;
}

std::vector<InitialSample> patchSamples(const InputComplex& complex, int patch, int count)
{
  std::vector<int> tris;
  for (size_t t = 0; t < complex.triangles().size(); ++t)
    if (complex.trianglePatches()[t] == patch)
      tris.push_back(static_cast<int>(t));
  std::vector<InitialSample> samples;
  // Farthest-point sampling over the centroids, starting from the patch's first one.
  std::vector<double> nearest(tris.size(), std::numeric_limits<double>::infinity());
  size_t pick = 0;
  for (int k = 0; k < count && k < static_cast<int>(tris.size()); ++k)
  {
    const Vec3 chosen = centroid(complex, tris[pick]);
    samples.push_back({chosen, VertexKind::Surface, patch});
    size_t farthest = 0;
    for (size_t i = 0; i < tris.size(); ++i)
    {
      nearest[i] = std::min(nearest[i], distance(centroid(complex, tris[i]), chosen));
      if (nearest[i] > nearest[farthest])
        farthest = i;
    }
    if (nearest[farthest] <= 0)
      break;
    pick = farthest;
  }
  return samples;
}

std::vector<InitialSample> complexSamples(const InputComplex& complex, int samplesPerPatch)
{
  std::vector<InitialSample> samples;
  std::set<Vec3> seen;
  auto add = [&](const Vec3& p, VertexKind kind, int index) {
    if (seen.insert(p).second)
      samples.push_back({p, kind, index});
  };

  const auto& features = complex.featureVertices();
  for (size_t f = 0; f < features.size(); ++f)
    add(complex.points()[features[f].vertex], VertexKind::Feature, static_cast<int>(f));

  const auto& creases = complex.creases();
  for (size_t c = 0; c < creases.size(); ++c)
  {
    if (creases[c].vertices.size() < 2)
      continue;
    const int count = creases[c].closed ? 4 : 2;
    for (int k = 0; k < count; ++k)
    {
      // Open creases: strictly between their end features; closed: all around.
      const double t = creases[c].closed ? double(k) / count : double(k + 1) / (count + 1);
      add(alongCrease(complex, creases[c], t), VertexKind::Crease, static_cast<int>(c));
    }
  }

  for (int patch = 0; patch < complex.patchCount(); ++patch)
    for (const InitialSample& p : patchSamples(complex, patch, samplesPerPatch))
      add(p.point, p.kind, p.index);
  return samples;
}

} // namespace isotet::detail
