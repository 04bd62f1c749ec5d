// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "smooth.h"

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

} // namespace nonlocal_smooth_tool
