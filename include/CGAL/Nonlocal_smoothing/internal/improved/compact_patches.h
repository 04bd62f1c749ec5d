// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_COMPACT_PATCHES_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_COMPACT_PATCHES_H

#include <CGAL/Nonlocal_smoothing/internal/common/block_nearest_search.h>
#include <CGAL/Nonlocal_smoothing/internal/common/freed_memory.h>
#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/common/neighbor_index.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>
#include <CGAL/Nonlocal_smoothing/internal/common/point_loop.h>

#include <CGAL/assertions.h>

#include <Eigen/Core>

#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The patches of `Patches` in half the memory, for the improved variant, whose patches are the
// largest per-point state (K = 120 indices, 480 bytes, on large noisy clouds).
//
// A patch member j of point i is stored as the difference of their ranks in the visit order (a
// Hilbert sort): neighbours in space are mostly neighbours on the curve, so the difference fits in
// 16 bits for about 95% of the members at 1M points (98% at 100k). The others, where the patch
// crosses the border of two distant stretches of the curve, take the escape value and are stored in
// an overflow array (`append_escaped_rank()`). A row is decoded in order into a buffer, in the
// order it was stored.
//
// The rows are stored by rank, in blocks of `block_rows` consecutive ranks: the last stage that
// reads them (`for_each_point_releasing_rows()`) frees each block once it has been read, so that
// its own output never coexists with all the rows.

// The 16-bit value that marks a member stored elsewhere (in the overflow array, or there as two halves).
constexpr std::int16_t rank_escape = (std::numeric_limits<std::int16_t>::min)();

// Whether a difference of ranks is stored as itself: in 16 bits and not the escape value.
inline bool is_stored_difference(std::int64_t delta)
{
  return delta > rank_escape && delta <= (std::numeric_limits<std::int16_t>::max)();
}

// The escaped members of a row, in the overflow array, by their ranks: a member whose rank is within
// 16 bits of the previous escaped member's (the escaped members of a row mostly lie on one other
// stretch of the curve) takes one value, the difference; the first member of the row and the
// others take the escape value and the rank's two 16-bit halves. On fandisk at 1M points this is
// about 2.3 bytes per escaped member instead of a 4-byte index.
inline void append_escaped_rank(Index rank, const Index* previous, std::vector<std::int16_t>& out)
{
  static_assert(sizeof(Index) == 4, "a rank is stored as two 16-bit halves");
  if(previous != nullptr)
  {
    const std::int64_t delta = std::int64_t(rank) - std::int64_t(*previous);
    if(is_stored_difference(delta))
    {
      out.push_back(std::int16_t(delta));
      return;
    }
  }
  out.push_back(rank_escape);
  out.push_back(std::int16_t(std::uint16_t(rank >> 16)));
  out.push_back(std::int16_t(std::uint16_t(rank & 0xffffu)));
}

// Reads the ranks that `append_escaped_rank()` wrote for one row, in order.
class Escaped_rank_reader
{
public:
  explicit Escaped_rank_reader(const std::int16_t* values) : m_next(values) {}

  Index next()
  {
    if(*m_next == rank_escape)
    {
      m_rank = (Index(std::uint16_t(m_next[1])) << 16) | Index(std::uint16_t(m_next[2]));
      m_next += 3;
    }
    else
      m_rank = Index(std::int64_t(m_rank) + *m_next++);
    return m_rank;
  }

private:
  const std::int16_t* m_next;
  Index m_rank = 0;
};

struct Compact_patches
{
  static constexpr std::int16_t escape = rank_escape;
  // About 1 MB of rows per block at K = 120.
  static constexpr std::size_t block_rows = 4096;

  std::size_t stride = 0;
  std::vector<Index> visit_order;    // the Hilbert order of `Patches::visit_order`
  std::vector<Index> rank;           // rank[visit_order[r]] = r
  // Block b: stride values for each rank r in [b block_rows, (b + 1) block_rows): rank of the
  // member minus rank of the centre, or `escape`. Null once freed.
  std::vector<std::unique_ptr<std::int16_t[]> > delta_blocks;
  // The number of members of each row: one per point for radius patches; for k-nearest patches,
  // whose rows all have min(K, N) members, empty and `uniform_size` instead.
  std::vector<Index> sizes;
  Index uniform_size = 0;
  std::size_t count = 0;             // the number of rows (points)
  std::vector<Index> overflow_begin; // where the escaped members of row i start in `overflow`
  std::vector<std::int16_t> overflow;  // the escaped members' ranks (`append_escaped_rank()`)
  // k-nearest patches only (empty for radius patches): the squared distance of the farthest
  // member of each row, as `Block_nearest_search` computes it. A search over the same index finds
  // the patch's members as the points no farther than that (ties at the border aside), so the
  // update recognises the own patch in its window without the rows.
  std::vector<double> reach;

