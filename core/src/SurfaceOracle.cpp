// Oracle (paper 2.7): AABB trees over the input triangles (all, and per patch) and over
// the crease segments (all, and per crease); exact-predicate inside tests per component.
#include "isotet/SurfaceOracle.h"

#include "CgalMesh.h"
#include "isotet/InputComplex.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <algorithm>
#include <iterator>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace isotet {

namespace {
using K = detail::CgalKernel;
using Point = K::Point_3;
using Segment = K::Segment_3;
using Ray = K::Ray_3;
using Triangle = K::Triangle_3;
using detail::fromCgal;
using detail::toCgal;

/// A tree over a subset of triangles; `ids[i]` is the input index of `shapes[i]`.
template <class Shape, template <class, class> class PrimitiveT>
struct IndexedTree
{
  using Primitive = PrimitiveT<K, typename std::vector<Shape>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  std::vector<Shape> shapes;
  std::vector<int> ids;
  Tree tree;

  void build()
  {
    tree.insert(shapes.cbegin(), shapes.cend());
    tree.build();
    if (!shapes.empty())
      tree.accelerate_distance_queries();
  }
  int idOf(typename std::vector<Shape>::const_iterator it) const { return ids[it - shapes.cbegin()]; }
};

template <class K_, class It>
using TrianglePrimitive = CGAL::AABB_triangle_primitive<K_, It>;
template <class K_, class It>
using SegmentPrimitive = CGAL::AABB_segment_primitive<K_, It>;

using TriangleTree = IndexedTree<Triangle, TrianglePrimitive>;
using SegmentTree = IndexedTree<Segment, SegmentPrimitive>;

/// A point of an intersection result (a point, or the first end of an overlap segment).
template <class Variant>
Point representativePoint(const Variant& v)
{
  if (const Point* p = boost::get<Point>(&v))
    return *p;
  if (const Segment* s = boost::get<Segment>(&v))
    return s->source();
  return Point(0, 0, 0);
}

/// Removes hits at the same place (a query through a shared edge meets both triangles).
std::vector<SurfaceHit> sortedUnique(std::vector<SurfaceHit> hits, double tolerance)
{
  std::sort(hits.begin(), hits.end(), [](const SurfaceHit& a, const SurfaceHit& b) {
    return a.parameter < b.parameter || (a.parameter == b.parameter && a.triangle < b.triangle);
  });
  std::vector<SurfaceHit> out;
  for (const auto& h : hits)
    if (out.empty() || distance(out.back().point, h.point) > tolerance)
      out.push_back(h);
  return out;
}

/// The surface's triangles in lists of the voxels of a uniform grid, for the oracle's
/// most frequent call: a short segment (the dual segment of a new cell's facet), which
/// most often meets nothing. The voxels under the segment's bounding box list every triangle it
/// can meet, and near no surface they are empty: a few reads instead of a descent of the
/// tree (about 38 box tests per segment on the elephant). A triangle is listed in every
/// voxel its bounding box overlaps, and visited from the first of those the query's
/// voxels include, so once.
///
/// Why this finds every hit: a point of both the segment and a triangle lies in both
/// bounding boxes, and the voxel index of a coordinate is a monotone function of it
/// (a subtraction and a multiplication, rounded, then clamped), so the two ranges of
/// voxels share the point's voxel on each axis.
class TriangleGrid
{
public:
  void build(const std::vector<Triangle>& triangles)
  {
    Enabled = false;
    if (triangles.empty())
      return;
    Bounds = triangles.front().bbox();
    for (const Triangle& t : triangles)
      Bounds += t.bbox();
    double longest = 0;
    for (int axis = 0; axis < 3; ++axis)
      longest = std::max(longest, Bounds.max(axis) - Bounds.min(axis));
    if (!(longest > 0) || !std::isfinite(longest))
      return;
    double volume = 1;
    for (int axis = 0; axis < 3; ++axis)
      volume *= std::max(Bounds.max(axis) - Bounds.min(axis), 1e-3 * longest);
    // About VoxelsPerTriangle voxels per triangle, cubic. Large slanted triangles are
    // listed in every voxel of their box: where that would exceed the budget the grid
    // is coarsened, and left out (the tree answers every query) if that does not help.
    const double budget = std::max(MinIncidences, IncidencesPerTriangle * static_cast<double>(triangles.size()));
    double voxels = std::min(MaxVoxels, VoxelsPerTriangle * static_cast<double>(triangles.size()));
    for (int attempt = 0; attempt < Coarsenings && !Enabled; ++attempt, voxels /= 8)
    {
      const double spacing = std::cbrt(volume / std::max(voxels, 1.0));
      for (int axis = 0; axis < 3; ++axis)
      {
        const double extent = Bounds.max(axis) - Bounds.min(axis);
        Size[axis] = std::max(1, static_cast<int>(std::min<double>(MaxPerAxis, std::ceil(extent / spacing))));
        Scale[axis] = extent > 0 ? Size[axis] / extent : 0;
      }
      double incidences = 0;
      for (const Triangle& t : triangles)
      {
        const auto [lo, hi] = voxelsOf(t.bbox());
        incidences += double(hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
      }
      Enabled = incidences <= budget;
    }
    if (!Enabled)
      return;
    // A counting sort: the counts, their running sums (each voxel's end), then each list
    // filled from its end (a list's order does not matter).
    const size_t count = static_cast<size_t>(Size[0]) * Size[1] * Size[2];
    Offsets.assign(count + 1, 0);
    First.resize(triangles.size());
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      const auto [lo, hi] = voxelsOf(triangles[t].bbox());
      for (int axis = 0; axis < 3; ++axis)
        First[t][axis] = static_cast<uint16_t>(lo[axis]);
      forEachVoxel(lo, hi, [&](size_t v) { ++Offsets[v]; });
    }
    for (size_t v = 0; v < count; ++v)
      Offsets[v + 1] += Offsets[v];
    Ids.resize(Offsets[count]);
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      const auto [lo, hi] = voxelsOf(triangles[t].bbox());
      forEachVoxel(lo, hi, [&](size_t v) { Ids[--Offsets[v]] = static_cast<int>(t); });
    }
  }

