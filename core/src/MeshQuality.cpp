// Element quality measures reported to users and used by the shape criteria.
#include "isotet/Mesher.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isotet {

std::array<double, 2> dihedralAngleRange(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 p[4] = {a, b, c, d};
  // Outward-agnostic face normals: face i is opposite vertex i.
  Vec3 n[4];
  for (int i = 0; i < 4; ++i)
  {
    const Vec3& q0 = p[(i + 1) % 4];
    const Vec3& q1 = p[(i + 2) % 4];
    const Vec3& q2 = p[(i + 3) % 4];
    Vec3 m = cross(q1 - q0, q2 - q0);
    // Orient the normal away from the opposite vertex.
    if (dot(m, p[i] - q0) > 0)
      m = -1.0 * m;
    n[i] = m;
  }
  // The smallest angle has the largest cosine and the largest the smallest: two acos
  // calls, not six (the optimizer and the perturbation ask for every tet they judge).
  double length[4];
  for (int i = 0; i < 4; ++i)
    length[i] = norm(n[i]);
  double largestCosine = -1, smallestCosine = 1;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
    {
      const double len = length[i] * length[j];
      if (len <= 0)
        return {0, 180};
      const double cosine = std::clamp(-dot(n[i], n[j]) / len, -1.0, 1.0);
      largestCosine = std::max(largestCosine, cosine);
      smallestCosine = std::min(smallestCosine, cosine);
    }
  const double pi = std::acos(-1.0);
  return {std::acos(largestCosine) * 180 / pi, std::acos(smallestCosine) * 180 / pi};
}

double radiusEdgeRatio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  // Circumcenter from the 3x3 system 2 (p_i - a) . x = |p_i - a|^2.
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double det = 2 * dot(u, cross(v, w));
  double shortest = std::min({norm(u), norm(v), norm(w), distance(b, c), distance(b, d), distance(c, d)});
  if (det == 0 || shortest == 0)
    return std::numeric_limits<double>::infinity();
  const Vec3 x = (1.0 / det) * (dot(u, u) * cross(v, w) + dot(v, v) * cross(w, u) + dot(w, w) * cross(u, v));
  return norm(x) / shortest;
}

} // namespace isotet
