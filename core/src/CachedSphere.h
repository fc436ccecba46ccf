// A cell's circumsphere cached with a certified error bound, so that a conflict walk
// decides most "is p inside this cell's circumsphere?" questions from the cell record
// alone, without loading its four vertices and running the exact predicate.
//
// The bound. Let c be the cached (rounded) circumcenter and r2 = |x0 - c|^2. The power
// g(x) = |x - c|^2 - r2 differs from the true sphere's power by an affine function h with
// h(x_i) = e_i = |x_i - c|^2 - r2 at the cell's vertices, so |h(p)| <= max|e_i| * sum|l_i(p)|
// over p's barycentric coordinates l_i. With d = |p - c| and r = sqrt(r2), |l_i(p)| <=
// (d + r) / h_i (h_i the cell's heights), sum 1/h_i = sum A_i / 3V <= 2 sqrt(3) L^2 / det
// (L the longest edge, det = 6V) and (d + r) r <= 1.5 (d^2 + r^2). So the sign of g(p) is
// the sign of the true power whenever |g(p)| > K (d^2 + r2), with
//   K = 1.5 max|e_i| (2 sqrt(3) L^2 / det) / r + 2^-22,
// where the last term covers the rounding of d^2, of r2 to float and of the comparison.
// K is stored as a power of two at least as large; nearly flat cells get no certificate.
// Inside that band (and for every uncertified cell) the caller asks the exact predicate,
// so the answers, and everything that depends on them, are the exact predicate's.
#pragma once

#include "MesherTriangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace isotet::detail {

/// Fills the cell's cached radius and slack from its four points and its circumcenter.
inline void certifySphere(CellInfo& info, const Point& x0, const Point& x1, const Point& x2, const Point& x3,
                          const Point& center)
{
  info.sphereSlackExp = NoSphereCertificate;
  const double r2 = CGAL::squared_distance(x0, center);
  const double e = std::max({std::abs(CGAL::squared_distance(x1, center) - r2),
                             std::abs(CGAL::squared_distance(x2, center) - r2),
                             std::abs(CGAL::squared_distance(x3, center) - r2)}) +
                   0x1p-48 * r2; // the rounding of the four squared distances
  const double ax = x1.x() - x0.x(), ay = x1.y() - x0.y(), az = x1.z() - x0.z();
  const double bx = x2.x() - x0.x(), by = x2.y() - x0.y(), bz = x2.z() - x0.z();
  const double cx = x3.x() - x0.x(), cy = x3.y() - x0.y(), cz = x3.z() - x0.z();
  const double det = std::abs(ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx));
  const double longest2 = std::max({CGAL::squared_distance(x0, x1), CGAL::squared_distance(x0, x2),
                                    CGAL::squared_distance(x0, x3), CGAL::squared_distance(x1, x2),
                                    CGAL::squared_distance(x1, x3), CGAL::squared_distance(x2, x3)});
  // The rounded determinant is within a few ulps of |a||b||c| <= L^3 of the true one:
  // above 1e-9 L^3 it is right to a part in 10^6, which the factor 1.01 covers.
  // The float radius is right to 2^-24 only in float's normal range, far from its ends.
  if (!(det > 1e-9 * longest2 * std::sqrt(longest2)) || !(r2 > 1e-30 && r2 < 1e30))
    return;
  const double k = 1.01 * 1.5 * e * (2 * std::sqrt(3.0) * longest2 / det) / std::sqrt(r2) + 0x1p-22;
  if (!(k <= 0x1p-10))
    return;
  int exponent = 0;
  std::frexp(k, &exponent); // k < 2^exponent
  info.sphereRadius2 = static_cast<float>(r2);
  info.sphereSlackExp = static_cast<signed char>(exponent);
}

/// -1 when p is certainly inside the cell's circumsphere, +1 when certainly outside, 0
/// when the cached sphere cannot tell (ask the exact predicate).
inline int cachedSideOfSphere(const CellInfo& info, const Point& p)
{
  if (!info.valid || info.sphereSlackExp == NoSphereCertificate)
    return 0;
  const double d2 = CGAL::squared_distance(p, info.circumcenter);
  const double r2 = info.sphereRadius2;
  // 2^exp built from its bits (exp is between -21 and -9).
  const std::uint64_t bits = static_cast<std::uint64_t>(1023 + info.sphereSlackExp) << 52;
  double k;
  std::memcpy(&k, &bits, sizeof k);
  const double g = d2 - r2, t = k * (d2 + r2);
  return g < -t ? -1 : g > t ? 1 : 0;
}

} // namespace isotet::detail
