// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_NEAREST_WINDOWS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_NEAREST_WINDOWS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/internal/common/block_nearest_search.h>
#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The own patch of a k-nearest patch, recognised by its reach (`Compact_patches::reach`): the
// window points no farther than the patch's farthest member. Both come from `Block_nearest_search`
// over the same index, which computes a pair's squared distance the same way in every search, so
// these are the patch's members; where points tie at the patch's border and the patch took only
// some of them, the others are left out too (equally near, they are no different peers).
class Patch_within_reach
{
public:
  explicit Patch_within_reach(const std::vector<double>& reach) : m_reach(reach) {}

  void enter(Index) const {}
  bool contains(Index i, Index, double squared_distance) const { return squared_distance <= m_reach[i]; }

private:
  const std::vector<double>& m_reach;
};

// The own patch by its members, for patches that are not the nearest points (radius patches):
// the row of the point is decoded and put in a set of a few indices (open addressing in a table
// of at least four times as many slots, so that a lookup costs a hash and the memory does not grow
// with the cloud). `PatchRows` is `Patches` or `Compact_patches`; `enter()` and `contains()` use
// thread-local storage, so a thread checks one point at a time.
template <typename PatchRows>
class Patch_members
{
public:
  explicit Patch_members(const PatchRows& patches) : m_patches(patches) {}

  void enter(Index i) const
  {
    static thread_local std::vector<Index> buffer;
    const Patch_row own = m_patches.row(i, buffer);
    Index_set& set = members();
    set.clear(own.size());
    for(Index q : own)
      set.insert(q);
  }
  bool contains(Index, Index q, double) const { return members().contains(q); }

private:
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

  static Index_set& members()
  {
    static thread_local Index_set set;
    return set;
  }

  const PatchRows& m_patches;
};

// The update's peers of every point: the points of its window (its k nearest points, found in
// blocks of the visit order by `Block_nearest_search`) outside its own patch (`OwnPatch`:
// `Patch_within_reach` or `Patch_members`), in the order of the block's superset: the rows depend
// on the block only, so sequential and parallel runs stay bitwise equal, and no sort is needed.
// With `Patch_within_reach` the update needs no patch row, so the patches' rows can be freed
// before it.
template <typename OwnPatch>
class Nearest_windows
{
public:
  Nearest_windows(const Neighbor_index& index, const std::vector<Index>& visit_order, unsigned int k,
                  const OwnPatch& own)
    : m_own(own), m_search(index, visit_order, k)
  {}

  // The window's size: k, or the number of points if smaller (the point and its own patch
  // included).
  unsigned int size() const { return m_search.size(); }

  // The point at `rank` in the visit order.
  Index point_at(std::size_t rank) const { return m_search.point_at(rank); }

  // Writes the peers of the point at `rank` in the visit order into `row` (room for size()
  // entries); returns their number.
  Index query(std::size_t rank, Index* row) const
  {
    const Index i = point_at(rank);
    m_own.enter(i);
    const Block_nearest_search::Neighbors others = m_search.others(rank);
    Index w = 0;
    for(std::size_t c = 0; c < others.points.size(); ++c)
      if(!m_own.contains(i, others.points[c], others.squared_distances[c]))
        row[w++] = others.points[c];
    return w;
  }

private:
  const OwnPatch m_own;
  const Block_nearest_search m_search;
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_NEAREST_WINDOWS_H
