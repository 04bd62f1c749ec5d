// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// The point types the file library reads and writes (support/io/).

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_POINT_SET_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_POINT_SET_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {
namespace io {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point_3, Vector_3>;

} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_POINT_SET_H
