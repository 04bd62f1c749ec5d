// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Support code for tests, benchmarks and tools (not part of the installed package): the call of
// CGAL::nonlocal_position_smooth_point_set() with the parameters of a Smoothing_options, shared by
// the nonlocal_smooth tool and the benchmark programs.

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_SMOOTH_WITH_OPTIONS_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_SMOOTH_WITH_OPTIONS_H

#include <CGAL/Nonlocal_smoothing/support/optional_parameter.h>
#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>

#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>

#include <functional>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

// Runs the filter with the options' values, the library's defaults standing in for those not given.
// Named parameters are compile-time and the library rejects a parameter of the other variant, so
// each variant has its own calls with exactly its parameters. The improved variant's K, peer
// window and wide patch are passed only when given; the paper's variant gets its table K.
// Throws std::invalid_argument (the library's) on bad input.
template <typename ConcurrencyTag, typename PointRange, typename PointMap>
Statistics smooth_with_options(PointRange& points, PointMap point_map, const Smoothing_options& o,
                               const std::function<bool(double)>& callback = std::function<bool(double)>())
{
  namespace NLP = parameters;
  const Variant variant = o.chosen_variant();
  const auto common =
    NLP::combine(CGAL::parameters::point_map(point_map)
                   .number_of_iterations(o.iterations.value_or(default_number_of_iterations(variant)))
                   .neighbor_radius(o.radius.value_or(0.))
                   .callback(callback),
                 NLP::variant(variant));
  if(variant == Variant::IMPROVED)
  {
    // An empty move fraction is the library's choice from the data.
    const auto improved = NLP::combine(common, NLP::sheet_following(o.sheet_following.value_or(Sheet_following::FROM_DATA)),
                                       NLP::move_fraction(o.move_fraction));
    const auto run = [&](const auto& np) { return CGAL::nonlocal_position_smooth_point_set<ConcurrencyTag>(points, np); };
    return with_optional(o.neighbors, [](unsigned int v) { return NLP::number_of_neighbors(v); }, improved,
                         [&](const auto& with_k) {
      return with_optional(o.peer_window, [](unsigned int v) { return NLP::peer_window_size(v); }, with_k,
                           [&](const auto& with_window) {
        return with_optional(o.wide_fit_size, [](unsigned int v) { return NLP::wide_fit_size(v); }, with_window, run);
      });
    });
  }
  const unsigned int k =
    o.neighbors ? *o.neighbors : default_number_of_neighbors(number_of_distinct_points(points, point_map));
  return CGAL::nonlocal_position_smooth_point_set<ConcurrencyTag>(
    points, NLP::combine(common, NLP::number_of_neighbors(k),
                         NLP::similarity_threshold(o.threshold.value_or(default_similarity_threshold)),
                         NLP::iteration_scheme(o.scheme.value_or(Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES)),
                         NLP::maximum_similar_patches(o.max_similar.value_or(std::size_t(0))),
                         NLP::descriptor_frame(o.descriptor_frame.value_or(Descriptor_frame::PRINCIPAL_AXES))));
}

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_SMOOTH_WITH_OPTIONS_H