  std::size_t size() const { return count; }
  Index row_size(std::size_t i) const { return sizes.empty() ? uniform_size : sizes[i]; }

  // Allocates the blocks of `n` rows (zeroed).
  void allocate_rows(std::size_t n)
  {
    delta_blocks.clear();
    for(std::size_t first = 0; first < n; first += block_rows)
      delta_blocks.emplace_back(new std::int16_t[(std::min)(block_rows, n - first) * stride]());
  }

  // The stored values of row i (`stride` of them, the first `row_size(i)` used).
  const std::int16_t* encoded_row(std::size_t i) const
  {
    return delta_blocks[rank[i] / block_rows].get() + (rank[i] % block_rows) * stride;
  }
  std::int16_t* encoded_row(std::size_t i)
  {
    return const_cast<std::int16_t*>(static_cast<const Compact_patches&>(*this).encoded_row(i));
  }

  // Frees the rows (what the update does not need: `visit_order` and `reach` stay).
  void release_rows()
  {
    std::vector<Index>().swap(rank);
    std::vector<std::unique_ptr<std::int16_t[]> >().swap(delta_blocks);
    std::vector<Index>().swap(sizes);
    std::vector<Index>().swap(overflow_begin);
    std::vector<std::int16_t>().swap(overflow);
  }

  // Row i, decoded into `buffer` (resized as needed).
  Patch_row row(std::size_t i, std::vector<Index>& buffer) const { return leading(i, stride, buffer); }

  // The first m members of row i (all of them if it has fewer), decoded into `buffer`.
  Patch_row leading(std::size_t i, std::size_t m, std::vector<Index>& buffer) const
  {
    const Index n = Index((std::min)(m, std::size_t(row_size(i))));
    if(buffer.size() < n)
      buffer.resize(n);
    const std::int16_t* d = encoded_row(i);
    Escaped_rank_reader escaped(overflow.data() + overflow_begin[i]);
    const std::int64_t base = rank[i];
    for(Index c = 0; c < n; ++c)
      buffer[c] = visit_order[d[c] == escape ? std::size_t(escaped.next()) : std::size_t(base + d[c])];
    return Patch_row(buffer.data(), buffer.data() + n);
  }
};

// `f(i)` for every point, block by block of the visit order (each block through
// `for_each_index()`, one unit of progress per point), each block's rows freed once `f` has seen
// them (and its pages returned to the system: `return_freed_memory()`), and every row array at the
// end: for the last stage that reads the rows. Returns false if `advance` stopped it, the rows then
// partly freed.
template <typename ConcurrencyTag, typename Advance, typename Function>
bool for_each_point_releasing_rows(Compact_patches& patches, Advance& advance, const Function& f)
{
  const std::size_t n = patches.size();
  CGAL_precondition(patches.visit_order.size() == n);
  for(std::size_t b = 0, first = 0; first < n; ++b, first += Compact_patches::block_rows)
  {
    const std::size_t last = (std::min)(n, first + Compact_patches::block_rows);
    if(!for_each_index<ConcurrencyTag>(boost::make_iterator_range(patches.visit_order.begin() + std::ptrdiff_t(first),
                                                                  patches.visit_order.begin() + std::ptrdiff_t(last)),
                                       advance, f))
      return false;
    patches.delta_blocks[b].reset();
    return_freed_memory();
  }
  patches.release_rows();
  return_freed_memory();
  return true;
}

// How many of a k-nearest patch's members come first, by increasing distance: the stages that
// read a row's leading members (the sheet fits' core, the noise's core fits, the orientation
// graph) read at most this many.
constexpr unsigned int sorted_patch_prefix = 16;

