// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_IO_ERROR_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_IO_ERROR_H

#include <stdexcept>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {
namespace io {

// A file that cannot be read, parsed or written; the message names the file and says why (the
// tool prints it and exits with code 1, the Python module raises OSError).
struct Io_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_IO_ERROR_H
