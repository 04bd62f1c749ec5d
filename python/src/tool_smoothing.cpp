// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The smoothing of the tool's command line (nonlocal_smooth_tool/smooth.h) in the Python module,
// through the module's own instantiations (smooth_rows), so that
// `python3 -m cgal_nonlocal_smoothing` runs the tool's code without compiling the algorithm a
// second time. The points are copied into rows of doubles and back: the same doubles as the tool's,
// so the same result bitwise.

#include <nonlocal_smooth_tool/smooth.h>
#include "smooth_rows.h"

#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>

#include <vector>

namespace nonlocal_smooth_tool {
namespace {

namespace NL = CGAL::Nonlocal_smoothing;
namespace NLpy = CGAL::Nonlocal_smoothing::python;

NLpy::Request request_of(const Smoothing_options& o)
{
  NLpy::Request r;
  r.variant = o.chosen_variant();
  r.number_of_neighbors = o.neighbors;
  r.number_of_iterations = o.iterations;
  r.neighbor_radius = o.radius;
  r.peer_window_size = o.peer_window;
  r.sheet_following = o.sheet_following;
  r.wide_fit_size = o.wide_fit_size;
  r.move_fraction = o.move_fraction;
  r.similarity_threshold = o.threshold;
  if(o.scheme)
    r.iteration_scheme = int(*o.scheme);
  r.maximum_similar_patches = o.max_similar;
  r.descriptor_frame = o.descriptor_frame;
  return r;
}

NL::Statistics smooth_rows(std::vector<double>& rows, const Smoothing_options& options,
                           const std::function<bool(double)>& callback)
{
  const NLpy::Request r = request_of(options);
  const std::size_t n = rows.size() / 3;
#ifdef CGAL_LINKED_WITH_TBB
  if(!options.sequential)
  {
    const NL::support::Thread_limit limit(options.threads);
    return NLpy::smooth_rows<CGAL::Parallel_tag>(rows.data(), n, r, callback);
  }
#endif
  return NLpy::smooth_rows<CGAL::Sequential_tag>(rows.data(), n, r, callback);
}

template <typename Get, typename Put>
NL::Statistics smooth_through_rows(std::size_t n, const Get& get, const Put& put, const Smoothing_options& options,
                                   const std::function<bool(double)>& callback)
{
  std::vector<double> rows(3 * n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const Point_3 p = get(i);
    rows[3 * i] = p.x();
    rows[3 * i + 1] = p.y();
    rows[3 * i + 2] = p.z();
  }
  const NL::Statistics stats = smooth_rows(rows, options, callback);
  // An interrupted run leaves the points as they were, as the library does.
  if(!stats.interrupted)
    for(std::size_t i = 0; i < n; ++i)
      put(i, Point_3(rows[3 * i], rows[3 * i + 1], rows[3 * i + 2]));
  return stats;
}

} // namespace

NL::Statistics smooth(Point_set& points, const Smoothing_options& options, const std::function<bool(double)>& callback)
{
  std::vector<Point_set::Index> indices(points.begin(), points.end());
  return smooth_through_rows(
    indices.size(), [&](std::size_t i) { return points.point(indices[i]); },
    [&](std::size_t i, const Point_3& p) { points.point(indices[i]) = p; }, options, callback);
}

NL::Statistics smooth(Point_vector& points, const Smoothing_options& options, const std::function<bool(double)>& callback)
{
  return smooth_through_rows(
    points.size(), [&](std::size_t i) { return points[i]; }, [&](std::size_t i, const Point_3& p) { points[i] = p; },
    options, callback);
}

bool parallel_available() { return NLpy::parallel_available(); }

} // namespace nonlocal_smooth_tool
