// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_DATA_SCALE_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_DATA_SCALE_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/height_fits.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/normal_noise_estimation.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/oriented_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The noise and the sampling of a cloud, measured on small pilot patches (the `pilot_k` nearest
// points, small enough to stay on one side of a wall a few spacings thick and to follow the
// surface's curvature):
//  - sigma: the noise along the normal, the median dof-corrected RMS residual of the patches'
//    quadric fits (`estimate_normal_noise()`);
//  - spacing: the point spacing on the surface, from the median tangential radius r of a pilot
//    patch: its pilot_k points cover the disc pi r^2, so spacing = r sqrt(pi / pilot_k). The
//    radius is measured in the tangent plane, where the noise barely moves the points.
// Both are lengths of the frame the positions are in, so their ratio does not depend on the
// cloud's position, scale or orientation.
struct Data_scale
{
  double sigma = 0.;
  double spacing = 0.;
  double noise_to_spacing() const { return spacing > 0. ? sigma / spacing : 0.; }
};

constexpr unsigned int pilot_neighbors = 8;

// `index`: the KD-tree of `positions`.
template <typename ConcurrencyTag>
Data_scale estimate_data_scale(const std::vector<Eigen::Vector3d>& positions, const Neighbor_index& index,
                               unsigned int pilot_k = pilot_neighbors, unsigned int pilot_frame_k = 24)
{
  Data_scale scale;
  const unsigned int k = (unsigned int)((std::min<std::size_t>)(pilot_k, positions.size()));
  if(k < 7)
    return scale;
  // The frames come from a wider patch (pilot_frame_k points): PCA over 8 noisy points follows the
  // noise once it is as large as the spacing, and then measures neither.
  const unsigned int wide = (unsigned int)((std::min<std::size_t>)(pilot_frame_k, positions.size()));
  Patches wider;
  No_progress always;
  compute_patches<ConcurrencyTag>(index, (std::max)(wide, k), 0., always, wider);
  const std::vector<Oriented_frame> frames = compute_pca_frames<ConcurrencyTag>(positions, wider);
  const Patches patches = leading_patches(wider, k);
  const std::vector<Height_fit> fits = compute_height_fits<ConcurrencyTag>(positions, patches, frames);
  scale.sigma = estimate_normal_noise_small_patches(fits, k);
  scale.spacing = median_radius(fits) * std::sqrt(3.14159265358979323846 / double(k));
  return scale;
}

template <typename ConcurrencyTag>
Data_scale estimate_data_scale(const std::vector<Eigen::Vector3d>& positions)
{
  const Neighbor_index index(positions);
  return estimate_data_scale<ConcurrencyTag>(positions, index);
}

// The noise and the spacing once more, on patches large enough not to saturate. From a noise of
// about the spacing on, the few nearest points of a point are chosen partly by their height (the
// points closest to it across the surface), so the pilot above reads too little noise and too
// large a spacing: a noisy plane of true ratio 1 / 1.5 / 2 / 3 reads 0.66 / 0.72 / 0.73 / 0.75.
// Here the patch grows until it is a ball of `ball_in_sigmas` noise sigmas in radius (K = pi (c rho)^2
// points, at most `k_cap`), a fixed point reached in a few rounds from 24 points; the selection by
// height then only truncates the noise at the ball's radius R, which is corrected for:
//  - a Gaussian of variance sigma^2 cut by the ball keeps the weight (R^2 - h^2) at height h, so the
//    plain quadric's RMS residual m satisfies m^2 = sigma^2 (R^2 - 3 sigma^2) / (R^2 - sigma^2);
//  - the K points of the ball cover the disc pi (R^2 - sigma^2) of the surface, so the spacing is
//    sqrt(pi (R^2 - sigma^2) / K).
// R is the median over `samples` points at a regular stride of `positions` (which the public
// function stores in Hilbert order, so that the samples spread evenly over the shape whatever the
// order of the input), m a low quantile (the lower decile,
// divided by that quantile of the RMS of Gaussian noise, about 1 + z_q / sqrt(2 (K - 6)) for
// K - 6 degrees of freedom): the balls of points near a part of the shape thinner than the ball
// (a fin, a wall) take in the shape as well as the noise, and on shapes made mostly of such parts
// the median reads twice the noise; the lower decile reads the balls that hold one sheet
// (doc/design_notes.md, "Noise above the spacing").
// The reading also says how much more than noise the median ball holds: the median of the balls'
// plain-fit residuals over the noise read on their lower decile (`median_excess`, about 1 on a
// smooth single sheet). Where most balls take in a part thinner than themselves (pulley's walls and
// rims) it is well above 1 (`Sheet_rule`).
struct Noise_ball_scale : Data_scale
{
  double median_excess = 0.;
  double ball_radius = 0.; // the median radius R of the last round's balls
};

