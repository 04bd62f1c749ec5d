// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_INDICES_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_INDICES_H

#include <cstdint>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// 32-bit point indices: patches store K of them per point, so halving them matters at 1M points.
typedef std::uint32_t Index;

// 0, 1, ..., n-1: CGAL::for_each<ConcurrencyTag> iterates over a range, not over a count.
inline std::vector<Index> iota_indices(std::size_t n)
{
  std::vector<Index> ids(n);
  for(std::size_t i = 0; i < n; ++i)
    ids[i] = Index(i);
  return ids;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_INDICES_H
