// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_NORMAL_NOISE_ESTIMATION_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_NORMAL_NOISE_ESTIMATION_H

#include <CGAL/Nonlocal_smoothing/internal/improved/height_ring_descriptor.h>
#include <CGAL/Nonlocal_smoothing/internal/common/streaming_median.h>

#include <algorithm>
#include <cmath>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

inline double median_of(std::vector<double> v)
{
  if(v.empty())
    return 0.;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  return v[m];
}

// Noise level along the normal: the median over patches of the quadric fit's dof-corrected RMS
// residual. Smooth patches, the majority, fit a quadric up to the noise, so the median ignores the
// patches across sharp features, whose residuals also hold the shape. On a sampled surface with
// Gaussian noise of standard deviation sigma this is within a few percent of sigma (see
// doc/design_notes.md), which lets every later scale follow the data instead of a user threshold.
// The medians of the fits are taken without a copy of the values (`streaming_median()`): they
// run at the iteration's peak.
inline double estimate_normal_noise(const std::vector<Height_fit>& fits)
{
  return streaming_median(fits.size(), [&](std::size_t i) { return fits[i].rms_residual; });
}

// The same median on small patches of `k` points, made unbiased: the dof-corrected residual of a
// quadric fit to Gaussian noise is sigma sqrt(chi^2_d / d), d = k - 6, whose median falls short of
// sigma by the factor sqrt(median(chi^2_d) / d) ~ (1 - 2 / (9 d))^(3/2) (Wilson-Hilferty): 0.92
// for d = 4, 0.99 for d = 44. Small patches are what stay on one side of a thin wall.
inline double estimate_normal_noise_small_patches(const std::vector<Height_fit>& fits, unsigned int k)
{
  const double d = double(k) - 6.;
  const double median = estimate_normal_noise(fits);
  if(!(d >= 1.))
    return median;
  return median * std::pow(1. - 2. / (9. * d), -1.5);
}

// The standard normal quantile z < 0 of the lower-tail probability 1 / n, from the tail's
// asymptotic form Phi(z) ~ phi(z) / |z|: z^2 = 2 L - ln L - ln(4 pi), L = ln n; 0.6% short of the
// exact value at n = 10^4, 1% at 10^3, 2.4% at 100 (Boost.Math's quantile() returns NaN under
// -frounding-math, which CGAL requires). 0 where n is too small for the form (below 3).
inline double normal_quantile_of_one_in(double n)
{
  const double L = std::log(n);
  if(!(L > 1.))
    return 0.;
  return -std::sqrt((std::max)(0., 2. * L - std::log(L) - std::log(4. * 3.14159265358979323846)));
}

