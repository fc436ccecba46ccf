// The position of cells in CGAL's Compact_container, the order in which a scan of all
// cells meets them. The incremental update lists its fresh cells in that order, as the
// scanning update would (the records it computes depend on the order to the bit).
//
// Compact_container::index(c) finds c's block by a linear search of the block list, and
// a container of n cells has about sqrt(n / 8) blocks (each 16 items larger than the
// last): at 1.5 M tets some 500 comparisons per cell, a term growing like n^1.5 over a
// run. Sorted by address, the cells of one block are contiguous; one index() call per
// block met, and CGAL's own block arithmetic (Addition_size_policy, which its operator[]
// uses), give the block's address range and first position, and so every other cell's
// position in it.
#pragma once

#include <CGAL/Compact_container.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace isotet::detail {

/// Sorts `handles` (each a used element of `container`) into container order and drops
/// repeats. The container must use CGAL's default block sizes (Addition_size_policy with
/// CGAL's initial size and increment), as a triangulation's cell container does.
template <class Container, class Handle>
void sortInContainerOrder(const Container& container, std::vector<Handle>& handles)
{
  using Item = typename Container::value_type;
  using Size = typename Container::size_type;
  using Policy =
    CGAL::Addition_size_policy<CGAL_INIT_COMPACT_CONTAINER_BLOCK_SIZE, CGAL_INCREMENT_COMPACT_CONTAINER_BLOCK_SIZE>;
  std::vector<std::pair<const Item*, Handle>> byAddress;
  byAddress.reserve(handles.size());
  for (Handle h : handles)
    byAddress.emplace_back(&*h, h);
  std::sort(byAddress.begin(), byAddress.end(),
            [](const auto& x, const auto& y) { return std::less<const Item*>()(x.first, y.first); });
  std::vector<std::pair<Size, Handle>> byPosition;
  byPosition.reserve(byAddress.size());
  const Item* blockBegin = nullptr; // the block's first slot (a sentinel)
  const Item* blockEnd = nullptr;   // one past its last slot (a sentinel)
  Size blockFirst = 0;              // position of the item after blockBegin
  for (std::size_t k = 0; k < byAddress.size(); ++k)
  {
    const auto& [address, handle] = byAddress[k];
    if (k > 0 && address == byAddress[k - 1].first)
      continue;
    const bool inBlock = blockBegin && !std::less<const Item*>()(address, blockBegin) &&
                         std::less<const Item*>()(address, blockEnd);
    if (!inBlock)
    {
      const Size position = container.index(handle);
      Size slot = 0, block = 0; // slot: from the block's first sentinel
      Policy::template get_index_and_block<Container>(position, slot, block);
      blockBegin = address - slot;
      blockEnd = blockBegin + (Policy::first_block_size + CGAL_INCREMENT_COMPACT_CONTAINER_BLOCK_SIZE * block) + 2;
      blockFirst = position - (slot - 1);
    }
    byPosition.emplace_back(blockFirst + static_cast<Size>(address - blockBegin - 1), handle);
  }
  std::sort(byPosition.begin(), byPosition.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  handles.resize(byPosition.size());
  for (std::size_t k = 0; k < byPosition.size(); ++k)
    handles[k] = byPosition[k].second;
}

} // namespace isotet::detail