// A patch row: the central point, then its `sorted_patch_prefix` nearest points by increasing
// squared distance (ties by index), then the others in an order that depends only on the
// neighbours' order. `neighbors` and `squared_distances` are the other members and their squared
// distances to the centre, as the search reports them. Returns the largest of those (the row's
// reach, 0 for a row of the centre alone).
inline double patch_row_with_sorted_prefix(Index centre, const std::vector<Index>& neighbors,
                                           const std::vector<double>& squared_distances, std::vector<Index>& row)
{
  static thread_local std::vector<std::pair<double, Index> > members;
  members.clear();
  double reach = 0.;
  for(std::size_t c = 0; c < neighbors.size(); ++c)
  {
    members.emplace_back(squared_distances[c], neighbors[c]);
    reach = (std::max)(reach, squared_distances[c]);
  }
  const std::size_t prefix = (std::min<std::size_t>)(sorted_patch_prefix, members.size());
  if(prefix > 0)
  {
    std::nth_element(members.begin(), members.begin() + std::ptrdiff_t(prefix - 1), members.end());
    std::sort(members.begin(), members.begin() + std::ptrdiff_t(prefix));
  }
  row.resize(1 + members.size());
  row[0] = centre;
  for(std::size_t c = 0; c < members.size(); ++c)
    row[c + 1] = members[c].second;
  return reach;
}

// The patches of `compute_patches()`, stored compactly. One unit of progress per point; returns
// false if `advance` stopped it.
// The k-nearest patches come from `Block_nearest_search` over the visit order (on fandisk at 1%
// noise, 6.0-6.2 s per iteration at 1M points against 8.8-8.9 s for a KD-tree query per point),
// their rows ordered by `patch_row_with_sorted_prefix()` from the search's distances; the radius
// patches' rows are sorted by `sort_row_by_distance()`.
template <typename ConcurrencyTag, typename Advance>
bool compute_compact_patches(const std::vector<Eigen::Vector3d>& points, const Neighbor_index& index,
                             unsigned int k, double radius, Advance& advance, Compact_patches& patches)
{
  const std::size_t n = index.size();
  patches.stride = k;
  patches.visit_order = index.spatial_order();
  patches.rank.assign(n, 0);
  for(std::size_t r = 0; r < n; ++r)
    patches.rank[patches.visit_order[r]] = Index(r);
  patches.allocate_rows(n);
  patches.count = n;
  patches.uniform_size = Index((std::min<std::size_t>)(k, n));
  patches.sizes.assign(radius == 0. ? 0 : n, 0);
  patches.overflow_begin.assign(n, 0);
  patches.overflow.clear();
  patches.reach.assign(radius == 0. ? n : 0, 0.);
  std::mutex overflow_mutex;
  // Stores row i in its compact form.
  auto store = [&](Index i, const Index* row, Index size)
  {
    static thread_local std::vector<std::int16_t> escaped;
    if(radius != 0.)
      patches.sizes[i] = size;
    else if(size != patches.uniform_size) // `Block_nearest_search` gives min(K, N) - 1 others
      throw std::logic_error("nonlocal smoothing: a k-nearest patch of unexpected size");
    std::int16_t* d = patches.encoded_row(i);
    const std::int64_t base = patches.rank[i];
    escaped.clear();
    const Index* previous = nullptr;
    for(Index c = 0; c < size; ++c)
    {
      const std::int64_t delta = std::int64_t(patches.rank[row[c]]) - base;
      if(!is_stored_difference(delta))
      {
        d[c] = Compact_patches::escape;
        append_escaped_rank(patches.rank[row[c]], previous, escaped);
        previous = &patches.rank[row[c]];
      }
      else
        d[c] = std::int16_t(delta);
    }
    if(!escaped.empty())
    {
      const std::lock_guard<std::mutex> lock(overflow_mutex);
      if(patches.overflow.size() + escaped.size() > (std::numeric_limits<Index>::max)())
        throw std::length_error("nonlocal smoothing: the patches' overflow exceeds the 32-bit index type");
      patches.overflow_begin[i] = Index(patches.overflow.size());
      patches.overflow.insert(patches.overflow.end(), escaped.begin(), escaped.end());
    }
  };
  bool done = false;
  if(radius == 0.)
  {
    const Block_nearest_search search(index, patches.visit_order, k);
    done = for_each_point<ConcurrencyTag>(n, advance, [&](Index rank)
    {
      static thread_local std::vector<Index> row;
      const Index i = search.point_at(rank);
      const Block_nearest_search::Neighbors others = search.others(rank);
      patches.reach[i] = patch_row_with_sorted_prefix(i, others.points, others.squared_distances, row);
      store(i, row.data(), Index(row.size()));
    });
  }
  else
    done = for_each_point<ConcurrencyTag>(n, patches.visit_order, advance, [&](Index i)
    {
      static thread_local std::vector<Index> row;
      row.resize(k);
      const Index size = index.query(i, k, radius, row.data());
      sort_row_by_distance(points, i, row.data(), size);
      store(i, row.data(), size);
    });
  // The overflow grew by doubling: up to half of it would stay unused through the iteration.
  patches.overflow.shrink_to_fit();
  return done;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_COMPACT_PATCHES_H
