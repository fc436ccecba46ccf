#include "VertexRelocation.h"

#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>

namespace isotet::detail {

namespace {

/// A cell of the link's triangulation: which of its facets lie on the hole's boundary
/// (the index of that boundary facet, -1 for none), whether it fills the hole, and the
/// cell made from it in the mesher's triangulation.
struct LinkCellInfo
{
  std::array<int, 4> boundary{-1, -1, -1, -1};
  bool inside = false;
  CellHandle made;
};

using LinkVertexBase = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>; // index into the link
using LinkCellBase =
  CGAL::Triangulation_cell_base_with_info_3<LinkCellInfo, Kernel, CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using LinkTriangulation =
  CGAL::Delaunay_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<LinkVertexBase, LinkCellBase>>;
using LinkCell = LinkTriangulation::Cell_handle;
using LinkVertex = LinkTriangulation::Vertex_handle;

/// 0 for an even permutation of four cell positions, 1 for an odd one.
int parity(const std::array<int, 4>& positions)
{
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      inversions += positions[i] > positions[j];
  return inversions & 1;
}

bool cgalMove(Delaunay& tr, VertexHandle v, const Point& p, std::vector<CellHandle>& fresh)
{
  const size_t first = fresh.size();
  if (tr.move_if_no_collision_and_give_new_cells(v, p, std::back_inserter(fresh)) == v)
    return true;
  fresh.resize(first);
  return false;
}

/// The cells incident to v, by a walk across the facets through v, marked visited with
/// the data field CGAL's own walks use and leave clear (its incident_cells allocates a
/// deque each call).
void starOf(VertexHandle v, std::vector<CellHandle>& star)
{
  star.assign(1, v->cell());
  v->cell()->tds_data().mark_in_conflict();
  for (size_t k = 0; k < star.size(); ++k)
  {
    const CellHandle c = star[k];
    for (int i = 0; i < 4; ++i)
    {
      const CellHandle n = c->neighbor(i);
      if (c->vertex(i) == v || !n->tds_data().is_clear())
        continue;
      n->tds_data().mark_in_conflict();
      star.push_back(n);
    }
  }
  for (CellHandle c : star)
    c->tds_data().clear();
}

/// A small open-addressing map from non-zero 64-bit keys to non-negative ints: a link
/// has a few dozen vertices and a hole a few dozen facets, and a sorted vector's binary
/// search cost more here than the rest of the matching (its branches mispredict).
class SmallKeyMap
{
public:
  explicit SmallKeyMap(size_t entries)
  {
    while ((size_t(1) << Bits) < 2 * entries)
      ++Bits;
    Slots.assign(size_t(1) << Bits, {0, -1});
  }
  /// The value of `key`, or -1.
  int find(std::uint64_t key) const
  {
    for (size_t s = slot(key);; s = (s + 1) & (Slots.size() - 1))
      if (Slots[s].first == key || Slots[s].first == 0)
        return Slots[s].first == key ? Slots[s].second : -1;
  }
  void insert(std::uint64_t key, int value)
  {
    size_t s = slot(key);
    while (Slots[s].first != 0)
      s = (s + 1) & (Slots.size() - 1);
    Slots[s] = {key, value};
  }

private:
  size_t slot(std::uint64_t key) const { return size_t((key * 0x9E3779B97F4A7C15ull) >> (64 - Bits)); }
  int Bits = 1;
  std::vector<std::pair<std::uint64_t, int>> Slots;
};

std::uint64_t vertexKey(VertexHandle u) { return reinterpret_cast<std::uintptr_t>(&*u); }

/// A facet's three link indices, sorted, in one integer (never 0: the indices differ).
std::uint64_t facetKey(int a, int b, int c)
{
  if (a > b)
    std::swap(a, b);
  if (b > c)
    std::swap(b, c);
  if (a > b)
    std::swap(a, b);
  return (std::uint64_t(a) << 42) | (std::uint64_t(b) << 21) | std::uint64_t(c);
}

/// A facet of a cell as the matching sees it: its key, and the parity of the cell's
/// positions of its three vertices listed by increasing link index, with the position
/// opposite the facet last. Two positively oriented cells on the same side of the facet
/// agree on it; two on opposite sides do not.
struct FacetSide
{
  std::uint64_t key;
  int parity;
};

FacetSide facetSide(std::array<int, 3> index, const std::array<int, 3>& position, int opposite)
{
  int swaps = parity({position[0], position[1], position[2], opposite});
  for (int a = 0; a < 2; ++a) // sorting three by index, one transposition at a time
    for (int b = 0; b < 2 - a; ++b)
      if (index[b] > index[b + 1])
      {
        std::swap(index[b], index[b + 1]);
        swaps ^= 1;
      }
  return {facetKey(index[0], index[1], index[2]), swaps};
}

[[noreturn]] void inconsistent(const char* what)
{
  throw std::logic_error(std::string("relocateVertex: ") + what);
}

} // namespace

bool relocateVertex(Delaunay& tr, VertexHandle v, const Point& p, std::vector<CellHandle>& fresh)
{
  if (v->point() == p)
    return true;
  std::vector<CellHandle> star;
  if (tr.dimension() == 3)
    starOf(v, star);
  // Next to the infinite vertex the hole is not bounded by finite facets: CGAL's move
  // knows that case, and the mesher never meets it (far corners make the hull).
  if (tr.dimension() != 3 || std::any_of(star.begin(), star.end(), [&](CellHandle c) { return tr.is_infinite(c); }))
    return cgalMove(tr, v, p, fresh);
  Delaunay::Locate_type type;
  int li, lj;
  const CellHandle located = tr.locate(p, type, li, lj, v->cell());
  if (type == Delaunay::VERTEX)
    return false;
  if (tr.is_infinite(located))
    return cgalMove(tr, v, p, fresh);

  // 1. Insert p: the triangulation holds v (at its old place) and q (at p).
  const VertexHandle q = tr.insert(p, type, located, li, lj);
  starOf(v, star);
  std::vector<CellHandle> pointStar;
  starOf(q, pointStar);

  // 2. The link of v: every vertex of its star but v, indexed as the star's cells list
  // them (a deterministic order, in which each is near the last).
  std::vector<VertexHandle> link;
  std::vector<std::array<int, 4>> linkIndex(star.size()); // of each star cell's vertices; v: -1
  SmallKeyMap indexOf(3 * star.size());
  for (size_t j = 0; j < star.size(); ++j)
  {
    const CellHandle c = star[j];
    if (tr.is_infinite(c))
      inconsistent("the star of a vertex inside the hull reached the infinite vertex");
    for (int k = 0; k < 4; ++k)
    {
      const VertexHandle u = c->vertex(k);
      if (u == v)
      {
        linkIndex[j][k] = -1;
        continue;
      }
      int index = indexOf.find(vertexKey(u));
      if (index < 0)
      {
        index = static_cast<int>(link.size());
        link.push_back(u);
        indexOf.insert(vertexKey(u), index);
      }
      linkIndex[j][k] = index;
    }
  }

  // 3. Its Delaunay triangulation. Cells of the new triangulation inside the hole have
  // their vertices on the link and empty circumspheres, so they are cells of this one
  // (the symbolic perturbation depends on the points only, so ties break alike).
  LinkTriangulation local;
  LinkCell hint;
  for (size_t k = 0; k < link.size(); ++k)
  {
    const LinkVertex lv = local.insert(link[k]->point(), hint);
    lv->info() = static_cast<int>(k);
    hint = lv->cell();
  }
  if (local.dimension() != 3 || local.number_of_vertices() != link.size())
    inconsistent("the link of an interior vertex does not span a volume");

  // 4. Each hole facet (the facet of a star cell opposite v) among the facets of the
  // link's triangulation, matched by their vertices, and which of its two cells lies on
  // v's side: both triangulations orient their cells positively, so that side's cell
  // lists the facet's three vertices in an order of the same parity as the star cell
  // does, with the fourth vertex last.
  struct Outside
  {
    CellHandle cell;
    int index;
  };
  std::vector<Outside> outside(star.size());
  SmallKeyMap hole(star.size()); // a hole facet's key to its star cell
  std::vector<int> facetParity(star.size());
  for (size_t j = 0; j < star.size(); ++j)
  {
    const CellHandle c = star[j];
    const int iv = c->index(v);
    const CellHandle n = c->neighbor(iv);
    outside[j] = {n, n->index(c)};
    std::array<int, 3> position, index;
    for (int m = 0; m < 3; ++m)
    {
      position[m] = (iv + 1 + m) & 3;
      index[m] = linkIndex[j][position[m]];
    }
    const FacetSide side = facetSide(index, position, iv);
    facetParity[j] = side.parity;
    hole.insert(side.key, static_cast<int>(j));
  }
  std::vector<LinkCell> filling;
  std::vector<char> matched(star.size(), 0);
  for (auto lc = local.finite_cells_begin(); lc != local.finite_cells_end(); ++lc)
    for (int f = 0; f < 4; ++f)
    {
      std::array<int, 3> position, index;
      for (int m = 0; m < 3; ++m)
      {
        position[m] = (f + 1 + m) & 3;
        index[m] = lc->vertex(position[m])->info();
      }
      const int j = hole.find(facetKey(index[0], index[1], index[2]));
      if (j < 0)
        continue;
      if (facetSide(index, position, f).parity != facetParity[j])
        continue; // the cell on the other side of the facet, outside the hole
      if (matched[j]++)
        inconsistent("a facet of the hole bounds two cells of the link's triangulation");
      lc->info().boundary[f] = j;
      if (!lc->info().inside)
      {
        lc->info().inside = true;
        filling.push_back(lc);
      }
    }
  if (std::count(matched.begin(), matched.end(), 1) != static_cast<std::ptrdiff_t>(star.size()))
    inconsistent("a facet of the hole is not a finite facet of the link's triangulation");
  // 5. The rest of the filling: cells reached across facets that are not on the boundary.
  for (size_t k = 0; k < filling.size(); ++k)
    for (int f = 0; f < 4; ++f)
    {
      if (filling[k]->info().boundary[f] >= 0)
        continue;
      const LinkCell n = filling[k]->neighbor(f);
      if (n->info().inside)
        continue;
      if (local.is_infinite(n))
        inconsistent("the hole's filling leaks out of it");
      n->info().inside = true;
      filling.push_back(n);
    }

  // 6. The new cells, q renamed v, linked to each other and to the cells around the hole.
  const auto meshVertex = [&](LinkVertex lv) {
    const VertexHandle u = link[lv->info()];
    return u == q ? v : u;
  };
  for (LinkCell lc : filling)
  {
    lc->info().made = tr.tds().create_cell(meshVertex(lc->vertex(0)), meshVertex(lc->vertex(1)),
                                           meshVertex(lc->vertex(2)), meshVertex(lc->vertex(3)));
    fresh.push_back(lc->info().made);
  }
  for (LinkCell lc : filling)
  {
    const CellHandle c = lc->info().made;
    for (int f = 0; f < 4; ++f)
    {
      const int j = lc->info().boundary[f];
      if (j >= 0)
      {
        c->set_neighbor(f, outside[j].cell);
        outside[j].cell->set_neighbor(outside[j].index, c);
      }
      else
        c->set_neighbor(f, lc->neighbor(f)->info().made);
      c->vertex(f)->set_cell(c);
    }
  }
  // Cells that p's insertion made and v's removal kept: they are new too.
  std::sort(star.begin(), star.end());
  for (CellHandle c : pointStar)
    if (!std::binary_search(star.begin(), star.end(), c))
    {
      c->set_vertex(c->index(q), v);
      v->set_cell(c);
      fresh.push_back(c);
    }
  for (CellHandle c : star)
    tr.tds().delete_cell(c);
  tr.tds().delete_vertex(q);
  v->set_point(p);
  return true;
}

} // namespace isotet::detail
