#include "CreaseDistance.h"

#include "isotet/InputComplex.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>
#include <vector>

namespace isotet::detail {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Segment = K::Segment_3;
using Primitive = CGAL::AABB_segment_primitive<K, std::vector<Segment>::const_iterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
} // namespace

struct CreaseDistance::Tree
{
  std::vector<Segment> segments;
  AabbTree tree;
};

CreaseDistance::CreaseDistance(const InputComplex& complex)
  : T(std::make_unique<Tree>())
{
  const auto& pts = complex.points();
  for (const Crease& c : complex.creases())
    for (int s = 0; s < c.segmentCount(); ++s)
    {
      const auto seg = c.segment(s);
      const Vec3& a = pts[seg[0]];
      const Vec3& b = pts[seg[1]];
      T->segments.emplace_back(K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]));
    }
  if (!T->segments.empty())
  {
    T->tree.insert(T->segments.cbegin(), T->segments.cend());
    T->tree.build();
    T->tree.accelerate_distance_queries();
  }
}

CreaseDistance::~CreaseDistance() = default;

bool CreaseDistance::hasCreases() const { return !T->segments.empty(); }

double CreaseDistance::operator()(const Vec3& p) const
{
  if (T->segments.empty())
    return std::numeric_limits<double>::infinity();
  return std::sqrt(CGAL::to_double(T->tree.squared_distance(K::Point_3(p[0], p[1], p[2]))));
}

} // namespace isotet::detail
