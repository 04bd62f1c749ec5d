// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_HILBERT_ORDER_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_HILBERT_ORDER_H

#include <CGAL/Nonlocal_smoothing/internal/common/distinct_positions.h>
#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>

#include <boost/property_map/function_property_map.hpp>

#include <Eigen/Core>

#include <limits>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The indices 0..n-1 sorted along a Hilbert curve through `point(i)` (`CGAL::hilbert_sort()`; not
// `spatial_sort()`, whose multiscale rounds put far-apart points next to each other). `point`
// returns a `Simple_cartesian<double>::Point_3`.
template <typename PointOf>
std::vector<Index> hilbert_order(std::size_t n, const PointOf& point)
{
  typedef CGAL::Simple_cartesian<double> Kernel;
  std::vector<Index> order = iota_indices(n);
  // Keyed by Index: the sort's traits take the key type of their map for the sorted values.
  typedef boost::function_property_map<PointOf, Index, Kernel::Point_3> Map;
  typedef CGAL::Spatial_sort_traits_adapter_3<Kernel, Map> Traits;
  CGAL::hilbert_sort(order.begin(), order.end(), Traits(Map(point)));
  return order;
}

// Stores the distinct positions in Hilbert order, `representative` following them. The improved
// variant visits the points in that order; stored in it too, a point's patch and peers lie close
// in memory, which makes its update about 30% faster at 1M points (where the arrays are far larger
// than the caches) than on a cloud in sampling order. The results are those of the points in any
// order, up to the rounding of sums taken in another order. Clouds beyond the 32-bit indices are
// left as they are, for the size check to reject.
inline void sort_along_hilbert_curve(Distinct_positions& distinct)
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  std::vector<Eigen::Vector3d>& points = distinct.points;
  const std::size_t n = points.size();
  if(n > std::size_t((std::numeric_limits<Index>::max)()))
    return;
  const std::vector<Index> order = hilbert_order(n, [&points](Index i)
  {
    return Point(points[i].x(), points[i].y(), points[i].z());
  });
  std::vector<Index> rank(n);
  for(std::size_t r = 0; r < n; ++r)
    rank[order[r]] = Index(r);
  std::vector<Eigen::Vector3d> sorted(n);
  for(std::size_t r = 0; r < n; ++r)
    sorted[r] = points[order[r]];
  points.swap(sorted);
  if(distinct.representative.empty())
    distinct.representative = rank;
  else
    for(Index& r : distinct.representative)
      r = rank[r];
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_HILBERT_ORDER_H
