// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_PATCHES_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_PATCHES_H

#include <CGAL/Nonlocal_smoothing/internal/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/point_loop.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/assertions.h>
#include <CGAL/property_map.h>
#include <CGAL/Point_set_processing_3/internal/Neighbor_query.h>
#include <CGAL/for_each.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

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
};

// CGAL's KD-tree (through `Neighbor_query`, as in `jet_smooth_point_set()`) over `points`, built
// once and queried by every stage of an iteration. `points` must outlive it and stay unchanged.
class Neighbor_index
{
  typedef CGAL::Simple_cartesian<double> Kernel;
  typedef Kernel::Point_3 Point;
  typedef CGAL::Point_set_processing_3::internal::Neighbor_query<Kernel, std::vector<Point>&,
                                                                 CGAL::Identity_property_map<Point> > Query;

public:
  explicit Neighbor_index(const std::vector<Eigen::Vector3d>& points)
    : m_points(cgal_points(points)), m_query(m_points, CGAL::Identity_property_map<Point>())
  {}

  Neighbor_index(const Neighbor_index&) = delete;
  Neighbor_index& operator=(const Neighbor_index&) = delete;

  std::size_t size() const { return m_points.size(); }

  // The indices sorted along a Hilbert curve (`CGAL::hilbert_sort()`; not `spatial_sort()`, whose
  // multiscale rounds put far-apart points next to each other): a visit order for the stages.
  std::vector<Index> spatial_order() const
  {
    std::vector<Index> order(m_points.size());
    for(std::size_t i = 0; i < order.size(); ++i)
      order[i] = Index(i);
    // Keyed by Index: the sort's traits take the key type of their map for the sorted values.
    typedef boost::iterator_property_map<const Point*, boost::typed_identity_property_map<Index>, Point, const Point&> Map;
    typedef CGAL::Spatial_sort_traits_adapter_3<Kernel, Map> Traits;
    CGAL::hilbert_sort(order.begin(), order.end(), Traits(Map(m_points.data())));
    return order;
  }

  // The patch of point i in `row` (room for k entries), i first: i and its k-1 nearest neighbours
  // by increasing distance, or with `radius > 0` the points within `radius` (at most k, in no
  // particular order; at least 3 when the ball is almost empty). Returns the patch's size.
  Index query(Index i, unsigned int k, double radius, Index* row) const
  {
    Index n = 0;
    bool has_self = false;
    auto output = boost::make_function_output_iterator([&](const typename Query::input_iterator& it)
    {
      const Index j = Index(it - m_points.begin());
      // A radius query that finds too few points is completed by a k-nearest query, which reports
      // some of the same points again.
      if(n < k && (radius == 0. || std::find(row, row + n, j) == row + n))
      {
        row[n++] = j;
        has_self = has_self || (j == i);
      }
    });
    // Neighbor_query reports k+1 points for a k-nearest query (the query point comes first); a
    // radius query with fewer than 3 points falls back to the 3 nearest neighbours.
    m_query.get_iterators(m_points[i], k - 1, radius, output, 3);
    // With duplicate points the query may report a twin instead of the point itself; the patch is
    // defined around this point, so it takes the last slot.
    if(!has_self)
    {
      if(n < k)
        ++n;
      row[n - 1] = i;
    }
    std::swap(*std::find(row, row + n, i), row[0]);
    return n;
  }

  // Every point within `radius` of point i, in `out` (in no particular order): a range query,
  // which reports whole subtrees and sorts nothing.
  void ball(Index i, double radius, std::vector<Index>& out) const
  {
    out.clear();
    auto output = boost::make_function_output_iterator([&](const typename Query::input_iterator& it)
    {
      out.push_back(Index(it - m_points.begin()));
    });
    m_query.get_iterators(m_points[i], 0, radius, output, 0);
  }

private:
  static std::vector<Point> cgal_points(const std::vector<Eigen::Vector3d>& points)
  {
    std::vector<Point> p;
    p.reserve(points.size());
    for(const Eigen::Vector3d& q : points)
      p.emplace_back(q.x(), q.y(), q.z());
    return p;
  }

  std::vector<Point> m_points; // not const: Neighbor_query takes a mutable range
  const Query m_query;
};

// Patches of every point with K points each (the point and its K-1 nearest neighbours); with
// `radius > 0`, as in `jet_smooth_point_set()`, the points within `radius` (see
// `Neighbor_index::query()`). One unit of progress per point; returns false if `advance` stopped it.
template <typename ConcurrencyTag, typename Advance>
bool compute_patches(const Neighbor_index& index, unsigned int k, double radius, Advance& advance, Patches& patches)
{
  const std::size_t n = index.size();
  patches.stride = k;
  patches.indices.assign(n * k, 0);
  patches.sizes.assign(n, 0);
  patches.visit_order = index.spatial_order();
  return for_each_point<ConcurrencyTag>(n, patches.visit_order, advance, [&](Index i)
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

// Sorts every row of `patches` but its first entry (the central point) by increasing distance to the
// central point, ties by index, so that a row's leading entries are its nearest points.
template <typename ConcurrencyTag>
void sort_patches_by_distance(const std::vector<Eigen::Vector3d>& points, Patches& patches)
{
  No_progress always;
  for_each_point<ConcurrencyTag>(points.size(), always, [&](Index i)
  {
    Index* row = patches.indices.data() + std::size_t(i) * patches.stride;
    const Eigen::Vector3d& c = points[i];
    if(patches.sizes[i] > 1)
      std::sort(row + 1, row + patches.sizes[i], [&](Index a, Index b)
      {
        const double da = (points[a] - c).squaredNorm(), db = (points[b] - c).squaredNorm();
        return da < db || (da == db && a < b);
      });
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

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_PATCHES_H
