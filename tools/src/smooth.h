// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_H

#include "point_set_io.h"

#include <CGAL/Nonlocal_smoothing/statistics.h>
#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>

#include <functional>

namespace nonlocal_smooth_tool {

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

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_H
