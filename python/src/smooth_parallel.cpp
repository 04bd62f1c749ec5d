// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "smooth_rows_impl.h"

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {

bool parallel_available()
{
#ifdef CGAL_LINKED_WITH_TBB
  return true;
#else
  return false;
#endif
}

// Without TBB, Parallel_tag does not compile; the module then runs sequentially only.
#ifdef CGAL_LINKED_WITH_TBB
CGAL_NONLOCAL_SMOOTHING_PYTHON_INSTANTIATE(CGAL::Parallel_tag)
#endif

} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL
