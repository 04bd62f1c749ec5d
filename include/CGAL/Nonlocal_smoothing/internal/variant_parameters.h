// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_VARIANT_PARAMETERS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_VARIANT_PARAMETERS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Named_function_parameters.h>

#include <stdexcept>
#include <string>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

template <typename NamedParameters, typename Tag>
void reject_if_given(const char* name, const char* owner)
{
  if(!CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value)
    throw std::invalid_argument(std::string("nonlocal_position_smooth_point_set: ") + name +
                                " is a parameter of " + owner + " only");
}

// A parameter that the chosen variant does not read is a mistake (a user tuning theta for the
// improved variant would see nothing change): it is rejected, naming it.
template <typename NamedParameters>
void reject_parameters_of_other_variant(CGAL::Nonlocal_smoothing::Variant variant)
{
  using CGAL::Nonlocal_smoothing::Variant;
  namespace NLnp = CGAL::Nonlocal_smoothing::internal_np;
  if(variant == Variant::IMPROVED)
  {
    const char* paper = "the paper's variant (variant(Variant::PAPER))";
    reject_if_given<NamedParameters, NLnp::similarity_threshold_t>("similarity_threshold", paper);
    reject_if_given<NamedParameters, NLnp::iteration_scheme_t>("iteration_scheme", paper);
    reject_if_given<NamedParameters, NLnp::maximum_similar_patches_t>("maximum_similar_patches", paper);
    reject_if_given<NamedParameters, NLnp::rpca_traits_t>("rpca_traits", paper);
    reject_if_given<NamedParameters, NLnp::descriptor_frame_t>("descriptor_frame", paper);
  }
  else if(variant == Variant::PAPER)
    reject_if_given<NamedParameters, NLnp::peer_window_size_t>("peer_window_size",
                                                              "the improved variant (Variant::IMPROVED)");
  else
    throw std::invalid_argument("nonlocal_position_smooth_point_set: unknown variant");
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_VARIANT_PARAMETERS_H