struct Noise_ball
{
  double ball_in_sigmas = 4.;
  unsigned int k_cap = 200;
  std::size_t samples = 1500;
  unsigned int rounds = 6;
};

inline Noise_ball_scale estimate_data_scale_on_noise_balls(const std::vector<Eigen::Vector3d>& positions,
                                                           const Neighbor_index& index, const Noise_ball& ball)
{
  constexpr double pi = 3.14159265358979323846;
  const std::size_t n = positions.size();
  Noise_ball_scale scale;
  const unsigned int k_min = 24;
  if(n <= k_min)
    return scale;
  const std::size_t samples = (std::min)(ball.samples, n);
  unsigned int k = k_min;
  std::vector<Index> row;
  std::vector<double> residuals(samples), radii(samples);
  for(unsigned int round = 0; round < ball.rounds; ++round)
  {
    row.resize(k);
    for(std::size_t j = 0; j < samples; ++j)
    {
      const Index i = Index((j * n) / samples);
      const Index m = index.query(i, k, 0., row.data());
      double r2 = 0.;
      for(Index q = 0; q < m; ++q)
        r2 = (std::max)(r2, (positions[row[q]] - positions[i]).squaredNorm());
      const Oriented_frame f = pca_frame(positions, row.data(), row.data() + m);
      residuals[j] = fit_height(positions, row.data(), row.data() + m, i, f, std::sqrt(r2)).rms_residual;
      radii[j] = std::sqrt(r2);
    }
    // The lower decile, and the standard normal quantile there (a constant: Boost.Math's quantile()
    // returns NaN under -frounding-math, which CGAL requires).
    constexpr double decile = 0.1, decile_z = -1.2815515655446004;
    const std::size_t q = (std::min)(samples - 1, std::size_t(decile * double(samples)));
    std::nth_element(residuals.begin(), residuals.begin() + std::ptrdiff_t(q), residuals.end());
    // The quantile of the dof-corrected RMS of Gaussian noise, sigma sqrt(chi^2_d / d), d = k - 6,
    // is about sigma (1 + z_q / sqrt(2 d)).
    const double m = residuals[q] / (std::max)(0.5, 1. + decile_z / std::sqrt(2. * (double(k) - 6.)));
    // The median lies above the decile, which nth_element() has put in place.
    const std::size_t half = (std::max)(q, samples / 2);
    std::nth_element(residuals.begin() + std::ptrdiff_t(q), residuals.begin() + std::ptrdiff_t(half), residuals.end());
    scale.median_excess = m > 0. ? residuals[half] / m : 0.;
    const double R = median_of(radii);
    scale.ball_radius = R;
    // The smaller root of 3 s^4 - (R^2 + m^2) s^2 + m^2 R^2 = 0 (s = sigma): the one below R / sqrt(3).
    const double a = R * R + m * m;
    const double s2 = (a - std::sqrt((std::max)(0., a * a - 12. * m * m * R * R))) / 6.;
    scale.sigma = std::sqrt(s2);
    scale.spacing = std::sqrt((std::max)(0., pi * (R * R - s2) / double(k)));
    const double c_rho = ball.ball_in_sigmas * scale.noise_to_spacing();
    const double next = std::round(pi * c_rho * c_rho);
    k = (unsigned int)((std::min)(double((std::min<std::size_t>)(ball.k_cap, n)), (std::max)(double(k_min), next)));
  }
  return scale;
}

// The improved variant's patch size for a cloud of measured noise-to-spacing ratio rho:
// K = k_slope rho^2, clamped to [k_min, k_max] (the caller also keeps it below the paper's table
// for the cloud size). K points of spacing s cover a disc of radius s sqrt(K / pi), so the rule
// makes the patch radius a fixed multiple of the noise, sqrt(k_slope / pi) ~ 5.6 sigma: a fit over
// a larger patch adds bias (curvature, features, the other side of thin walls) faster than it
// removes noise. k_slope = 100 is the measured optimum on the PUNet training shapes at 10k points
// (doc/design_notes.md, "Scale from the data"): the best fixed K was about 20 / 36 / 50 at the
// noise levels where the mean reading of rho is 0.42 / 0.62 / 0.69.
struct Scale_rule
{
  double k_slope = 100.;
  unsigned int k_min = 12;
  unsigned int k_max = 120;
  unsigned int patch_size(double rho) const
  {
    const double k = k_slope * rho * rho;
    if(!(k >= double(k_min)))
      return k_min;
    return k >= double(k_max) ? k_max : (unsigned int)(std::lround(k));
  }
};