  /// Calls visit(t) once for each triangle t listed in the voxels under `box` (among them
  /// every triangle a query inside the box meets). False, without a call, when the box
  /// spans more than MaxQueryVoxels voxels: the tree answers such a query better.
  template <class Visit>
  bool forEachNear(const CGAL::Bbox_3& box, Visit&& visit) const
  {
    if (!Enabled)
      return false;
    std::array<int, 3> lo, hi;
    size_t span = 1;
    for (int axis = 0; axis < 3; ++axis)
    {
      if (!std::isfinite(box.min(axis)) || !std::isfinite(box.max(axis)))
        return false; // no voxel index: the tree's box tests let a NaN through
      if (box.max(axis) < Bounds.min(axis) || box.min(axis) > Bounds.max(axis))
        return true; // away from every triangle's box
      lo[axis] = index(box.min(axis), axis);
      hi[axis] = index(box.max(axis), axis);
      span *= static_cast<size_t>(hi[axis] - lo[axis] + 1);
    }
    if (span > MaxQueryVoxels)
      return false;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
          const size_t v = voxel(i, j, k);
          for (uint32_t e = Offsets[v]; e < Offsets[v + 1]; ++e)
          {
            const int t = Ids[e];
            const auto& first = First[t];
            // Only from the first voxel of the query's that lists it.
            if (i == std::max<int>(first[0], lo[0]) && j == std::max<int>(first[1], lo[1]) &&
                k == std::max<int>(first[2], lo[2]))
              visit(t);
          }
        }
    return true;
  }

