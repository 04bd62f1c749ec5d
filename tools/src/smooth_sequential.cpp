// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "smooth_impl.h"

namespace nonlocal_smooth_tool {

Smoothing_settings::Variant paper_variant()
{
  return {CGAL::Nonlocal_smoothing::Descriptor::RPCA_SINGULAR_VALUES,
          CGAL::Nonlocal_smoothing::Frame_orientation::OCTANT_FLIPS,
          CGAL::Nonlocal_smoothing::Update_rule::CANONICAL_MEAN,
          CGAL::Nonlocal_smoothing::Descriptor_frame::INPUT_AXES};
}

Smoothing_settings::Variant improved_variant()
{
  return {CGAL::Nonlocal_smoothing::Descriptor::HEIGHT_RINGS,
          CGAL::Nonlocal_smoothing::Frame_orientation::MST_PROPAGATION,
          CGAL::Nonlocal_smoothing::Update_rule::NORMAL_HEIGHT,
          CGAL::Nonlocal_smoothing::Descriptor_frame::PRINCIPAL_AXES};
}

std::size_t default_number_of_neighbors(std::size_t n)
{
  return CGAL::Nonlocal_smoothing::default_number_of_neighbors(n);
}

CGAL::Nonlocal_smoothing::Statistics smooth_sequential(Point_set& points, const Smoothing_settings& settings,
                                                       const std::function<bool(double)>& callback)
{
  return smooth_with<CGAL::Sequential_tag>(points, settings, callback);
}

} // namespace nonlocal_smooth_tool