// Whether the improved variant's fits follow each point's own sheet on `positions` (distinct,
// normalised): unless the noise measured on noise balls is above `high_noise_ratio` spacings and the
// median ball holds little more than that noise (`median_excess` at most `thin_parts_excess`). There
// the two sides of any wall a fit could separate are mixed by the noise itself; the sheet weights
// then only add variance, and with the 8-point pilot's saturated reading they are about one true
// sigma wide and follow the noise (CGAL-mesh clouds at 50k points and 1% to 1.5% noise: up to
// three times the error of plain fits). 2: the CGAL-mesh clouds read 2.2 to 3.8 at 1% and 1.5%
// noise and 1.1 to 1.4 at 0.5%; of the PU-Net training shapes, 3 of 34 read more at 10k points and
// 3% noise, none at 1% and 2% or at 50k and 1% (doc/design_notes.md, "Noise above the spacing").
// The second condition keeps the sheet fits on clouds made mostly of parts thinner than a noise ball
// or sharper than it, where the plain fits over the table's K mix walls and rims that the sheet
// fits' smaller patches keep apart. Of the PU-Net training shapes at 50k points it gives them to
// pulley at 2% noise (median excess 1.087; CD / P2M x1e4 5.37 / 4.16 with plain fits, above its
// noisy input's 5.08 / 3.61, and 3.63 / 2.34 with the sheet fits), cad at 2% (1.108) and, at 3%,
// focal-octa (1.069: 7.34 / 4.43 -> 4.13 / 2.37), pulley (1.068: 5.98 / 4.62 -> 4.50 / 3.06),
// rolling_stage (1.071, even), joint (1.072: 2.60 / 1.59 -> 3.39 / 2.30) and cup (1.113:
// 3.35 / 1.99 -> 4.01 / 2.54). The highest reading left below the limit is fish's at 2% (1.060),
// which wants plain fits (1.12 / 0.56 against 1.54 / 0.87); smooth shapes read 1.00-1.04, the
// CGAL-mesh clouds 1.02-1.04 at 1% and 1.5% noise (doc/design_notes.md, "Noise above the spacing").
// The balls are capped at twice the paper's K for the cloud size.
struct Sheet_rule
{
  double high_noise_ratio = 2.;
  double thin_parts_excess = 1.065;
};

// The noise-ball reading the improved variant's choices from the data are made on, its balls capped
// at twice the paper's K for the cloud size (`table_k`).
inline Noise_ball_scale read_noise_balls(const std::vector<Eigen::Vector3d>& positions, const Neighbor_index& index,
                                         unsigned int table_k)
{
  Noise_ball ball;
  ball.k_cap = 2 * table_k;
  return estimate_data_scale_on_noise_balls(positions, index, ball);
}

inline bool sheet_fits_pay(const Noise_ball_scale& reading)
{
  const Sheet_rule rule;
  return !(reading.noise_to_spacing() > rule.high_noise_ratio) || reading.median_excess > rule.thin_parts_excess;
}

// Whether the improved variant's fits follow each point's sheet: as `choice` says, or as
// sheet_fits_pay() finds on the noise balls' `reading` when it says FROM_DATA.
inline bool sheet_fits_chosen(CGAL::Nonlocal_smoothing::Sheet_following choice, const Noise_ball_scale& reading)
{
  if(choice == CGAL::Nonlocal_smoothing::Sheet_following::FROM_DATA)
    return sheet_fits_pay(reading);
  return choice == CGAL::Nonlocal_smoothing::Sheet_following::ALWAYS;
}

// The fraction of its smoothed displacement every point of a cloud is moved by, from the noise
// balls' `reading`: 1, unless the noise is below `low_noise_ratio` spacings and the median ball holds
// an excess x (below) above `excess_limit`, where it is (excess_limit / x)^power.
//
// Why: a ball that holds more than noise takes in structure smaller than itself (the other side of
// a wall, a fin, a rim, a crease), and a patch of the improved variant is then fitted to that
// structure too; its move is the noise plus the fit's error. Wiener's rule moves a point by
// sigma^2 / (sigma^2 + b^2) of such a move, b being the fit's error; Move_damping applies it per
// point, with the noise read on the fits, but on a cloud made mostly of such parts that noise reads
// too high itself (pulley at 10k points and 1% noise: 1.85 times the true sigma, doc/design_notes.md,
// "Scale from the data") and the moves stay too long everywhere. The median ball reads the same fact
// once per cloud: its plain-fit residual is e = median_excess times the noise, so it holds
// (e^2 - 1) sigma^2 besides the noise. The error of a quadric across a crease or a bend grows with
// the ball's radius R (its mean square as R^2), and at low noise the balls are at least 24 points,
// wider than 4 sigma; the excess is therefore read as on a ball of 4 sigma,
// x = (e^2 - 1) (4 sigma / R)^2, which keeps sharp shapes sampled sparsely at low noise (sharp_sphere,
// a cube) apart from the clouds of thin walls, whose excess is there once a ball reaches across them.
// Measured on the PU-Net training split (doc/design_notes.md, "Moves shortened on clouds of thin
// parts"): at 10k points and 1% noise focal-octa reads x = 0.61 and pulley 0.28, and no other shape
// and cell of the split below 0.8 spacing of noise more than 0.10 (fish at 10k points and 1%).
// Moving them by 0.12 and 0.4 of their displacement brings both below their noisy input (the
// full moves leave them above it). From about 0.8 spacing of noise on, the clouds that read a high
// excess lose with shorter moves: pulley and focal-octa at 50k points and 1% noise (ratio 0.97 and
// 0.88, x = 0.48 and 0.29), and at 10k points and 2% and 3% noise (ratio 1.0 to 2.0) cad, fish,
// twirl, cup and joint; there the fraction stays 1.
struct Move_fraction_rule
{
  double low_noise_ratio = 0.8;
  double excess_limit = 0.15;
  double power = 1.5;
  double ball_in_sigmas = 4.;

