// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_SIMILAR_PATCH_SEARCH_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_SIMILAR_PATCH_SEARCH_H

#include <CGAL/Nonlocal_smoothing/internal/common/cache_owner.h>
#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Squared Euclidean distance between two descriptors, summed in a fixed order so that the search
// and a brute-force scan agree to the last bit.
template <std::size_t D>
double squared_descriptor_distance(const std::array<double, D>& a, const std::array<double, D>& b)
{
  double s = 0.;
  for(std::size_t d = 0; d < D; ++d)
    s += (a[d] - b[d]) * (a[d] - b[d]);
  return s;
}

// All patches j with ||v_i - v_j|| < theta (strict, as the paper), found in a uniform grid over
// descriptor space instead of the paper's O(N^2) scan: the radius is the same for every query, the
// case a grid serves best.
//
// Cells have a side of theta / 2 (a hair more, for the rounding of the cell coordinates), so the
// patches within theta of a descriptor lie in the 5 x ... x 5 block of cells around its own. The
// patches are numbered by *search position*: sorted by cell key, the cell coordinates read as one
// number with the last axis the least significant (then by index). The five cells of a column of
// that block, consecutive along the last axis, are then one interval of search positions, and
// scanning the columns in increasing order reports the similar patches in increasing search
// position without a sort: 25 intervals of a contiguous array per query (in three dimensions),
// tested with the same strict test as a brute-force scan, where a KD-tree range query walked the
// tree for each. Per-patch data laid out by search position is read nearly sequentially by the
// update loop, and consecutive queries, whose descriptors are close, read largely the same patches.
// Identical descriptors (an exact lattice, a plane sampled on a grid) are points of one cell, with
// no recursion that could grow with their number.
// With a cap, only the `cap` nearest in descriptor space are kept (ties to the query itself, then
// to the lower search position), which bounds the work of the update when the similar sets grow
// with the density of the cloud.
// A descriptor with a non-finite coordinate is similar to no patch, not even its own.
template <std::size_t D>
class Similar_patch_search
{
  static_assert(D >= 1 && D <= 3, "cell keys hold up to three 21-bit coordinates");

  static constexpr unsigned int bits = 21;
  static constexpr std::uint64_t cells_per_axis = std::uint64_t(1) << bits;
  static constexpr std::uint64_t no_cell = std::numeric_limits<std::uint64_t>::max();
  static constexpr int reach = 2; // cells on each side of the query's own
  static constexpr int span = 2 * reach + 1;

public:
  typedef std::array<double, D> Descriptor;

  // The cells of one column of the block around a cell: the column's coordinates on the first D - 1
  // axes, and bound[k], the first search position at or after its cell `k - reach` along the last
  // axis from the centre's (bound[span]: the end of its last cell).
  struct Column
  {
    std::uint64_t cell[D > 1 ? D - 1 : 1];
    Index bound[span + 1];
  };

  // Reusable per-thread buffers: the columns of the last query's cell (tagged with the search that
  // filled them: a fresh id per object, so that a new search never reads stale columns).
  struct Scratch
  {
    std::uint64_t owner = 0;
    std::uint64_t cell = 0;
    std::array<std::uint64_t, D> centre{}; // the coordinates of that cell
    std::vector<Column> columns;
    std::vector<std::pair<Index, Index> > intervals; // [first, last) search positions of a query
    std::vector<std::pair<double, Index> > nearest;  // (squared distance, position), for the cap
  };

private:
  typedef std::array<std::uint64_t, D> Cell;

public:
  Similar_patch_search(const std::vector<Descriptor>& descriptors, double theta)
    : m_theta(theta), m_squared_theta(theta * theta), m_id(next_cache_owner_id())
  {
    const std::size_t n = descriptors.size();
    choose_cells(descriptors);
    std::vector<std::pair<std::uint64_t, Index> > keyed(n);
    for(std::size_t i = 0; i < n; ++i)
      keyed[i] = std::make_pair(key_of(descriptors[i]), Index(i));
    std::sort(keyed.begin(), keyed.end());
    m_keys.resize(n);
    m_order.resize(n);
    m_position.resize(n);
    for(std::size_t d = 0; d < D; ++d)
      m_coordinates[d].resize(n);
    for(std::size_t p = 0; p < n; ++p)
    {
      m_keys[p] = keyed[p].first;
      m_order[p] = keyed[p].second;
      m_position[keyed[p].second] = Index(p);
      for(std::size_t d = 0; d < D; ++d)
        m_coordinates[d][p] = descriptors[keyed[p].second][d];
    }
  }

  std::size_t size() const { return m_order.size(); }
  Index index_of(Index position) const { return m_order[position]; }
  Index position_of(Index index) const { return m_position[index]; }
  const std::vector<Index>& order() const { return m_order; }

