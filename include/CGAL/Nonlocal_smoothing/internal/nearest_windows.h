// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_NEAREST_WINDOWS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_NEAREST_WINDOWS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/internal/block_nearest_search.h>
#include <CGAL/Nonlocal_smoothing/internal/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/patches.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The update's peer window of every point: its k nearest points, found in blocks of the
// patches' visit order (`Block_nearest_search`). A window lists the point's patch first, as the
// patch row has it (the update leaves the own patch out as a prefix), then its other nearest
// points in the order of the block's superset: the rows depend on the block only, so sequential
// and parallel runs stay bitwise equal, and no sort is needed. `PatchRows` is `Patches` or
// `Compact_patches`.
template <typename PatchRows = Patches>
class Nearest_windows
{
  // A set of a few point indices (a patch): open addressing in a table of at least four times as
  // many slots, so that a window's lookups cost a hash each and the memory does not grow with the
  // cloud.
  class Index_set
  {
  public:
    void clear(std::size_t capacity)
    {
      m_bits = 4;
      while((std::size_t(1) << m_bits) < 4 * capacity)
        ++m_bits;
      m_slots.assign(std::size_t(1) << m_bits, empty);
      m_mask = (std::size_t(1) << m_bits) - 1;
    }
    void insert(Index q)
    {
      std::size_t s = slot(q);
      while(m_slots[s] != empty && m_slots[s] != q)
        s = (s + 1) & m_mask;
      m_slots[s] = q;
    }
    bool contains(Index q) const
    {
      for(std::size_t s = slot(q); m_slots[s] != empty; s = (s + 1) & m_mask)
        if(m_slots[s] == q)
          return true;
      return false;
    }

  private:
    static constexpr Index empty = (std::numeric_limits<Index>::max)();
    // Fibonacci hashing: the top bits of the product, which depend on all bits of q.
    std::size_t slot(Index q) const { return std::size_t((std::uint64_t(q) * 0x9E3779B97F4A7C15ull) >> (64 - m_bits)); }
    std::vector<Index> m_slots;
    unsigned int m_bits = 4;
    std::size_t m_mask = 15;
  };

public:
  Nearest_windows(const Neighbor_index& index, const PatchRows& patches, unsigned int k)
    : m_patches(patches), m_search(index, patches.visit_order, k)
  {}

  unsigned int size() const { return m_search.size(); }

  // The point at `rank` in the visit order.
  Index point_at(std::size_t rank) const { return m_search.point_at(rank); }

  // Writes the window of the point at `rank` in the visit order into `row` (room for size()
  // entries); returns its size.
  Index query(std::size_t rank, Index* row) const
  {
    const Index i = point_at(rank);
    const unsigned int k = size();
    std::size_t w = 0;
    static thread_local Index_set patch;
    static thread_local std::vector<Index> buffer;
    const Patch_row own = m_patches.row(i, buffer);
    patch.clear(own.size());
    for(const Index* it = own.begin(); it != own.end() && w < k; ++it)
    {
      row[w++] = *it;
      patch.insert(*it);
    }
    for(Index q : m_search.others(rank))
    {
      if(w == k)
        break;
      if(!patch.contains(q))
        row[w++] = q;
    }
    return Index(w);
  }

private:
  const PatchRows& m_patches;
  const Block_nearest_search m_search;
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_NEAREST_WINDOWS_H
