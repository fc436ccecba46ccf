#include "RobustCircumcenter.h"

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <cmath>
#include <initializer_list>

namespace isotet::detail {

namespace {

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using ToExact = CGAL::Cartesian_converter<Kernel, Exact>;

bool finite(const Point& p) { return std::isfinite(p.x() + p.y() + p.z()); }

Point rounded(const Exact::Point_3& p)
{
  return Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

/// Whether c is (nearly) as far from every point as from the first: the floating-point
/// construction of a nearly flat cell can land far from its true circumcenter.
bool equidistant(const Point& c, std::initializer_list<const Point*> points)
{
  const double first = CGAL::squared_distance(c, **points.begin());
  for (const Point* x : points)
    if (std::abs(CGAL::squared_distance(c, *x) - first) > 1e-6 * first)
      return false;
  return true;
}

} // namespace

Point robustCircumcenter(const Point& p, const Point& q, const Point& r, const Point& s)
{
  const Point fast = CGAL::circumcenter(p, q, r, s);
  if (finite(fast) && equidistant(fast, {&p, &q, &r, &s}))
    return fast;
  const ToExact toExact;
  // Four coplanar points (a degenerate input cell) have none: the result stays non-finite.
  if (CGAL::orientation(p, q, r, s) == CGAL::COPLANAR)
    return fast;
  return rounded(CGAL::circumcenter(toExact(p), toExact(q), toExact(r), toExact(s)));
}

Point robustCircumcenter(const Point& p, const Point& q, const Point& r)
{
  const Point fast = CGAL::circumcenter(p, q, r);
  if (finite(fast))
    return fast;
  if (CGAL::collinear(p, q, r))
    return fast;
  const ToExact toExact;
  return rounded(CGAL::circumcenter(toExact(p), toExact(q), toExact(r)));
}

} // namespace isotet::detail