  // Search positions of the patches similar to patch `i` (i itself included), increasing; with
  // `cap` > 0 at most the `cap` nearest.
  void find(std::size_t i, std::size_t cap, std::vector<Index>& out, Scratch& scratch) const
  {
    out.clear();
    const Index self = m_position[i];
    if(m_keys[self] == no_cell)
      return;
    if(scratch.owner != m_id || scratch.cell != m_keys[self])
      fill_columns(self, scratch);
    select_intervals(self, scratch);
    scan_intervals(self, scratch, out);
    if(cap > 0 && out.size() > cap)
      keep_nearest(self, cap, scratch, out);
  }

private:
  // The cell side: theta / 2, enlarged by 1e-7 of itself so that two descriptors closer than theta
  // (even by the rounded strict test) are never more than two cells apart once the cell coordinates
  // are rounded (their error is below 1e-9 cells with at most 2^21 cells per axis); enlarged further
  // where the descriptors span more than 2^21 such cells, which only makes the blocks cover more.
  void choose_cells(const std::vector<Descriptor>& descriptors)
  {
    Descriptor high;
    m_low.fill(std::numeric_limits<double>::infinity());
    high.fill(-std::numeric_limits<double>::infinity());
    for(const Descriptor& v : descriptors)
      if(is_finite(v))
        for(std::size_t d = 0; d < D; ++d)
        {
          m_low[d] = (std::min)(m_low[d], v[d]);
          high[d] = (std::max)(high[d], v[d]);
        }
    double extent = 0.;
    for(std::size_t d = 0; d < D; ++d)
      if(high[d] >= m_low[d])
        extent = (std::max)(extent, high[d] - m_low[d]);
    double side = 0.5 * m_theta * (1. + 1e-7);
    if(extent / side > double(cells_per_axis - 2))
      side = extent / double(cells_per_axis - 2);
    m_cell_inverse = 1. / side; // 0 if the extent overflowed: one cell, scanned whole
    m_theta_in_cells = m_theta * m_cell_inverse;
    m_trim = m_cell_inverse > 0. && std::isfinite(m_cell_inverse) && std::isfinite(m_theta_in_cells);
  }

  static bool is_finite(const Descriptor& v)
  {
    for(std::size_t d = 0; d < D; ++d)
      if(!std::isfinite(v[d]))
        return false;
    return true;
  }

  // Coordinate d of a descriptor in cell units from the low corner: its cell is the integer part.
  double cell_units(double x, std::size_t d) const { return (x - m_low[d]) * m_cell_inverse; }

  // Clamped, so that an overflow (or 0 * inf) cannot make an out-of-range cell.
  std::uint64_t cell_coordinate(double x, std::size_t d) const
  {
    const double u = cell_units(x, d);
    if(!(u > 0.))
      return 0;
    if(u >= double(cells_per_axis - 1))
      return cells_per_axis - 1;
    return std::uint64_t(u);
  }

  static std::uint64_t key_of(const Cell& cell)
  {
    std::uint64_t key = 0;
    for(std::size_t d = 0; d < D; ++d)
      key = (key << bits) | cell[d];
    return key;
  }

  std::uint64_t key_of(const Descriptor& v) const
  {
    if(!is_finite(v))
      return no_cell;
    Cell cell;
    for(std::size_t d = 0; d < D; ++d)
      cell[d] = cell_coordinate(v[d], d);
    return key_of(cell);
  }

  Cell cell_of_key(std::uint64_t key) const
  {
    Cell cell;
    for(std::size_t d = D; d-- > 0;)
    {
      cell[d] = key & (cells_per_axis - 1);
      key >>= bits;
    }
    return cell;
  }

  // The non-empty columns of the block of cells around that of position `self`, in increasing order
  // of their keys: by their first D - 1 coordinates, the first axis the most significant.
  void fill_columns(Index self, Scratch& scratch) const
  {
    scratch.owner = m_id;
    scratch.cell = m_keys[self];
    scratch.columns.clear();
    scratch.centre = cell_of_key(m_keys[self]);
    const Cell& centre = scratch.centre;
    std::size_t count = 1;
    for(std::size_t d = 0; d + 1 < D; ++d)
      count *= span;
    for(std::size_t c = 0; c < count; ++c)
    {
      // Column c, its offsets read in base `span`, the first axis the most significant.
      Column column;
      Cell first{}; // the column's cell 0 along the last axis
      bool inside = true;
      std::size_t rest = c;
      for(std::size_t d = D - 1; d-- > 0;)
      {
        const std::int64_t x = std::int64_t(centre[d]) + std::int64_t(rest % span) - reach;
        rest /= span;
        inside = inside && x >= 0 && x < std::int64_t(cells_per_axis);
        column.cell[d] = first[d] = std::uint64_t(x);
      }
      if(!inside)
        continue;
      // Cell z of the column has the key key_of(first) + z; z = cells_per_axis is the next
      // column's first cell, i.e. the end of this one.
      const std::uint64_t first_key = key_of(first);
      for(int k = 0; k <= span; ++k)
      {
        const std::int64_t z = (std::min)((std::max)(std::int64_t(centre[D - 1]) - reach + k, std::int64_t(0)),
                                          std::int64_t(cells_per_axis));
        const std::uint64_t key = first_key + std::uint64_t(z);
        column.bound[k] = Index(std::lower_bound(m_keys.begin(), m_keys.end(), key) - m_keys.begin());
      }
      if(column.bound[0] != column.bound[span])
        scratch.columns.push_back(column);
    }
  }

