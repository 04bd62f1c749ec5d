// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "smooth.h"

// Kept free of the algorithm's header, which is slow to compile.

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <memory>

namespace nonlocal_smooth_tool {

CGAL::Nonlocal_smoothing::Statistics smooth(Point_set& points, const Smoothing_settings& settings,
                                            const std::function<bool(double)>& callback)
{
  if(settings.sequential)
    return smooth_sequential(points, settings, callback);
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit;
  if(settings.threads)
    limit.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, *settings.threads));
#endif
  return smooth_parallel(points, settings, callback);
}

} // namespace nonlocal_smooth_tool
