// Sorting (key, position) pairs by a radix sort: the restricted update sorts six
// packed edge keys per new cell every batch, and std::sort of them was 4% of
// refinement's time on fandisk at 2%.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace isotet::detail {

using KeyedPosition = std::pair<std::uint64_t, std::uint32_t>;

/// Sorts the pairs as std::sort does (by key, then by position), given that the
/// positions increase along the vector: a stable sort by key alone then gives the same
/// order. Large inputs go through a least-significant-digit radix sort over the key
/// bits that are not the same in every key (11-bit digits); small ones to std::sort,
/// which is faster there. `scratch` is a buffer the caller may keep between calls.
inline void sortByKeyThenPosition(std::vector<KeyedPosition>& pairs, std::vector<KeyedPosition>& scratch)
{
  constexpr std::size_t SmallestForRadix = 2048;
  if (pairs.size() < SmallestForRadix)
  {
    std::sort(pairs.begin(), pairs.end());
    return;
  }
  std::uint64_t any = 0, all = ~std::uint64_t(0);
  for (const KeyedPosition& p : pairs)
  {
    any |= p.first;
    all &= p.first;
  }
  const std::uint64_t varying = any ^ all; // bits in which some keys differ
  constexpr int DigitBits = 11;
  constexpr std::uint64_t DigitMask = (std::uint64_t(1) << DigitBits) - 1;
  scratch.resize(pairs.size());
  std::array<std::uint32_t, DigitMask + 1> start;
  for (int shift = 0; shift < 64;)
  {
    // A digit starts at the next varying bit: ids fill the low bits of each half of a
    // packed edge key, so the constant bits in between cost no pass.
    if (((varying >> shift) & 1) == 0)
    {
      ++shift;
      continue;
    }
    start.fill(0);
    for (const KeyedPosition& p : pairs)
      ++start[(p.first >> shift) & DigitMask];
    std::uint32_t sum = 0;
    for (std::uint32_t& s : start)
      sum += std::exchange(s, sum);
    for (const KeyedPosition& p : pairs) // in order: equal digits keep their order (stable)
      scratch[start[(p.first >> shift) & DigitMask]++] = p;
    pairs.swap(scratch);
    shift += DigitBits;
  }
}

} // namespace isotet::detail
