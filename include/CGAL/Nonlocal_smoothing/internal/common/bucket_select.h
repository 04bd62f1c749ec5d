// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_BUCKET_SELECT_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_BUCKET_SELECT_H

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The value of rank `nth` (from 0) among the `size` values at `values`, all within [lo, hi]: the
// value that `std::nth_element` puts at position nth. A counting pass over equal-width buckets of
// [lo, hi] finds the bucket that holds it, and only that bucket's values are ranked. The squared
// distances of a surface's points to a point are spread about evenly in such a range (their number
// grows with the squared distance), so a bucket holds a few values and the selection costs about
// one pass, where introselect's partitions were 15% of the improved variant's time. The values are
// left as they are; `counts` and `scratch` are the caller's storage, reused between calls.
inline double bucket_select(const double* values, std::size_t size, std::size_t nth, double lo, double hi,
                            std::vector<std::uint32_t>& counts, std::vector<double>& scratch)
{
  CGAL_precondition(nth < size);
  const double* end = values + size;
  const std::size_t buckets = size / 4;
  if(buckets < 8 || !(hi > lo))
  {
    scratch.assign(values, end);
    std::nth_element(scratch.begin(), scratch.begin() + std::ptrdiff_t(nth), scratch.end());
    return scratch[nth];
  }
  const double scale = double(buckets) / (hi - lo), last = double(buckets - 1);
  // The same expression in both passes, so that a value is counted in the bucket it is taken from.
  auto bucket = [&](double x) { return std::size_t((std::min)((std::max)((x - lo) * scale, 0.), last)); };
  counts.assign(buckets, 0);
  for(const double* x = values; x != end; ++x)
    ++counts[bucket(*x)];
  std::size_t b = 0, before = 0;
  while(before + counts[b] <= nth)
    before += counts[b++];
  scratch.clear();
  for(const double* x = values; x != end; ++x)
    if(bucket(*x) == b)
      scratch.push_back(*x);
  const std::size_t rank = nth - before;
  std::nth_element(scratch.begin(), scratch.begin() + std::ptrdiff_t(rank), scratch.end());
  return scratch[rank];
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_BUCKET_SELECT_H
