// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_STREAMING_MEDIAN_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_STREAMING_MEDIAN_H

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The value of rank `nth` (from 0) among value(0), ..., value(n - 1), as `std::nth_element` would
// put it at position nth, without storing the values: a radix selection on their bits, 16 at a
// time, each pass counting the values that share the bits fixed so far. The noise estimates take
// medians over per-patch quantities at the iteration's peak, where a copy of the values would be
// 8 bytes per point more; four passes over the values cost a few milliseconds per million points.
// `value` must give the same double for the same i at every call, never a NaN.
template <typename Value>
double streaming_select(std::size_t n, std::size_t nth, const Value& value)
{
  CGAL_precondition(nth < n);
  // An order-preserving map of doubles to unsigned integers: the sign bit set for the positive
  // ones, every bit flipped for the negative ones (-0 comes just before +0).
  auto key = [&](std::size_t i)
  {
    const double x = value(i);
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b >> 63) != 0 ? ~b : (b | (std::uint64_t(1) << 63));
  };
  std::vector<std::size_t> counts(std::size_t(1) << 16);
  std::uint64_t prefix = 0;
  std::size_t rank = nth; // among the values sharing the prefix
  for(int shift = 48; shift >= 0; shift -= 16)
  {
    std::fill(counts.begin(), counts.end(), std::size_t(0));
    const int fixed = 48 - shift; // bits above the current 16 already fixed
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::uint64_t k = key(i);
      if(fixed == 0 || (k >> (shift + 16)) == (prefix >> (shift + 16)))
        ++counts[std::size_t((k >> shift) & 0xffff)];
    }
    std::size_t digit = 0;
    while(rank >= counts[digit])
      rank -= counts[digit++];
    prefix |= std::uint64_t(digit) << shift;
  }
  const std::uint64_t b = (prefix >> 63) != 0 ? (prefix & ~(std::uint64_t(1) << 63)) : ~prefix;
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// The median as `median_of()` takes it, value of rank n / 2; 0 for no value.
template <typename Value>
double streaming_median(std::size_t n, const Value& value)
{
  return n == 0 ? 0. : streaming_select(n, n / 2, value);
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_STREAMING_MEDIAN_H