  // The intervals of the columns (those of `self`'s cell, in `scratch`) that can hold a patch
  // within theta of position `self`, in increasing order. In cell units (u: `cell_units()`, as the
  // cells are computed, within 1e-9 of exact), a column whose gap to the query on the first D - 1
  // axes is g holds similar patches only within sqrt(theta^2 - |g|^2) of it along the last axis:
  // only the cells there are scanned, and no column farther than theta. The margins (1e-6 of a
  // cell, 1e-6 of theta^2) cover the rounding of the cells and of the strict test; the cells
  // themselves depend on no margin, since the cell of a coordinate is monotone in it.
  void select_intervals(Index self, Scratch& scratch) const
  {
    scratch.intervals.clear();
    const Cell& centre = scratch.centre;
    double u[D];
    for(std::size_t d = 0; d < D; ++d)
      u[d] = cell_units(m_coordinates[d][self], d);
    const double limit = m_theta_in_cells * m_theta_in_cells * (1. + 1e-6);
    const std::int64_t first_cell = std::int64_t(centre[D - 1]) - reach;
    for(const Column& column : scratch.columns)
    {
      int low = 0, high = span;
      if(m_trim)
      {
        double squared_gap = 0.;
        for(std::size_t d = 0; d + 1 < D; ++d)
        {
          const double x = double(column.cell[d]);
          const double gap = column.cell[d] > centre[d] ? x - u[d] : column.cell[d] < centre[d] ? u[d] - (x + 1.) : 0.;
          const double g = (std::max)(gap - 1e-6, 0.);
          squared_gap += g * g;
        }
        if(squared_gap >= limit)
          continue;
        const double half = std::sqrt(limit - squared_gap) + 1e-6;
        const double below = std::floor(u[D - 1] - half), above = std::floor(u[D - 1] + half);
        low = int((std::max)(below - double(first_cell), 0.));
        high = int((std::min)(above - double(first_cell) + 1., double(span)));
        if(low >= high)
          continue;
      }
      if(column.bound[low] != column.bound[high])
        scratch.intervals.emplace_back(column.bound[low], column.bound[high]);
    }
  }

  // The positions of the intervals within theta of position `self`, in increasing order:
  // branch-free (most of a block's patches pass, a branch would mispredict), the distances summed
  // as in squared_descriptor_distance().
  void scan_intervals(Index self, const Scratch& scratch, std::vector<Index>& out) const
  {
    std::size_t total = 0;
    for(const auto& interval : scratch.intervals)
      total += interval.second - interval.first;
    out.resize(total);
    Index* kept = out.data();
    std::size_t count = 0;
    double v[D];
    const double* x[D];
    for(std::size_t d = 0; d < D; ++d)
    {
      v[d] = m_coordinates[d][self];
      x[d] = m_coordinates[d].data();
    }
    for(const auto& interval : scratch.intervals)
      for(Index p = interval.first; p < interval.second; ++p)
      {
        double s = (v[0] - x[0][p]) * (v[0] - x[0][p]);
        for(std::size_t d = 1; d < D; ++d)
          s += (v[d] - x[d][p]) * (v[d] - x[d][p]);
        kept[count] = p;
        count += s < m_squared_theta ? 1 : 0;
      }
    out.resize(count);
  }

  // The `cap` nearest of `out`, the query first among equal distances, then the lower position.
  void keep_nearest(Index self, std::size_t cap, Scratch& scratch, std::vector<Index>& out) const
  {
    std::vector<std::pair<double, Index> >& nearest = scratch.nearest;
    nearest.clear();
    Descriptor v;
    for(std::size_t d = 0; d < D; ++d)
      v[d] = m_coordinates[d][self];
    for(Index p : out)
    {
      Descriptor w;
      for(std::size_t d = 0; d < D; ++d)
        w[d] = m_coordinates[d][p];
      nearest.emplace_back(squared_descriptor_distance(v, w), p);
    }
    const auto closer = [self](const std::pair<double, Index>& a, const std::pair<double, Index>& b)
    {
      if(a.first != b.first)
        return a.first < b.first;
      if((a.second == self) != (b.second == self))
        return a.second == self;
      return a.second < b.second;
    };
    std::nth_element(nearest.begin(), nearest.begin() + std::ptrdiff_t(cap - 1), nearest.end(), closer);
    out.resize(cap);
    for(std::size_t c = 0; c < cap; ++c)
      out[c] = nearest[c].second;
    std::sort(out.begin(), out.end());
  }

private:
  double m_theta;
  double m_squared_theta;
  std::uint64_t m_id;
  Descriptor m_low;
  double m_cell_inverse = 0.;
  double m_theta_in_cells = 0.;
  bool m_trim = false; // whether the columns are trimmed to the query's ball (not in a single cell)
  std::vector<std::uint64_t> m_keys;                // search position -> cell key, increasing
  std::array<std::vector<double>, D> m_coordinates; // search position -> descriptor, per coordinate
  std::vector<Index> m_order;                       // search position -> patch index
  std::vector<Index> m_position;                    // patch index -> search position
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_SIMILAR_PATCH_SEARCH_H
