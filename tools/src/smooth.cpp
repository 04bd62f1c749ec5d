// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include <nonlocal_smooth_tool/smooth.h>

// Kept free of the algorithm's header, which is slow to compile.

namespace nonlocal_smooth_tool {

CGAL::Nonlocal_smoothing::Statistics smooth(Point_set& points, const Smoothing_options& options,
                                            const std::function<bool(double)>& callback)
{
  if(options.sequential)
    return smooth_sequential(points, options, callback);
  const CGAL::Nonlocal_smoothing::support::Thread_limit limit(options.threads);
  return smooth_parallel(points, options, callback);
}

CGAL::Nonlocal_smoothing::Statistics smooth(Point_vector& points, const Smoothing_options& options,
                                            const std::function<bool(double)>& callback)
{
  if(options.sequential)
    return smooth_sequential(points, options, callback);
  const CGAL::Nonlocal_smoothing::support::Thread_limit limit(options.threads);
  return smooth_parallel(points, options, callback);
}

Tile_settings tile_settings(const std::vector<Eigen::Vector3d>& core, std::size_t n, const Smoothing_options& options)
{
  if(options.sequential)
    return tile_settings_sequential(core, n, options);
  const CGAL::Nonlocal_smoothing::support::Thread_limit limit(options.threads);
  return tile_settings_parallel(core, n, options);
}

} // namespace nonlocal_smooth_tool
