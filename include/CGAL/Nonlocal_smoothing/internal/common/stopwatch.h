// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_STOPWATCH_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_STOPWATCH_H

#include <chrono>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Wall time of consecutive stages, for Nonlocal_smoothing::Stage_times (wall, not CPU: the stages
// run in parallel).
class Stopwatch
{
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
public:
  // Seconds since construction or the previous lap.
  double lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - m_start).count();
    m_start = now;
    return s;
  }
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_STOPWATCH_H