  // x above: the median ball's mean square beyond the noise's, in sigma^2, as on a ball of
  // `ball_in_sigmas` sigma; 0 where nothing was read.
  double ball_excess(const Noise_ball_scale& reading) const
  {
    if(!(reading.ball_radius > 0.) || !(reading.median_excess > 1.))
      return 0.;
    const double scale = ball_in_sigmas * reading.sigma / reading.ball_radius;
    return (reading.median_excess * reading.median_excess - 1.) * scale * scale;
  }

  double fraction(const Noise_ball_scale& reading) const
  {
    if(!(reading.noise_to_spacing() < low_noise_ratio))
      return 1.;
    const double x = ball_excess(reading);
    return x > excess_limit ? std::pow(excess_limit / x, power) : 1.;
  }
};

// The improved variant's two choices that the noise balls make unless they are given: whether the
// fits follow the sheets and the fraction of the moves. The balls are read only where one of them is
// left to the data, and the noise they read. `given_fraction`: checked by the caller (check_move_fraction()).
struct Choices_from_data
{
  bool sheet_fits = true;
  double move_fraction = 1.;
  double median_excess = 0.; // 0 where the balls were not read
  double noise_sigma = 0.;   // the noise balls' sigma, 0 where they were not read
};

inline Choices_from_data choose_from_data(CGAL::Nonlocal_smoothing::Sheet_following sheet_following,
                                          const std::optional<double>& given_fraction,
                                          const std::vector<Eigen::Vector3d>& positions, const Neighbor_index& index,
                                          unsigned int table_k)
{
  // Read even where both choices are given: the reading is also the noise of the risk estimate.
  const Noise_ball_scale reading = read_noise_balls(positions, index, table_k);
  Choices_from_data c;
  c.sheet_fits = sheet_fits_chosen(sheet_following, reading);
  c.move_fraction = given_fraction ? *given_fraction : Move_fraction_rule().fraction(reading);
  c.median_excess = reading.median_excess;
  c.noise_sigma = reading.sigma;
  return c;
}

// The default patch size K on `positions` (distinct, normalised): for the improved variant with
// sheet-following fits the rule above on the measured noise-to-spacing ratio, never above the
// paper's table (so that the smallest cloud accepted by default stays the table's) nor above n - 1;
// for the improved variant with plain fits (noise well above the spacing, where a patch radius of
// 5.6 sigma is more than the table's patch) and for the paper's variant the paper's table by point
// count.
// `index`: the KD-tree of `positions` (read with the improved variant's sheet fits only).
// `cloud_size`: the number of points the table is read for, when `positions` is a part of the cloud
// (one tile of a run in tiles); 0 for `positions.size()`.
template <typename ConcurrencyTag>
unsigned int default_patch_size(CGAL::Nonlocal_smoothing::Variant variant, bool sheet_fits,
                                const std::vector<Eigen::Vector3d>& positions, const Neighbor_index* index,
                                std::size_t cloud_size = 0)
{
  const std::size_t n = positions.size();
  const unsigned int table_k = CGAL::Nonlocal_smoothing::default_number_of_neighbors(cloud_size != 0 ? cloud_size : n);
  if(variant != CGAL::Nonlocal_smoothing::Variant::IMPROVED || !sheet_fits || n <= table_k)
    return table_k;
  CGAL_precondition(index != nullptr);
  const Data_scale scale = estimate_data_scale<ConcurrencyTag>(positions, *index);
  return (std::min)((std::min)(Scale_rule().patch_size(scale.noise_to_spacing()), table_k),
                    (unsigned int)(n - 1));
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_DATA_SCALE_H
