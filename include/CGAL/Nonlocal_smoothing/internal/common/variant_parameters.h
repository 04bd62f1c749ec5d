// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_VARIANT_PARAMETERS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_VARIANT_PARAMETERS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Named_function_parameters.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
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
  {
    const char* improved = "the improved variant (Variant::IMPROVED)";
    reject_if_given<NamedParameters, NLnp::peer_window_size_t>("peer_window_size", improved);
    reject_if_given<NamedParameters, NLnp::sheet_following_t>("sheet_following", improved);
    reject_if_given<NamedParameters, NLnp::wide_fit_size_t>("wide_fit_size", improved);
    reject_if_given<NamedParameters, NLnp::move_fraction_t>("move_fraction", improved);
  }
  else
    throw std::invalid_argument("nonlocal_position_smooth_point_set: unknown variant");
}

// The values read from the named parameters that both variants share or that the improved variant
// may take from the data; an empty value is left to the default.
struct Given_parameters
{
  std::optional<unsigned int> k;           // number_of_neighbors
  unsigned int iterations = 1;             // number_of_iterations, or the variant's default
  double radius = 0.;                      // neighbor_radius, in the input's units; 0 for none
  std::optional<unsigned int> window;      // peer_window_size
  std::optional<unsigned int> wide_k;      // wide_fit_size
  std::optional<double> move_fraction;
  CGAL::Nonlocal_smoothing::Sheet_following sheet_following = CGAL::Nonlocal_smoothing::Sheet_following::FROM_DATA;
};

// The parameter of `tag` in `np` if it was given, else empty.
template <typename T, typename NamedParameters, typename Tag>
std::optional<T> given_value(const NamedParameters& np, Tag tag)
{
  if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value)
    return std::nullopt;
  else
    return T(CGAL::parameters::get_parameter(np, tag));
}

// A cloud must have more distinct points than the patch size: `minimum_k` is the given K, or the
// paper's table's for a default K (the smallest cloud accepted by default is the table's).
inline void check_enough_points(unsigned int minimum_k, std::size_t n)
{
  if(n <= minimum_k)
    throw std::invalid_argument("nonlocal_position_smooth_point_set: need more than number_of_neighbors = " +
                                std::to_string(minimum_k) + " distinct points, got " + std::to_string(n));
}

// The checks of the values read from the named parameters, before any work; `minimum_k` is the
// patch size the cloud must exceed (see check_enough_points()), `n` the number of distinct points.
inline void check_parameter_values(unsigned int k, unsigned int minimum_k, std::size_t n, std::size_t largest_n,
                                   unsigned int iterations, double radius, double theta,
                                   CGAL::Nonlocal_smoothing::Iteration_scheme scheme, unsigned int window,
                                   unsigned int wide_k = 0)
{
  using CGAL::Nonlocal_smoothing::Iteration_scheme;
  const std::string who = "nonlocal_position_smooth_point_set: ";
  if(k < 3)
    throw std::invalid_argument(who + "number_of_neighbors must be at least 3");
  check_enough_points(minimum_k, n);
  if(n > largest_n)
    throw std::invalid_argument(who + std::to_string(n) + " distinct points: more than the point indices can address (" +
                                std::to_string(largest_n) + ")");
  if(iterations == 0)
    throw std::invalid_argument(who + "number_of_iterations must be at least 1");
  if(!(radius >= 0.) || !std::isfinite(radius))
    throw std::invalid_argument(who + "neighbor_radius must be non-negative and finite");
  if(!(theta > 0.) || !std::isfinite(theta))
    throw std::invalid_argument(who + "similarity_threshold must be positive and finite");
  if(scheme != Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES && scheme != Iteration_scheme::REUSE_FIRST_SEARCH)
    throw std::invalid_argument(who + "unknown iteration_scheme");
  if(window < k)
    throw std::invalid_argument(who + "peer_window_size must be at least number_of_neighbors");
  if(wide_k != 0 && wide_k <= k)
    throw std::invalid_argument(who + "wide_fit_size must be 0 or larger than number_of_neighbors");
  if(wide_k != 0 && n <= wide_k)
    throw std::invalid_argument(who + "need more than wide_fit_size = " + std::to_string(wide_k) +
                                " distinct points, got " + std::to_string(n));
  if(wide_k != 0 && radius > 0.)
    throw std::invalid_argument(who + "wide_fit_size applies to k-nearest patches: it cannot be combined with neighbor_radius");
}

// A given move fraction (an empty one is chosen from the data) must lie in (0, 1]: the result is the
// input moved by that fraction of the smoothed displacement.
inline void check_move_fraction(const std::optional<double>& fraction)
{
  if(fraction && !(*fraction > 0. && *fraction <= 1.))
    throw std::invalid_argument("nonlocal_position_smooth_point_set: move_fraction must lie in (0, 1]");
}

// The values given, checked before any pass over the points, so that a mistake is reported at once
// whatever the size of the cloud; check_parameter_values() checks them again with the defaults and
// the number of points. Without K, the checks that compare with it wait: 3, the smallest K
// accepted, and a wide patch just above it stand in; no number of points is too many or too few.
inline void check_given_parameters(const Given_parameters& given, double theta,
                                   CGAL::Nonlocal_smoothing::Iteration_scheme scheme)
{
  check_move_fraction(given.move_fraction);
  const unsigned int known_k = given.k ? *given.k : 3u;
  const std::size_t any_n = (std::numeric_limits<std::size_t>::max)();
  const unsigned int known_wide = !given.wide_k || *given.wide_k == 0 ? 0u : (given.k ? *given.wide_k : known_k + 1);
  check_parameter_values(known_k, 0u, any_n, any_n, given.iterations, given.radius, theta, scheme,
                         given.window && given.k ? *given.window : known_k, known_wide);
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_VARIANT_PARAMETERS_H
