// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The Python module's call of CGAL::nonlocal_position_smooth_point_set() on a row-major (N, 3)
// buffer of float or double, free of Python so that it runs without the GIL. The instantiations
// live in smooth_sequential.cpp and smooth_parallel.cpp, which compile in parallel.

#ifndef CGAL_NONLOCAL_SMOOTHING_PYTHON_SMOOTH_ROWS_H
#define CGAL_NONLOCAL_SMOOTHING_PYTHON_SMOOTH_ROWS_H

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Nonlocal_smoothing/statistics.h>

#include <cstddef>
#include <functional>
#include <optional>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {

// What the Python caller gave; an empty value is a parameter not given, so that the library's own
// default applies (the call leaves it out, or passes the library's documented default value).
struct Request
{
  Variant variant = default_variant;
  std::optional<unsigned int> number_of_neighbors;
  std::optional<unsigned int> number_of_iterations;
  std::optional<double> neighbor_radius;
  // The improved variant's.
  std::optional<unsigned int> peer_window_size;
  std::optional<Sheet_following> sheet_following;
  std::optional<unsigned int> wide_fit_size;
  std::optional<double> move_fraction;
  // The paper's. The scheme is kept as its number so that a wrong one reaches the library's check.
  std::optional<double> similarity_threshold;
  std::optional<int> iteration_scheme;
  std::optional<std::size_t> maximum_similar_patches;
  std::optional<Descriptor_frame> descriptor_frame;
};

// Smooths the `n` rows of `rows` (x, y, z each) in place; `callback` as the library's. Throws what
// the library throws (std::invalid_argument on bad input, the points then unchanged).
template <typename ConcurrencyTag, typename Scalar>
Statistics smooth_rows(Scalar* rows, std::size_t n, const Request& request,
                       const std::function<bool(double)>& callback);

bool parallel_available();

} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_PYTHON_SMOOTH_ROWS_H
