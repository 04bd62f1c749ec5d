// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_CACHE_OWNER_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_CACHE_OWNER_H

#include <atomic>
#include <cstdint>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// A new id for every search object whose per-thread block caches outlive it. A cache remembers the
// id of the search that filled it, never the search's address: a later search built at the same
// address (the next iteration's) must not read the previous one's block. Never 0, the id of an
// empty cache.
inline std::uint64_t next_cache_owner_id()
{
  static std::atomic<std::uint64_t> counter(0);
  return ++counter;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_CACHE_OWNER_H
