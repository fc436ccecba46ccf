// Walks around a vertex that leave the triangulation untouched. CGAL's incident_cells
// and adjacent_vertices mark cells and vertices as they walk, so two threads walking
// overlapping stars would spoil each other's marks. These keep a visited set of their
// own (one per thread) and list what CGAL's walks list, in the same order, so that sums
// over a star round alike either way: the optimizer plans its moves in parallel with them.
#pragma once

#include "MesherTriangulation.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace isotet::detail {

/// A set of addresses for one walk (a star's few dozen cells), emptied in O(1) by
/// starting a new generation.
class SmallAddressSet
{
public:
  void clear()
  {
    if (++Generation == 0) // wrapped: old slots could look current
    {
      Slots.assign(Slots.size(), {nullptr, 0});
      Generation = 1;
    }
    Count = 0;
  }
  /// Adds p; false when it was there already.
  bool insert(const void* p)
  {
    if (2 * (Count + 1) > Slots.size())
      grow();
    for (size_t s = slot(p);; s = (s + 1) & (Slots.size() - 1))
    {
      if (Slots[s].second != Generation)
      {
        Slots[s] = {p, Generation};
        ++Count;
        return true;
      }
      if (Slots[s].first == p)
        return false;
    }
  }

private:
  size_t slot(const void* p) const
  {
    return size_t((reinterpret_cast<std::uintptr_t>(p) * 0x9E3779B97F4A7C15ull) >> (64 - Bits));
  }
  void grow()
  {
    std::vector<std::pair<const void*, unsigned>> old(size_t(1) << (Bits + 1), {nullptr, 0});
    old.swap(Slots);
    ++Bits;
    for (const auto& [p, generation] : old)
      if (generation == Generation)
        for (size_t s = slot(p);; s = (s + 1) & (Slots.size() - 1))
          if (Slots[s].second != Generation)
          {
            Slots[s] = {p, Generation};
            break;
          }
  }
  int Bits = 5; ///< Slots has 2^Bits entries
  size_t Count = 0;
  unsigned Generation = 1;
  std::vector<std::pair<const void*, unsigned>> Slots =
    std::vector<std::pair<const void*, unsigned>>(size_t(1) << Bits, {nullptr, 0});
};

/// Walks around one vertex at a time, with scratch of its own: one per thread (a member
/// of the caller's per-thread data rather than thread_local, whose look-up in a shared
/// library cost more than the walk's hashing).
class StarWalk
{
public:
  /// The cells incident to v (a 3D triangulation) in the order of CGAL's incident_cells:
  /// its depth-first walk from v->cell() across the facets through v, each cell listed
  /// when first reached. `out` is cleared first.
  void incidentCells(VertexHandle v, std::vector<CellHandle>& out)
  {
    Seen.clear();
    Stack.clear();
    out.clear();
    const CellHandle first = v->cell();
    Seen.insert(&*first);
    out.push_back(first);
    Stack.push_back(first);
    while (!Stack.empty())
    {
      const CellHandle c = Stack.back();
      Stack.pop_back();
      for (int i = 0; i < 4; ++i)
      {
        if (c->vertex(i) == v)
          continue;
        const CellHandle next = c->neighbor(i);
        if (!Seen.insert(&*next))
          continue;
        Stack.push_back(next);
        out.push_back(next);
      }
    }
  }

  /// The finite vertices adjacent to v in the order of CGAL's finite_adjacent_vertices,
  /// from v's incident cells as incidentCells (or incident_cells) lists them: cell by
  /// cell, each vertex where first met. `out` is cleared first.
  void adjacentVertices(const Delaunay& tr, VertexHandle v, const std::vector<CellHandle>& star,
                        std::vector<VertexHandle>& out)
  {
    Seen.clear();
    out.clear();
    for (CellHandle c : star)
      for (int j = 0; j <= tr.dimension(); ++j)
      {
        const VertexHandle u = c->vertex(j);
        if (u != v && !tr.is_infinite(u) && Seen.insert(&*u))
          out.push_back(u);
      }
  }

private:
  SmallAddressSet Seen;
  std::vector<CellHandle> Stack;
};

} // namespace isotet::detail
