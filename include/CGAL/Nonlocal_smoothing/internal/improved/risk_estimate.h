// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_RISK_ESTIMATE_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_RISK_ESTIMATE_H

#include <algorithm>
#include <cmath>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The error of the result, estimated from the noisy data alone by Stein's unbiased risk estimate
// (SURE).
//
// The filter moves a noisy point y (noise of variance sigma^2 along the surface normal, independent
// from point to point) by d(y); moving it by the fraction l of that move, g = y + l d, leaves it at
// the squared distance |g - x|^2 from its clean position x, whose expectation Stein's lemma writes
// with the data alone:
//   SURE = l^2 |d|^2 + sigma^2 - 2 l sigma^2 (1 - h),
// where 1 - h = -d(d.n)/d(y.n) is the divergence of the move along the normal (the fits move the
// point only along it): the fitted height a_i replaces the point's own height c_i, so d.n = a_i - c_i
// and h is the fit's leverage on its own centre (`Height_fit::leverage`). Left out, as of order
// 1 / K or below: the dependence of the frame, the peers' residuals and the second iteration's fits
// on y_i, and that of the moves' damping (`Move_damping`), whose fraction is counted as 1. l = 0
// gives sigma^2, the input's own error. The estimate is a difference of terms of the size of
// sigma^2 and is as good as the noise reading: a reading off by e (relative) moves it by about
// 2 e sigma^2, which above two spacings of noise, where the result's error is a tenth of
// sigma^2, is the whole estimate (doc/design_notes.md, "The risk estimate").
struct Risk_estimate
{
  double noise_sigma = 0.;  // sigma, in the normalised frame
  double error_before = 0.; // RMS error of the input along the normals: sigma
  double error_after = 0.;  // sqrt of the mean SURE of the moved points (0 if it reads negative)
  double error_full_moves = 0.; // the same with every fraction 1
};

// SURE of one point moved by `fraction` of a move of squared length `squared_move`.
inline double point_risk(double fraction, double squared_move, double leverage, double sigma)
{
  const double s2 = sigma * sigma;
  return fraction * fraction * squared_move + s2 - 2. * fraction * s2 * (1. - leverage);
}

// The estimate for distinct points moved by `fraction` of their moves of squared lengths
// `squared_move`, `leverage` their fits' leverages, `sigma` the noise.
inline Risk_estimate estimate_risk(const std::vector<float>& squared_move, const std::vector<float>& leverage,
                                   double sigma, double fraction)
{
  Risk_estimate risk;
  risk.noise_sigma = sigma;
  risk.error_before = sigma;
  const std::size_t n = (std::min)(squared_move.size(), leverage.size());
  if(n == 0)
    return risk;
  double after = 0., full = 0.;
  for(std::size_t i = 0; i < n; ++i)
  {
    after += point_risk(fraction, squared_move[i], leverage[i], sigma);
    full += point_risk(1., squared_move[i], leverage[i], sigma);
  }
  risk.error_after = std::sqrt((std::max)(0., after / double(n)));
  risk.error_full_moves = std::sqrt((std::max)(0., full / double(n)));
  return risk;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_RISK_ESTIMATE_H