// The noise that the median of single-sheet fits would read, taken from the lower decile of the
// fits of `k` points: patches that reach across a thin wall or a fine crease hold the shape in their
// residuals, and on shapes made mostly of such parts they lift the median (by 15% and 27% on PU-Net
// pulley and focal-octa at 10k points and 1% noise), while the lower decile still reads the patches
// that lie on one sheet. The decile is scaled by the ratio of the median to the lower decile of
// sigma sqrt(chi^2_d / d), d = k - 6 (Wilson-Hilferty, as above), so that where the fits lie on one
// sheet the result is their median (within 4% on the other PU-Net shapes, before any smoothing).
//
// The decile is read on the fits that read noise at all. A fit reads the noise along its own
// normal only, and a patch whose points share a plane whatever the noise reads nothing: a small
// patch of a scan can hold little more than one scan line, whose points lie in the plane of their
// rays, so that its PCA normal is that plane's (across the line) and its residual near zero (the
// decile read 4e-4 of the median on CGAL's fandisk scanned at 0.5% range noise, and every move was
// damped to nothing; doc/design_notes.md, "Scans"). Among n fits of pure noise of the median's
// level fewer than one is expected below the 1/n quantile of sigma sqrt(chi^2_d / d); the fits below
// it are left out, and the decile is that of the others. At n = 10,000 the floor is 0.13 of the
// median for d = 6, 0.51 for d = 24 and 0.63 for d = 44, where the decile is 0.64, 0.82 and 0.87
// of it: fits of one noise, and those of a thin wall, whose median the other side lifts, keep their
// decile. The floor assumes the fits of one noise, which the input's are: the residuals of a
// smoothed cloud spread more than chi^2_d (their decile is 0.55-0.98 of their median), its lowest
// fits fall below the floor and the reference rose on thin shapes (PU-Net pulley at 50k points and
// 1% noise: P2M +7.5%), so the floor is for the input's fits only (`with_floor`; false reads the
// decile of every fit).
inline double estimate_single_sheet_median_noise(const std::vector<Height_fit>& fits, unsigned int k,
                                                 bool with_floor = true)
{
  if(fits.empty())
    return 0.;
  const double d = double(k) - 6.;
  if(!(d >= 1.))
    return estimate_normal_noise(fits);
  // The standard normal quantile of the lower decile (a constant, as above).
  constexpr double decile = 0.1, decile_z = -1.2815515655446004;
  // sqrt(chi^2_d / d) at the standard normal quantile z: (1 - 2 / (9 d) + z sqrt(2 / (9 d)))^(3/2),
  // 0 where the approximation's base is negative (far in the tail of few degrees of freedom).
  auto rms_quantile = [d](double z)
  {
    const double a = (std::max)(0., 1. - 2. / (9. * d) + z * std::sqrt(2. / (9. * d)));
    return std::sqrt(a * a * a);
  };
  const std::size_t n = fits.size();
  auto residual = [&](std::size_t i) { return fits[i].rms_residual; };
  const double noise_floor =
    with_floor ? estimate_normal_noise(fits) * rms_quantile(normal_quantile_of_one_in(double(n))) / rms_quantile(0.)
               : 0.;
  std::size_t below = 0;
  for(const Height_fit& f : fits)
    if(f.rms_residual < noise_floor)
      ++below;
  // The values below the floor are the lowest ranks: the decile of the others is the value of
  // rank below + decile (n - below) among all.
  const std::size_t q = (std::min)(n - 1, below + std::size_t(decile * double(n - below)));
  const double lower = streaming_select(n, q, residual);
  return lower * rms_quantile(0.) / rms_quantile(decile_z);
}

// Robust spread of the centre residuals c_i - a_i (1.4826 x median absolute value, the Gaussian
// standard deviation for pure noise): the noise of one residual in the non-local mean.
inline double residual_spread(const std::vector<Height_fit>& fits)
{
  return 1.4826 * streaming_median(fits.size(), [&](std::size_t i)
  {
    return std::abs(fits[i].centre_height - fits[i].fitted_height());
  });
}

// Rescales descriptors to noise units: component k is divided by sigma / sqrt(m_k), m_k the median
// number of points behind it (the ring's count for a ring mean, half of it for a harmonic), i.e. by
// the standard deviation a ring mean of pure noise would have. Two patches of the same shape are
// then at squared distance about 2 x dimension, whatever the noise level and the density.
inline void normalize_descriptors(std::vector<Height_ring_descriptor>& descriptors,
                                  const Ring_count_histogram<Height_ring_layout::rings>& counts, double sigma)
{
  constexpr std::size_t R = Height_ring_layout::rings, H = Height_ring_layout::harmonics;
  if(!(sigma > 0.))
    return;
  for(std::size_t r = 0; r < R; ++r)
  {
    // Halving every count halves their median exactly: the harmonics' median is half the ring's.
    const double ring_median = counts.median(r);
    for(std::size_t q = 0; q <= H; ++q)
    {
      const double m = q == 0 ? ring_median : 0.5 * ring_median;
      const double scale = std::sqrt((std::max)(m, 1.)) / sigma;
      for(Height_ring_descriptor& d : descriptors)
        d[r * (1 + H) + q] *= scale;
    }
  }
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_NORMAL_NOISE_ESTIMATION_H
