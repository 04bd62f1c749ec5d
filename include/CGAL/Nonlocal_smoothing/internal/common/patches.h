// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_PATCHES_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_PATCHES_H

#include <CGAL/Nonlocal_smoothing/internal/common/block_nearest_search.h>
#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/common/neighbor_index.h>
#include <CGAL/Nonlocal_smoothing/internal/common/point_loop.h>
#include <CGAL/assertions.h>
#include <CGAL/for_each.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// A row of patch indices, [begin, end).
class Patch_row
{
public:
  Patch_row(const Index* begin, const Index* end) : m_begin(begin), m_end(end) {}
  const Index* begin() const { return m_begin; }
  const Index* end() const { return m_end; }
  std::size_t size() const { return std::size_t(m_end - m_begin); }

private:
  const Index* m_begin;
  const Index* m_end;
};

// The local patch of every point: the indices of its K nearest neighbours, the point itself first
// (the paper's M includes the central point). Rows have a fixed stride K; with a neighbourhood
// radius a row may be shorter, so each row keeps its own size.
struct Patches
{
  std::size_t stride = 0;
  std::vector<Index> indices;   // size() * stride
  std::vector<Index> sizes;     // one per point
  // The order in which the stages visit the points (empty: by index). Points that follow each
  // other in a spatial sort share most of their neighbours, so their patches, frames and fits are
  // read from cache instead of memory; no result depends on it.
  std::vector<Index> visit_order;

  std::size_t size() const { return sizes.size(); }
  const Index* begin(std::size_t i) const { return indices.data() + i * stride; }
  const Index* end(std::size_t i) const { return begin(i) + sizes[i]; }
  // Row i; the stages read rows through this, with a buffer that `Compact_patches` decodes into.
  Patch_row row(std::size_t i, std::vector<Index>& /* buffer */) const { return Patch_row(begin(i), end(i)); }
  // The first m members of row i (all of them if it has fewer).
  Patch_row leading(std::size_t i, std::size_t m, std::vector<Index>& /* buffer */) const
  {
    return Patch_row(begin(i), begin(i) + (std::min)(m, std::size_t(sizes[i])));
  }
};

// Rows of stride k for every point of `index`, all empty, and the spatial visit order: what the
// searches below fill.
inline void prepare_patches(const Neighbor_index& index, unsigned int k, Patches& patches)
{
  const std::size_t n = index.size();
  patches.stride = k;
  patches.indices.assign(n * k, 0);
  patches.sizes.assign(n, 0);
  patches.visit_order = index.spatial_order();
}

// Patches of every point with K points each (the point and its K-1 nearest neighbours); with
// `radius > 0`, as in `jet_smooth_point_set()`, the points within `radius` (see
// `Neighbor_index::query()`). One unit of progress per point; returns false if `advance` stopped it.
template <typename ConcurrencyTag, typename Advance>
bool compute_patches(const Neighbor_index& index, unsigned int k, double radius, Advance& advance, Patches& patches)
{
  prepare_patches(index, k, patches);
  return for_each_point<ConcurrencyTag>(index.size(), patches.visit_order, advance, [&](Index i)
  {
    patches.sizes[i] = index.query(i, k, radius, patches.indices.data() + std::size_t(i) * k);
  });
}

template <typename ConcurrencyTag>
Patches compute_patches(const std::vector<Eigen::Vector3d>& points, unsigned int k, double radius)
{
  const Neighbor_index index(points);
  Patches patches;
  No_progress always;
  compute_patches<ConcurrencyTag>(index, k, radius, always, patches);
  return patches;
}

// The k-nearest patches of every point (radius 0) for a reader that takes each patch as a set:
// the point first, then its k - 1 nearest others in the order `Block_nearest_search` finds them, not
// by distance (the paper's variant: its descriptors, frames and octants do not depend on the order
// of a patch but for rounding). The same members as compute_patches() but for ties at the k-th
// distance, found per block of the spatial order instead of by a KD-tree query and a sort per
// point (0.21-0.23 s against 0.35-0.39 s for K = 100 at 50k points, two threads).
template <typename ConcurrencyTag>
Patches compute_unordered_nearest_patches(const std::vector<Eigen::Vector3d>& points, unsigned int k)
{
  const Neighbor_index index(points);
  Patches patches;
  prepare_patches(index, k, patches);
  const Block_nearest_search search(index, patches.visit_order, k);
  No_progress always;
  for_each_point<ConcurrencyTag>(points.size(), always, [&](Index rank)
  {
    const Index i = search.point_at(rank);
    const Block_nearest_search::Neighbors others = search.others(rank);
    Index* row = patches.indices.data() + std::size_t(i) * k;
    row[0] = i;
    std::copy(others.points.begin(), others.points.end(), row + 1);
    patches.sizes[i] = Index(1 + others.points.size());
  });
  return patches;
}

// The first `k` points of every row of `wider`, a result of compute_patches() with radius 0 and a
// stride of at least k: the KD-tree reports neighbours by increasing distance, so these are the
// k-nearest patches, without a second query.
inline Patches leading_patches(const Patches& wider, unsigned int k)
{
  CGAL_precondition(k <= wider.stride);
  Patches patches;
  patches.stride = k;
  patches.indices.resize(wider.size() * k);
  patches.sizes.resize(wider.size());
  for(std::size_t i = 0; i < wider.size(); ++i)
  {
    const Index n = (std::min)(Index(k), wider.sizes[i]);
    std::copy(wider.begin(i), wider.begin(i) + n, patches.indices.begin() + i * k);
    patches.sizes[i] = n;
  }
  return patches;
}

// Sorts the entries of `row` (of `size` entries, the central point `centre` first) but the first by
// increasing distance to the central point, ties by index, so that its leading entries are its
// nearest points.
inline void sort_row_by_distance(const std::vector<Eigen::Vector3d>& points, Index centre, Index* row, Index size)
{
  const Eigen::Vector3d& c = points[centre];
  if(size > 1)
    std::sort(row + 1, row + size, [&](Index a, Index b)
    {
      const double da = (points[a] - c).squaredNorm(), db = (points[b] - c).squaredNorm();
      return da < db || (da == db && a < b);
    });
}

// Every row of `patches` sorted by `sort_row_by_distance()`.
template <typename ConcurrencyTag>
void sort_patches_by_distance(const std::vector<Eigen::Vector3d>& points, Patches& patches)
{
  No_progress always;
  for_each_point<ConcurrencyTag>(points.size(), always, [&](Index i)
  {
    sort_row_by_distance(points, i, patches.indices.data() + std::size_t(i) * patches.stride, patches.sizes[i]);
  });
}

// Mean and centred coordinates (one column per point, the central point first) of patch `i`.
inline Eigen::Vector3d centred_patch(const std::vector<Eigen::Vector3d>& points, const Patches& patches,
                                     std::size_t i, Eigen::Matrix<double, 3, Eigen::Dynamic>& centred)
{
  const Index n = patches.sizes[i];
  centred.resize(3, n);
  const Index* row = patches.begin(i);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(Index c = 0; c < n; ++c)
    mean += points[row[c]];
  mean /= double(n);
  for(Index c = 0; c < n; ++c)
    centred.col(c) = points[row[c]] - mean;
  return mean;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_PATCHES_H