private:
  static constexpr double VoxelsPerTriangle = 16;
  static constexpr double IncidencesPerTriangle = 32; // the budget of the voxels' lists,
  static constexpr double MinIncidences = 1 << 20;    // and at least this (4 MB)
  static constexpr int Coarsenings = 4;               // tries, each with an eighth of the voxels
  static constexpr double MaxVoxels = 1 << 20; // 4 MB of offsets
  static constexpr int MaxPerAxis = 1 << 10;
  static constexpr size_t MaxQueryVoxels = 64;

  /// The lowest and highest voxel of a box on each axis.
  std::pair<std::array<int, 3>, std::array<int, 3>> voxelsOf(const CGAL::Bbox_3& box) const
  {
    std::array<int, 3> lo, hi;
    for (int axis = 0; axis < 3; ++axis)
    {
      lo[axis] = index(box.min(axis), axis);
      hi[axis] = index(box.max(axis), axis);
    }
    return {lo, hi};
  }
  int index(double x, int axis) const
  {
    const double u = (x - Bounds.min(axis)) * Scale[axis];
    return u <= 0 ? 0 : u >= Size[axis] ? Size[axis] - 1 : static_cast<int>(u);
  }
  size_t voxel(int i, int j, int k) const
  {
    return static_cast<size_t>(i) + static_cast<size_t>(Size[0]) * (j + static_cast<size_t>(Size[1]) * k);
  }
  template <class F>
  void forEachVoxel(const std::array<int, 3>& lo, const std::array<int, 3>& hi, F&& f) const
  {
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          f(voxel(i, j, k));
  }

  bool Enabled = false;
  CGAL::Bbox_3 Bounds;
  std::array<int, 3> Size{1, 1, 1};
  std::array<double, 3> Scale{0, 0, 0};
  std::vector<uint32_t> Offsets; // voxel v lists Ids[Offsets[v] .. Offsets[v + 1])
  std::vector<int> Ids;
  std::vector<std::array<uint16_t, 3>> First; // each triangle's lowest voxel on each axis (< MaxPerAxis)
};

/// Inside test of one closed component.
struct ComponentSide
{
  detail::CgalSurfaceMesh mesh;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<detail::CgalSurfaceMesh, K>> side;
  Box3 box;
};
} // namespace

struct SurfaceOracle::Trees
{
  TriangleTree surface;
  TriangleGrid surfaceGrid; // the same triangles, for short segments
  std::vector<TriangleTree> patches;
  SegmentTree creaseSegments; // ids index creaseSegmentOwner
  std::vector<std::array<int, 2>> creaseSegmentOwner; // {crease, segment within it}
  std::vector<SegmentTree> creases;
  std::vector<ComponentSide> components;
  double tolerance = 0; // distance below which two hits are the same point
  double boxMargin = 0; // growth of boxes in the fast conservative box tests of linear queries
};

SurfaceOracle::SurfaceOracle(const InputComplex& complex)
  : Complex(complex)
  , T(std::make_unique<Trees>())
{
  const auto& pts = complex.points();
  const auto& tris = complex.triangles();
  T->tolerance = 1e-12 * std::max(complex.bounds().diagonal(), std::numeric_limits<double>::min());
  T->boxMargin = 1e-9 * std::max(complex.bounds().diagonal(), std::numeric_limits<double>::min());
  T->patches.resize(complex.patchCount());
  for (size_t f = 0; f < tris.size(); ++f)
  {
    const Triangle t(toCgal(pts[tris[f][0]]), toCgal(pts[tris[f][1]]), toCgal(pts[tris[f][2]]));
    T->surface.shapes.push_back(t);
    T->surface.ids.push_back(static_cast<int>(f));
    auto& patch = T->patches[complex.trianglePatches()[f]];
    patch.shapes.push_back(t);
    patch.ids.push_back(static_cast<int>(f));
  }
  T->surface.build();
  T->surfaceGrid.build(T->surface.shapes);
  for (auto& p : T->patches)
    p.build();

  T->creases.resize(complex.creases().size());
  for (size_t c = 0; c < complex.creases().size(); ++c)
  {
    const Crease& crease = complex.creases()[c];
    for (int i = 0; i < crease.segmentCount(); ++i)
    {
      const auto s = crease.segment(i);
      const Segment seg(toCgal(pts[s[0]]), toCgal(pts[s[1]]));
      T->creases[c].shapes.push_back(seg);
      T->creases[c].ids.push_back(i);
      T->creaseSegments.shapes.push_back(seg);
      T->creaseSegments.ids.push_back(static_cast<int>(T->creaseSegmentOwner.size()));
      T->creaseSegmentOwner.push_back({static_cast<int>(c), i});
    }
    T->creases[c].build();
  }
  T->creaseSegments.build();

  for (const auto& comp : complex.components())
  {
    ComponentSide cs;
    cs.mesh = detail::makeMesh(pts, tris, comp.triangles);
    bool first = true;
    for (int f : comp.triangles)
      for (int v : tris[f])
        for (int k = 0; k < 3; ++k)
        {
          cs.box.min[k] = first ? pts[v][k] : std::min(cs.box.min[k], pts[v][k]);
          cs.box.max[k] = first ? pts[v][k] : std::max(cs.box.max[k], pts[v][k]);
          first = false;
        }
    T->components.push_back(std::move(cs));
  }
  // The side objects keep a reference to their mesh: create them once the vector is final.
  for (auto& cs : T->components)
    cs.side = std::make_unique<CGAL::Side_of_triangle_mesh<detail::CgalSurfaceMesh, K>>(cs.mesh);
}

