// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_FREED_MEMORY_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_FREED_MEMORY_H

#include <cstdlib> // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Returns the pages of freed heap memory to the system. glibc keeps a freed block resident unless
// it was mapped on its own, and it maps only blocks above a threshold that it raises (up to 32 MB)
// to the size of each mapped block freed: after the first large arrays of a call are freed, the
// KD-tree, the orientation graph and the patch rows of the next stages come from the heap, and
// their memory would stay in the process's peak after they are freed, unused by stages whose
// arrays are larger. The pipeline calls this where it frees such a structure. Elsewhere than
// glibc it does nothing.
inline void return_freed_memory()
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_FREED_MEMORY_H
