// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "smooth_rows_impl.h"

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {

CGAL_NONLOCAL_SMOOTHING_PYTHON_INSTANTIATE(CGAL::Sequential_tag)

} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL
