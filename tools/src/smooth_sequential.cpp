// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "smooth_impl.h"

namespace nonlocal_smooth_tool {

CGAL::Nonlocal_smoothing::Statistics smooth_sequential(Point_set& points, const Smoothing_options& options,
                                                       const std::function<bool(double)>& callback)
{
  return smooth_with<CGAL::Sequential_tag>(points, options, callback);
}

CGAL::Nonlocal_smoothing::Statistics smooth_sequential(Point_vector& points, const Smoothing_options& options,
                                                       const std::function<bool(double)>& callback)
{
  return smooth_with<CGAL::Sequential_tag>(points, options, callback);
}

Tile_settings tile_settings_sequential(const std::vector<Eigen::Vector3d>& core, std::size_t n,
                                       const Smoothing_options& options)
{
  return tile_settings_with<CGAL::Sequential_tag>(core, n, options);
}

} // namespace nonlocal_smooth_tool
