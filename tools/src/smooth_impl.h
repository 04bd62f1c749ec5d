// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_IMPL_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_IMPL_H

#include "smooth.h"

#include <CGAL/Nonlocal_smoothing/support/smooth_with_options.h>

namespace nonlocal_smooth_tool {

template <typename ConcurrencyTag>
CGAL::Nonlocal_smoothing::Statistics smooth_with(Point_set& points, const Smoothing_options& options,
                                                 const std::function<bool(double)>& callback)
{
  return CGAL::Nonlocal_smoothing::support::smooth_with_options<ConcurrencyTag>(points, points.point_map(),
                                                                                options, callback);
}

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_IMPL_H
