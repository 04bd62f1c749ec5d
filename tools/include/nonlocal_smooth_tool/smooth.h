// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_H

#include <CGAL/Nonlocal_smoothing/support/io/point_set.h>

#include <CGAL/Nonlocal_smoothing/statistics.h>
#include <CGAL/Nonlocal_smoothing/internal/common/tile_settings.h>
#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>

#include <Eigen/Core>

#include <functional>
#include <vector>

// The smoothing of the tool's command line: declared here, defined by each program that links the
// command line (nonlocal_command_line), with its own instantiations of the algorithm (the tool's
// smooth_sequential.cpp and smooth_parallel.cpp, the Python module's tool_smoothing.cpp).
namespace nonlocal_smooth_tool {

using CGAL::Nonlocal_smoothing::support::io::Point_3;
using CGAL::Nonlocal_smoothing::support::io::Point_set;
using Smoothing_options = CGAL::Nonlocal_smoothing::support::Smoothing_options;

// Runs the filter on the points of `points` with `options` (sequentially, or in parallel with at
// most `options.threads` threads); `callback` as the library's. Throws std::invalid_argument (from
// the library) on bad parameters or input.
CGAL::Nonlocal_smoothing::Statistics smooth(Point_set& points, const Smoothing_options& options,
                                            const std::function<bool(double)>& callback);

// One instantiation per translation unit, to compile them in parallel.
CGAL::Nonlocal_smoothing::Statistics smooth_sequential(Point_set& points, const Smoothing_options& options,
                                                       const std::function<bool(double)>& callback);
CGAL::Nonlocal_smoothing::Statistics smooth_parallel(Point_set& points, const Smoothing_options& options,
                                                     const std::function<bool(double)>& callback);
bool parallel_available();

// The same on a vector of points (one tile of a run in tiles).
using Point_vector = std::vector<Point_3>;
CGAL::Nonlocal_smoothing::Statistics smooth(Point_vector& points, const Smoothing_options& options,
                                            const std::function<bool(double)>& callback);
CGAL::Nonlocal_smoothing::Statistics smooth_sequential(Point_vector& points, const Smoothing_options& options,
                                                       const std::function<bool(double)>& callback);
CGAL::Nonlocal_smoothing::Statistics smooth_parallel(Point_vector& points, const Smoothing_options& options,
                                                     const std::function<bool(double)>& callback);

// The settings shared by the tiles of a run in tiles of `n` points, measured on `core` (one tile's
// core points) as CGAL::nonlocal_position_smooth_point_set_in_tiles() measures them.
using Tile_settings = CGAL::Nonlocal_smoothing::internal::Tile_settings;
Tile_settings tile_settings(const std::vector<Eigen::Vector3d>& core, std::size_t n, const Smoothing_options& options);
Tile_settings tile_settings_sequential(const std::vector<Eigen::Vector3d>& core, std::size_t n,
                                       const Smoothing_options& options);
Tile_settings tile_settings_parallel(const std::vector<Eigen::Vector3d>& core, std::size_t n,
                                     const Smoothing_options& options);

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_H
