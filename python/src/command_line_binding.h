// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_PYTHON_COMMAND_LINE_BINDING_H
#define CGAL_NONLOCAL_SMOOTHING_PYTHON_COMMAND_LINE_BINDING_H

#include <pybind11/pybind11.h>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {

// _run_command_line(), the tool's command line for `python3 -m cgal_nonlocal_smoothing`.
void bind_command_line(pybind11::module_& m);

} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_PYTHON_COMMAND_LINE_BINDING_H
