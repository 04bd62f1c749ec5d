// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_DATA_SCALE_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_DATA_SCALE_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Nonlocal_smoothing/internal/height_ring_descriptor.h>
#include <CGAL/Nonlocal_smoothing/internal/normal_noise_estimation.h>
#include <CGAL/Nonlocal_smoothing/internal/oriented_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/patches.h>

#include <algorithm>
#include <cmath>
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

template <typename ConcurrencyTag>
Data_scale estimate_data_scale(const std::vector<Eigen::Vector3d>& positions, unsigned int pilot_k = pilot_neighbors,
                               unsigned int pilot_frame_k = 24)
{
  Data_scale scale;
  const unsigned int k = (unsigned int)((std::min<std::size_t>)(pilot_k, positions.size()));
  if(k < 7)
    return scale;
  // The frames come from a wider patch (pilot_frame_k points): PCA over 8 noisy points follows the
  // noise once it is as large as the spacing, and then measures neither.
  const unsigned int wide = (unsigned int)((std::min<std::size_t>)(pilot_frame_k, positions.size()));
  const Patches wider = compute_patches<ConcurrencyTag>(positions, (std::max)(wide, k), 0.);
  const std::vector<Oriented_frame> frames = compute_pca_frames<ConcurrencyTag>(positions, wider);
  const Patches patches = leading_patches(wider, k);
  const std::vector<Height_fit> fits = compute_height_fits<ConcurrencyTag>(positions, patches, frames);
  scale.sigma = estimate_normal_noise_small_patches(fits, k);
  scale.spacing = median_radius(fits) * std::sqrt(3.14159265358979323846 / double(k));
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

// The default patch size K on `positions` (distinct, normalised): for the improved variant the
// rule above on the measured noise-to-spacing ratio, never above the paper's table (so that the
// smallest cloud accepted by default stays the table's) nor above n - 1; for the paper's variant the
// paper's table by point count.
template <typename ConcurrencyTag>
unsigned int default_patch_size(CGAL::Nonlocal_smoothing::Variant variant,
                                const std::vector<Eigen::Vector3d>& positions)
{
  const std::size_t n = positions.size();
  const unsigned int table_k = CGAL::Nonlocal_smoothing::default_number_of_neighbors(n);
  if(variant != CGAL::Nonlocal_smoothing::Variant::IMPROVED || n <= table_k)
    return table_k;
  const Data_scale scale = estimate_data_scale<ConcurrencyTag>(positions);
  return (std::min)((std::min)(Scale_rule().patch_size(scale.noise_to_spacing()), table_k),
                    (unsigned int)(n - 1));
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_DATA_SCALE_H