SurfaceOracle::~SurfaceOracle() = default;

namespace {
/// Whether the points origin + t direction, t in [0, tEnd], meet a box grown by `margin`
/// on every side: the slab test in plain floating point, set up once per query (the
/// reciprocals of the direction, which bound each slab) since a query tests some thirty
/// boxes. The margin (far above the rounding of t on the scale of the model) makes it
/// conservative: it never misses a box the exact test hits; a NaN never rejects.
class LinearQueryBoxTest
{
public:
  LinearQueryBoxTest(const Vec3& origin, const Vec3& direction, double tEnd, double margin)
    : Origin(origin)
    , TEnd(tEnd)
    , Margin(margin)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      Parallel[axis] = direction[axis] == 0;
      Inverse[axis] = Parallel[axis] ? 0 : 1.0 / direction[axis];
      Reversed[axis] = direction[axis] < 0;
    }
  }

  bool mayMeet(const CGAL::Bbox_3& box) const
  {
    double t0 = 0, t1 = TEnd;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double lo = box.min(axis) - Margin, hi = box.max(axis) + Margin;
      const double a = Origin[axis];
      if (Parallel[axis])
      {
        if (a < lo || a > hi)
          return false;
        continue;
      }
      const double tNear = ((Reversed[axis] ? hi : lo) - a) * Inverse[axis];
      const double tFar = ((Reversed[axis] ? lo : hi) - a) * Inverse[axis];
      if (tNear > t0)
        t0 = tNear;
      if (tFar < t1)
        t1 = tFar;
      if (t0 > t1)
        return false;
    }
    return true;
  }

private:
  Vec3 Origin;
  double TEnd, Margin;
  double Inverse[3];
  bool Parallel[3], Reversed[3];
};

/// CGAL's listing of all intersections (Listing_intersection_traits, the same traversal
/// in the same order), with the box tests of the descent made by LinearQueryBoxTest and
/// each leaf handed to `leaf` (the box test of its triangle, then CGAL's exact
/// intersection). Being conservative, the box tests only let through boxes and triangles
/// whose exact test then fails, so the hits are CGAL's, in CGAL's order. The gain is the
/// test before each triangle: most queries (84% on the elephant) meet no triangle, and a
/// box test is cheaper than the exact segment-triangle intersection CGAL computes for
/// each leaf it reaches.
template <class Tree, class Query, class Leaf>
class FastBoxListingTraits
{
public:
  FastBoxListingTraits(const LinearQueryBoxTest& box, Leaf& leaf)
    : Box(box)
    , LeafTest(leaf)
  {
  }
  constexpr bool go_further() const { return true; }
  void intersection(const Query&, const typename Tree::Primitive& primitive) { LeafTest(primitive); }
  template <class Node>
  bool do_intersect(const Query&, const Node& node) const
  {
    return Box.mayMeet(node.bbox());
  }

private:
  const LinearQueryBoxTest& Box;
  Leaf& LeafTest;
};

