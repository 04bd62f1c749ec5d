// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_DEFAULT_SETTINGS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_DEFAULT_SETTINGS_H

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Nonlocal_smoothing/internal/common/neighbor_index.h>
#include <CGAL/Nonlocal_smoothing/internal/common/variant_parameters.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/data_scale.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/improved_pipeline.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/normal_height_update.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/wide_fit_rule.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// What the improved variant takes from the data. Every setting that the call leaves out is chosen
// here and nowhere else (the public function and the runs in tiles both call
// choose_improved_settings()), in this order; each rule's header gives its derivation and what it
// was measured on.
// 1. The noise balls (`read_noise_balls()`, data_scale.h): around sampled points, balls of at least
//    4 noise sigmas and 24 points, capped at twice the paper's K, and the plain-fit residual of each
//    over the noise. They decide
//    a. sheet-following or plain fits (`Sheet_rule`): plain fits where the noise is above 2 point
//       spacings and the median ball's residual is at most 1.065 times the noise (it holds no
//       structure finer than itself), sheet fits otherwise;
//    b. the fraction of the moves applied (`Move_fraction_rule`): 1, except below 0.8 spacing of
//       noise on a cloud whose median ball holds much more than the noise (most balls take in the
//       other side of a wall): (0.15 / x)^1.5 for an excess x > 0.15 read as on a ball of 4 sigma;
//    c. the noise sigma of the error estimate (`estimate_risk()`).
// 2. The patch size K (`default_patch_size()`): with the sheet fits K = 100 (sigma / s)^2 from a
//    pilot fit's noise sigma and spacing s (`Scale_rule`), within [12, the paper's table]; with plain
//    fits the paper's table.
// 3. The peer window: the 5K nearest points (`default_peer_window_size()`).
// 4. The wide fits (`Wide_fit_rule`), with the sheet fits of k-nearest patches only: a second fit of
//    the 4K nearest points where K <= 16, of the 2K nearest where K >= 45, none between.
// 5. The update's weights (`Sheet_update_rule`): with the sheet fits and K <= 50, bandwidth 0.25
//    and shrinkage 0.08 K within [1, 4]; otherwise bandwidth 1 and shrinkage 4.
// 6. With plain fits, no sheet weights and no damping of the moves; with the sheet fits, moves
//    beyond 1.5 noise sigmas on a point's 16 nearest points shortened by Wiener's rule
//    (`Move_damping`), the noise read on the lower decile of the fits' residuals, in the first
//    iteration above the 1/n quantile of one noise (`estimate_single_sheet_median_noise()`).
// The settings that do not depend on the data (tilts, refit, noise core, the test of the wide
// fits) are `Improved_settings`' own.
struct Improved_choice
{
  Improved_settings settings;  // radius in the normalised frame
  Choices_from_data readings;  // the noise balls' choices and readings (1 above)
};

// The settings of a run on `positions` (distinct, normalised; `index` their KD-tree), part of a cloud
// of `cloud_size` distinct points (a tile of a run in tiles) or the whole of it; `radius`: the given
// neighbor_radius in the normalised frame.
template <typename ConcurrencyTag>
Improved_choice choose_improved_settings(const Given_parameters& given, double radius,
                                         const std::vector<Eigen::Vector3d>& positions, const Neighbor_index& index,
                                         std::size_t cloud_size)
{
  Improved_choice c;
  c.readings = choose_from_data(given.sheet_following, given.move_fraction, positions, index,
                                CGAL::Nonlocal_smoothing::default_number_of_neighbors(cloud_size));
  const bool sheet_fits = c.readings.sheet_fits;
  Improved_settings& s = c.settings;
  s.k = given.k ? *given.k
                : default_patch_size<ConcurrencyTag>(CGAL::Nonlocal_smoothing::Variant::IMPROVED, sheet_fits,
                                                     positions, &index, cloud_size);
  s.window = given.window ? *given.window : CGAL::Nonlocal_smoothing::default_peer_window_size(s.k);
  if(sheet_fits)
  {
    s.wide_k = given.wide_k ? *given.wide_k : (radius == 0. ? Wide_fit_rule().wide_size(s.k, cloud_size) : 0u);
    Sheet_update_rule().apply(s.k, s.update);
  }
  else
  {
    s.sheet.tau_in_sigmas = 0.;
    s.move_damping.threshold = 0.;
  }
  s.radius = radius;
  s.iterations = given.iterations;
  return c;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_DEFAULT_SETTINGS_H
