// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_IMPL_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_IMPL_H

#include "smooth.h"

#include <CGAL/nonlocal_position_smooth_point_set.h>

namespace nonlocal_smooth_tool {

// Named parameters are compile-time, so every parameter is always passed, the library's documented
// defaults standing in for the values the user did not give; only the variant (whose default may
// change) is passed or not, which costs a second instantiation.
template <typename ConcurrencyTag>
CGAL::Nonlocal_smoothing::Statistics smooth_with(Point_set& points, const Smoothing_settings& s,
                                                 const std::function<bool(double)>& callback)
{
  namespace NLP = CGAL::Nonlocal_smoothing::parameters;
  const unsigned int k = static_cast<unsigned int>(s.neighbors ? *s.neighbors : default_number_of_neighbors(points.size()));
  const auto common =
    NLP::combine(CGAL::parameters::point_map(points.point_map())
                   .number_of_iterations(s.iterations.value_or(CGAL::Nonlocal_smoothing::default_number_of_iterations(
                     s.variant ? s.variant->update : CGAL::Nonlocal_smoothing::default_update_rule)))
                   .neighbor_radius(s.radius.value_or(0.))
                   .callback(callback),
                 NLP::number_of_neighbors(k),
                 NLP::similarity_threshold(s.threshold.value_or(CGAL::Nonlocal_smoothing::default_similarity_threshold)),
                 NLP::iteration_scheme(s.scheme.value_or(CGAL::Nonlocal_smoothing::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES)),
                 NLP::maximum_similar_patches(s.max_similar.value_or(std::size_t(0))));
  if(!s.variant)
    return CGAL::nonlocal_position_smooth_point_set<ConcurrencyTag>(points, common);
  return CGAL::nonlocal_position_smooth_point_set<ConcurrencyTag>(
    points, NLP::combine(common, NLP::descriptor(s.variant->descriptor), NLP::frame_orientation(s.variant->frame),
                         NLP::update_rule(s.variant->update), NLP::descriptor_frame(s.variant->descriptor_frame)));
}

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_SMOOTH_IMPL_H
