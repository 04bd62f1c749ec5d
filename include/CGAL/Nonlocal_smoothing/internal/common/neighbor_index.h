// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_NEIGHBOR_INDEX_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_NEIGHBOR_INDEX_H

#include <CGAL/Nonlocal_smoothing/internal/common/hilbert_order.h>
#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <CGAL/Point_set_processing_3/internal/Neighbor_query.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// CGAL's KD-tree (through `Neighbor_query`, as in `jet_smooth_point_set()`) over `points`, built
// once and queried by every stage of an iteration. `points` must outlive it and stay unchanged.
class Neighbor_index
{
public:
  typedef CGAL::Simple_cartesian<double> Kernel;
  typedef Kernel::Point_3 Point;

private:
  typedef CGAL::Point_set_processing_3::internal::Neighbor_query<Kernel, std::vector<Point>&,
                                                                 CGAL::Identity_property_map<Point> > Query;

public:
  explicit Neighbor_index(const std::vector<Eigen::Vector3d>& points)
    : m_points(cgal_points(points)), m_query(m_points, CGAL::Identity_property_map<Point>())
  {}

  Neighbor_index(const Neighbor_index&) = delete;
  Neighbor_index& operator=(const Neighbor_index&) = delete;

  std::size_t size() const { return m_points.size(); }

  double squared_distance(Index a, Index b) const { return CGAL::squared_distance(m_points[a], m_points[b]); }

  const Point& point(Index i) const { return m_points[i]; }

  // The indices sorted along a Hilbert curve: a visit order for the stages.
  std::vector<Index> spatial_order() const
  {
    const Point* points = m_points.data();
    return hilbert_order(m_points.size(), [points](Index i) { return points[i]; });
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

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_NEIGHBOR_INDEX_H
