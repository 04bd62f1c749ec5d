// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_PYTHON_TILES_H
#define CGAL_NONLOCAL_SMOOTHING_PYTHON_TILES_H

#include <pybind11/pybind11.h>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {

// _plan_tiles() and _assemble_tiles(), the driver's steps of smooth_tiled().
void bind_tiles(pybind11::module_& m);

} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_PYTHON_TILES_H
