// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_RING_COUNT_HISTOGRAM_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_RING_COUNT_HISTOGRAM_H

#include <CGAL/assertions.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// How many patches have each number of points in each ring of their descriptor: all that the
// descriptors' noise normalisation needs (each ring's median count), in `max_count + 1` counters per
// ring instead of the counts of every patch (16 bytes per point, at the iteration's peak).
// `add()` may be called from several threads at once.
template <std::size_t Rings>
class Ring_count_histogram
{
public:
  explicit Ring_count_histogram(std::size_t max_count)
    : m_bins(max_count + 1), m_counters(new std::atomic<std::uint64_t>[Rings * m_bins])
  {
    for(std::size_t j = 0; j < Rings * m_bins; ++j)
      m_counters[j].store(0, std::memory_order_relaxed);
  }

  void add(const std::array<std::uint32_t, Rings>& counts)
  {
    for(std::size_t r = 0; r < Rings; ++r)
    {
      CGAL_precondition(counts[r] < m_bins);
      m_counters[r * m_bins + counts[r]].fetch_add(1, std::memory_order_relaxed);
    }
  }

  // The median count of ring r: the count of rank n / 2 among the n patches added (0 if none),
  // as `median_of()` would find in the counts themselves.
  double median(std::size_t r) const
  {
    std::uint64_t n = 0;
    for(std::size_t c = 0; c < m_bins; ++c)
      n += m_counters[r * m_bins + c].load(std::memory_order_relaxed);
    if(n == 0)
      return 0.;
    std::uint64_t below = 0;
    std::size_t c = 0;
    while(below + m_counters[r * m_bins + c].load(std::memory_order_relaxed) <= n / 2)
      below += m_counters[r * m_bins + c++].load(std::memory_order_relaxed);
    return double(c);
  }

private:
  std::size_t m_bins;
  std::unique_ptr<std::atomic<std::uint64_t>[]> m_counters;
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_RING_COUNT_HISTOGRAM_H
