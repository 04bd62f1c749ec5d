// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Support code for tests, benchmarks and tools (not part of the installed package): the call of
// CGAL::nonlocal_position_smooth_point_set() with the parameters of a Smoothing_options, shared by
// the nonlocal_smooth tool and the benchmark programs.

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_SMOOTH_WITH_OPTIONS_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_SMOOTH_WITH_OPTIONS_H

#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>

#include <CGAL/nonlocal_position_smooth_point_set.h>

#include <functional>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

// Runs the filter with the options' values, the library's defaults standing in for those not given.
// Named parameters are compile-time and the library rejects a parameter of the other variant, so
// each variant has its own call with exactly its parameters, all of them passed: two instantiations
// instead of one per subset of options. The default K is the library's (from the number of distinct
// points), since the default peer window depends on it. Throws std::invalid_argument (the library's) on bad input.
template <typename ConcurrencyTag, typename PointRange, typename PointMap>
Statistics smooth_with_options(PointRange& points, PointMap point_map, const Smoothing_options& o,
                               const std::function<bool(double)>& callback = std::function<bool(double)>())
{
  namespace NLP = parameters;
  const Variant variant = o.chosen_variant();
  const unsigned int k =
    o.neighbors ? *o.neighbors : default_number_of_neighbors(number_of_distinct_points(points, point_map));
  const auto common =
    NLP::combine(CGAL::parameters::point_map(point_map)
                   .number_of_iterations(o.iterations.value_or(default_number_of_iterations(variant)))
                   .neighbor_radius(o.radius.value_or(0.))
                   .callback(callback),
                 NLP::variant(variant), NLP::number_of_neighbors(k));
  if(variant == Variant::IMPROVED)
    return CGAL::nonlocal_position_smooth_point_set<ConcurrencyTag>(
      points, NLP::combine(common, NLP::peer_window_size(o.peer_window.value_or(default_peer_window_size(k)))));
  return CGAL::nonlocal_position_smooth_point_set<ConcurrencyTag>(
    points, NLP::combine(common,
                         NLP::similarity_threshold(o.threshold.value_or(default_similarity_threshold)),
                         NLP::iteration_scheme(o.scheme.value_or(Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES)),
                         NLP::maximum_similar_patches(o.max_similar.value_or(std::size_t(0))),
                         NLP::descriptor_frame(o.descriptor_frame.value_or(Descriptor_frame::PRINCIPAL_AXES))));
}

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_SMOOTH_WITH_OPTIONS_H