/// CGAL's all_intersected_primitives(box) (Listing_primitive_traits: the same traversal,
/// the same exact box-segment test at each leaf, so the same primitives in the same
/// order), with a test of the segment's own box first: most leaves a Voronoi face's box
/// reaches are settled by it, without the exact test.
template <class Tree, class Out>
class BoxListingTraits
{
public:
  explicit BoxListingTraits(Out out)
    : Output(out)
  {
  }
  constexpr bool go_further() const { return true; }
  void intersection(const CGAL::Bbox_3& box, const typename Tree::Primitive& primitive)
  {
    const auto& segment = primitive.datum();
    if (CGAL::do_overlap(box, segment.bbox()) && K().do_intersect_3_object()(box, segment))
      *Output++ = primitive.id();
  }
  template <class Node>
  bool do_intersect(const CGAL::Bbox_3& box, const Node& node) const
  {
    return CGAL::do_overlap(box, node.bbox());
  }

private:
  Out Output;
};

/// Every hit of a linear query (segment or ray) starting at `origin` along `direction`
/// up to parameter `tEnd` (1 for the segment, infinity for the ray), parameterised so
/// that point = origin + t direction, sorted and without repeats.
template <class Query>
std::vector<SurfaceHit> linearHits(const TriangleTree& surface, const TriangleGrid* grid, // null: the tree only
                                   const std::vector<int>& trianglePatches, const Query& query, const Vec3& origin,
                                   const Vec3& direction, double tEnd, double tolerance, double boxMargin)
{
  if (query.is_degenerate())
    return {};
  using Result = typename TriangleTree::Tree::template Intersection_and_primitive_id<Query>::Type;
  std::vector<Result> results;
  // The grid's triangles come in another order than the tree's, but the hits are sorted
  // (by parameter, then triangle) before they are used: the same hits either way.
  const LinearQueryBoxTest box(origin, direction, tEnd, boxMargin);
  const auto intersection = surface.tree.traits().intersection_object();
  auto testTriangle = [&](const TriangleTree::Primitive& primitive) {
    if (box.mayMeet(primitive.datum().bbox()))
      if (auto hit = intersection(query, primitive))
        results.push_back(*hit);
  };
  bool listed = false;
  if constexpr (std::is_same_v<Query, Segment>)
    listed = grid && grid->forEachNear(query.bbox(), [&](int t) {
               testTriangle(TriangleTree::Primitive(surface.shapes.cbegin() + t));
             });
  if (!listed)
  {
    FastBoxListingTraits<TriangleTree::Tree, Query, decltype(testTriangle)> traits(box, testTriangle);
    surface.tree.traversal(query, traits);
  }
  const double len2 = dot(direction, direction);
  std::vector<SurfaceHit> hits;
  for (const auto& r : results)
  {
    const Vec3 p = fromCgal(representativePoint(r.first));
    const int f = surface.idOf(r.second);
    hits.push_back({p, f, trianglePatches[f], dot(p - origin, direction) / len2});
  }
  return sortedUnique(std::move(hits), tolerance);
}
} // namespace

std::vector<SurfaceHit> SurfaceOracle::segmentIntersections(const Vec3& a, const Vec3& b) const
{
  return linearHits(T->surface, &T->surfaceGrid, Complex.trianglePatches(), Segment(toCgal(a), toCgal(b)), a, b - a,
                    1.0, T->tolerance, T->boxMargin);
}

std::vector<SurfaceHit> SurfaceOracle::rayIntersections(const Vec3& origin, const Vec3& direction) const
{
  const Ray query(toCgal(origin), K::Vector_3(direction[0], direction[1], direction[2]));
  return linearHits(T->surface, nullptr, Complex.trianglePatches(), query, origin, direction,
                    std::numeric_limits<double>::infinity(), T->tolerance, T->boxMargin);
}

bool SurfaceOracle::segmentIntersectsSurface(const Vec3& a, const Vec3& b) const
{
  const Segment query(toCgal(a), toCgal(b));
  return !query.is_degenerate() && T->surface.tree.do_intersect(query);
}

