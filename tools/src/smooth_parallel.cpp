// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "smooth_impl.h"

namespace nonlocal_smooth_tool {

bool parallel_available()
{
#ifdef CGAL_LINKED_WITH_TBB
  return true;
#else
  return false;
#endif
}

CGAL::Nonlocal_smoothing::Statistics smooth_parallel(Point_set& points, const Smoothing_options& options,
                                                     const std::function<bool(double)>& callback)
{
#ifdef CGAL_LINKED_WITH_TBB
  return smooth_with<CGAL::Parallel_tag>(points, options, callback);
#else
  return smooth_sequential(points, options, callback);
#endif
}

CGAL::Nonlocal_smoothing::Statistics smooth_parallel(Point_vector& points, const Smoothing_options& options,
                                                     const std::function<bool(double)>& callback)
{
#ifdef CGAL_LINKED_WITH_TBB
  return smooth_with<CGAL::Parallel_tag>(points, options, callback);
#else
  return smooth_sequential(points, options, callback);
#endif
}

Tile_settings tile_settings_parallel(const std::vector<Eigen::Vector3d>& core, std::size_t n,
                                     const Smoothing_options& options)
{
#ifdef CGAL_LINKED_WITH_TBB
  return tile_settings_with<CGAL::Parallel_tag>(core, n, options);
#else
  return tile_settings_sequential(core, n, options);
#endif
}

} // namespace nonlocal_smooth_tool
