// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_IMPL_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_IMPL_H

#include <nonlocal_smooth_tool/smooth.h>

#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>
#include <CGAL/Nonlocal_smoothing/support/smooth_with_options.h>

namespace nonlocal_smooth_tool {

template <typename ConcurrencyTag>
CGAL::Nonlocal_smoothing::Statistics smooth_with(Point_set& points, const Smoothing_options& options,
                                                 const std::function<bool(double)>& callback)
{
  return CGAL::Nonlocal_smoothing::support::smooth_with_options<ConcurrencyTag>(points, points.point_map(),
                                                                                options, callback);
}

template <typename ConcurrencyTag>
CGAL::Nonlocal_smoothing::Statistics smooth_with(Point_vector& points, const Smoothing_options& options,
                                                 const std::function<bool(double)>& callback)
{
  return CGAL::Nonlocal_smoothing::support::smooth_with_options<ConcurrencyTag>(
    points, CGAL::Identity_property_map<Point_3>(), options, callback);
}

template <typename ConcurrencyTag>
Tile_settings tile_settings_with(const std::vector<Eigen::Vector3d>& core, std::size_t n, const Smoothing_options& options)
{
  return CGAL::Nonlocal_smoothing::internal::measure_tile_settings<ConcurrencyTag>(
    core, n, options.neighbors.value_or(0u), options.peer_window.value_or(0u),
    options.iterations.value_or(CGAL::Nonlocal_smoothing::default_number_of_iterations(options.chosen_variant())),
    options.sheet_following.value_or(CGAL::Nonlocal_smoothing::Sheet_following::FROM_DATA),
    options.radius.value_or(0.), options.wide_fit_size, options.move_fraction);
}

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_IMPL_H