std::vector<CreaseHit> SurfaceOracle::polygonCreaseIntersections(const std::vector<Vec3>& polygon) const
{
  std::vector<CreaseHit> hits;
  if (polygon.size() < 3 || T->creaseSegments.shapes.empty())
    return hits;
  // Most faces are nowhere near a crease: one traversal with their bounding box settles
  // them, and gives the few segments near the others. Those are listed in the tree's
  // leaf order, the order a triangle query would report them in, so testing each fan
  // triangle against them alone finds the same hits, in the same order, as a traversal
  // per triangle.
  CGAL::Bbox_3 box = toCgal(polygon[0]).bbox();
  for (const Vec3& p : polygon)
    box += toCgal(p).bbox();
  std::vector<SegmentTree::Tree::Primitive_id> near;
  BoxListingTraits<SegmentTree::Tree, std::back_insert_iterator<decltype(near)>> listing(std::back_inserter(near));
  T->creaseSegments.tree.traversal(box, listing);
  if (near.empty())
    return hits;
  // A Voronoi face is convex and planar: a fan of triangles covers it exactly.
  for (size_t i = 1; i + 1 < polygon.size(); ++i)
  {
    const Triangle t(toCgal(polygon[0]), toCgal(polygon[i]), toCgal(polygon[i + 1]));
    if (t.is_degenerate())
      continue;
    for (const auto& id : near)
    {
      const auto crossing = CGAL::intersection(t, *id);
      if (!crossing)
        continue;
      const Vec3 p = fromCgal(representativePoint(*crossing));
      const auto owner = T->creaseSegmentOwner[T->creaseSegments.idOf(id)];
      const int crease = owner[0], segment = owner[1];
      const bool duplicate = std::any_of(hits.begin(), hits.end(), [&](const CreaseHit& h) {
        return h.crease == crease && distance(h.point, p) <= T->tolerance;
      });
      if (!duplicate)
        hits.push_back({p, crease, segment});
    }
  }
  return hits;
}

namespace {
/// Closest point in a tree whose ids are primitive indices within `feature`.
template <class TreeT>
ClosestPoint closestIn(const TreeT& t, const Vec3& p, int feature)
{
  if (t.shapes.empty())
    return {p, -1, -1, std::numeric_limits<double>::infinity()};
  // The exact fallback of CGAL's distance predicates converts coordinates to GMP
  // rationals, which aborts the process (SIGFPE) on NaN or infinity: refuse such a query
  // with an error the caller can report instead (issue 12: near-degenerate inputs led
  // the refinement to such points).
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    throw std::runtime_error("a non-finite point reached the surface oracle: the input is too degenerate "
                             "(nearly coincident or nearly flat parts) for the mesher");
  const auto [point, it] = t.tree.closest_point_and_primitive(toCgal(p));
  const Vec3 q = fromCgal(point);
  return {q, t.idOf(it), feature, distance(p, q)};
}
} // namespace

ClosestPoint SurfaceOracle::closestOnSurface(const Vec3& p) const
{
  ClosestPoint c = closestIn(T->surface, p, -1);
  if (c.primitive >= 0)
    c.feature = Complex.trianglePatches()[c.primitive];
  return c;
}

ClosestPoint SurfaceOracle::closestOnPatch(const Vec3& p, int patch) const
{
  if (patch < 0 || patch >= static_cast<int>(T->patches.size()))
    throw std::out_of_range("closestOnPatch: no patch " + std::to_string(patch));
  return closestIn(T->patches[patch], p, patch);
}

ClosestPoint SurfaceOracle::closestOnCrease(const Vec3& p, int crease) const
{
  if (crease < 0 || crease >= static_cast<int>(T->creases.size()))
    throw std::out_of_range("closestOnCrease: no crease " + std::to_string(crease));
  return closestIn(T->creases[crease], p, crease);
}

int SurfaceOracle::subdomainAt(const Vec3& p) const
{
  const auto& comps = Complex.components();
  int deepest = -1;
  for (size_t c = 0; c < comps.size(); ++c)
  {
    const auto& cs = T->components[c];
    bool inBox = true;
    for (int k = 0; k < 3; ++k)
      inBox = inBox && p[k] >= cs.box.min[k] && p[k] <= cs.box.max[k];
    if (!inBox)
      continue;
    if ((*cs.side)(toCgal(p)) == CGAL::ON_UNBOUNDED_SIDE)
      continue;
    if (deepest < 0 || comps[c].depth > comps[deepest].depth)
      deepest = static_cast<int>(c);
  }
  return deepest < 0 ? 0 : comps[deepest].insideSubdomain;
}

} // namespace isotet
