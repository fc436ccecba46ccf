#include "RobustCircumcenter.h"

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <cmath>

namespace isotet::detail {

namespace {

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using ToExact = CGAL::Cartesian_converter<Kernel, Exact>;

bool finite(const Point& p) { return std::isfinite(p.x() + p.y() + p.z()); }

Point rounded(const Exact::Point_3& p)
{
  return Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

} // namespace

Point robustCircumcenter(const Point& p, const Point& q, const Point& r, const Point& s)
{
  const Point fast = CGAL::circumcenter(p, q, r, s);
  if (finite(fast))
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
