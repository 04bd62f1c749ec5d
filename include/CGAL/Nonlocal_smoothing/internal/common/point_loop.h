// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_POINT_LOOP_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_POINT_LOOP_H

#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>

#include <CGAL/assertions.h>
#include <CGAL/for_each.h>

#include <boost/range/counting_range.hpp>

#include <atomic>
#include <cstddef>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The progress of a stage run on its own (tests, the pilot pass): never stops.
struct No_progress
{
  bool operator()() const { return true; }
};

// `f(i)` for every point index i of `indices` (a range of Index), through
// `CGAL::for_each<ConcurrencyTag>`, with one unit of progress per point: `advance()` (thread-safe
// with `Parallel_tag`) is called before each point, and a false ends the stage: the sequential loop
// stops there, each parallel block at its next point. Returns false if the stage was stopped.
template <typename ConcurrencyTag, typename Range, typename Advance, typename Function>
bool for_each_index(const Range& indices, Advance& advance, const Function& f)
{
  std::atomic<bool> stopped(false);
  CGAL::for_each<ConcurrencyTag>(indices, [&](Index i) -> bool
  {
    if(!advance())
    {
      stopped = true;
      return false;
    }
    f(i);
    return true;
  });
  return !stopped;
}

// The same over 0, ..., n-1, counted rather than stored (4 bytes per point saved in every stage).
template <typename ConcurrencyTag, typename Advance, typename Function>
bool for_each_point(std::size_t n, Advance& advance, const Function& f)
{
  return for_each_index<ConcurrencyTag>(boost::counting_range(Index(0), Index(n)), advance, f);
}

// The same over the indices of `order` when it is not empty (a visit order: the result must not
// depend on it, only the speed), over 0, ..., n-1 otherwise.
template <typename ConcurrencyTag, typename Advance, typename Function>
bool for_each_point(std::size_t n, const std::vector<Index>& order, Advance& advance, const Function& f)
{
  if(order.empty())
    return for_each_point<ConcurrencyTag>(n, advance, f);
  CGAL_precondition(order.size() == n);
  return for_each_index<ConcurrencyTag>(order, advance, f);
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_POINT_LOOP_H
