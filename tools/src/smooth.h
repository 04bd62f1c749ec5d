// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_H

#include "point_set_io.h"

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Nonlocal_smoothing/statistics.h>

#include <cstddef>
#include <functional>
#include <optional>

namespace nonlocal_smooth_tool {

// What to pass to CGAL::nonlocal_position_smooth_point_set(); empty values take the library's defaults.
struct Smoothing_settings
{
  std::optional<std::size_t> neighbors;
  std::optional<double> threshold;
  std::optional<double> radius;
  std::optional<unsigned int> iterations;
  std::optional<CGAL::Nonlocal_smoothing::Iteration_scheme> scheme;
  std::optional<std::size_t> max_similar;

  // Empty: the library's default variant. Set: these three choices, all passed.
  struct Variant
  {
    CGAL::Nonlocal_smoothing::Descriptor descriptor;
    CGAL::Nonlocal_smoothing::Frame_orientation frame;
    CGAL::Nonlocal_smoothing::Update_rule update;
    CGAL::Nonlocal_smoothing::Descriptor_frame descriptor_frame;
  };
  std::optional<Variant> variant;

  bool sequential = false;
  std::optional<unsigned int> threads;
};

// The paper's descriptor, frame orientation and update rule.
Smoothing_settings::Variant paper_variant();
// The sign-aware alternative: height rings, MST-oriented frames, normal-height update.
Smoothing_settings::Variant improved_variant();

// The value of K the library uses for `n` points when none is given.
std::size_t default_number_of_neighbors(std::size_t n);

// Runs the filter on the points of `points`; `callback` as the library's. Throws std::invalid_argument
// (from the library) on bad parameters or input.
CGAL::Nonlocal_smoothing::Statistics smooth(Point_set& points, const Smoothing_settings& settings,
                                            const std::function<bool(double)>& callback);

// One instantiation per translation unit, to compile them in parallel.
CGAL::Nonlocal_smoothing::Statistics smooth_sequential(Point_set& points, const Smoothing_settings& settings,
                                                       const std::function<bool(double)>& callback);
CGAL::Nonlocal_smoothing::Statistics smooth_parallel(Point_set& points, const Smoothing_settings& settings,
                                                     const std::function<bool(double)>& callback);
bool parallel_available();

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_H
