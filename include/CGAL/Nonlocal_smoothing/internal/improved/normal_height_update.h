// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_NORMAL_HEIGHT_UPDATE_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_NORMAL_HEIGHT_UPDATE_H

#include <CGAL/Nonlocal_smoothing/internal/improved/height_ring_descriptor.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/oriented_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Which patches feed the non-local mean of residuals (the ablation of doc/design_notes.md).
enum class Normal_height_peers
{
  SIMILAR,   // the search window minus the own patch, Gaussian weights on descriptor distance
  NEAREST,   // the own patch (K nearest), uniform weights: a purely local second pass
  WINDOW,    // the search window minus the own patch, uniform weights (similarity switched off)
  ALL        // every point, uniform weights
};

struct Normal_height_parameters
{
  // Gaussian weight exp(-d^2 / (2 bandwidth 2 D)) on the squared distance d^2 of noise-normalised
  // descriptors (same shape: d^2 about 2 D).
  double bandwidth = 1.;
  // Wiener-like shrinkage m -> m^3 / (m^2 + shrinkage var(m)): a correction that does not stand out
  // from the noise of the weighted mean is mostly dropped, so flat and smooth regions stay at the
  // local fit and only consistent fit biases (edges, corners, high curvature) are corrected.
  double shrinkage = 4.;
  double residual_spread = 0.;  // from `residual_spread()`
  double damping = 1.;          // fraction of the move applied
  Normal_height_peers peers = Normal_height_peers::SIMILAR;
  double global_mean_residual = 0.; // for Normal_height_peers::ALL
  // Peers off the centre's sheet (the other side of a thin wall) are weighted down by
  // exp(-r^2 / (2 sheet_tau^2)), r the peer's height over the centre's fitted quadric; 0: off.
  double sheet_tau = 0.;
};

// The update's weights where the fits follow each point's own sheet (noise below about two point
// spacings, `Sheet_rule`), for patches of `k` points. K follows the noise-to-spacing ratio there
// (K = 100 rho^2, `Scale_rule`), and patches of at most `narrow_up_to` = 50 points, where the noise
// is below about 0.7 spacing, get descriptor weights four times narrower than with plain fits
// (bandwidth 0.25) and a shrinkage that grows with the patch, 0.08 K but at least 1 (within
// [1, 4]: at K = 50 it reaches the plain fits' 4, where the rule stops): the peers are chosen more
// selectively and their mean correction is kept more fully. Larger patches keep the plain fits'
// weights (bandwidth 1, shrinkage 4). Measured on the PU-Net training split
// (doc/design_notes.md, "The update's weights"): at 10k points mean P2M -2.6% at 1% noise, -1.3%
// at 2%, unchanged at 3%; at 50k points the narrow weights cost the clouds with K of 53-54 at 2%
// up to 13% in P2M, hence the limit. With plain fits (noise above two spacings, the CGAL-mesh
// clouds at 1% and 1.5%) the narrow weights cost up to 26% in CD.
struct Sheet_update_rule
{
  unsigned int narrow_up_to = 50;
  double bandwidth = 0.25;
  double shrinkage_per_neighbor = 0.08;
  double min_shrinkage = 1.;

  // Leaves `param` as it is for larger patches.
  void apply(unsigned int k, Normal_height_parameters& param) const
  {
    if(k > narrow_up_to)
      return;
    param.bandwidth = bandwidth;
    param.shrinkage = (std::max)(min_shrinkage, shrinkage_per_neighbor * double(k));
  }
};

struct Normal_height_result
{
  Eigen::Vector3d position;
  double effective_peers = 0.; // Kish effective sample size (sum w)^2 / sum w^2
};

inline double squared_distance(const Height_ring_descriptor& a, const Height_ring_descriptor& b)
{
  double s = 0.;
  for(std::size_t k = 0; k < a.size(); ++k)
    s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

// The update of point i along its oriented normal n_i. The local quadric puts the surface at height
// a_i over i's plane; the fit is biased where the surface is not a quadric at the patch scale (sharp
// edges, corners, fine detail). The bias is estimated as the weighted mean of the observed centre
// residuals r_j = c_j - a_j of the peer patches, whose own noise averages out, and added back:
//   t_i = a_i + shrink(sum_j w_ij r_j / sum_j w_ij),   p_i <- p_i + damping (t_i - c_i) n_i.
// Peers exclude i's own patch: their points' noise is in a_i already and would be added back.
// The update is invariant under a flip of n_i (a, c and r change sign together); the orientation
// only matters to the descriptors, hence to the weights.
// `window` and `patch` are rows of the search-window and patch neighbourhoods of i. The improved
// pipeline passes the peers themselves as the window (`Nearest_windows` has left the own patch out)
// and an empty patch.
inline Normal_height_result
normal_height_update(Index i, const std::vector<Eigen::Vector3d>& points,
                     const Index* window_begin, const Index* window_end,
                     const Index* patch_begin, const Index* patch_end,
                     const std::vector<Oriented_frame>& frames, const std::vector<Height_fit>& fits,
                     const std::vector<Height_ring_descriptor>& descriptors,
                     const Normal_height_parameters& param,
                     std::vector<Index>& scratch)
{
  const Height_fit& fi = fits[i];
  double sw = 0., sw2 = 0., swr = 0.;
  if(param.peers == Normal_height_peers::NEAREST)
  {
    for(const Index* it = patch_begin; it != patch_end; ++it)
    {
      sw += 1.; sw2 += 1.;
      swr += fits[*it].centre_height - fits[*it].fitted_height();
    }
  }
  else if(param.peers == Normal_height_peers::ALL)
  {
    sw = sw2 = 1.;
    swr = param.global_mean_residual;
  }
  else
  {
    // The own patch is left out: skipped as a whole where it is the window's prefix (an empty
    // patch, as the pipeline passes, is one), otherwise each window point is looked up in the
    // sorted patch.
    const std::size_t patch_size = std::size_t(patch_end - patch_begin);
    const bool prefix = std::size_t(window_end - window_begin) >= patch_size &&
                        std::equal(patch_begin, patch_end, window_begin);
    if(prefix)
    {
      window_begin += patch_size;
      scratch.clear();
    }
    else
    {
      scratch.assign(patch_begin, patch_end);
      std::sort(scratch.begin(), scratch.end());
    }
    const double inv = 1. / (2. * param.bandwidth * 2. * double(Height_ring_layout::dimension));
    const double inv_sheet = param.sheet_tau > 0. ? 1. / (2. * param.sheet_tau * param.sheet_tau) : 0.;
    const Eigen::Vector3d tangent2 = frames[i].tangent2();
    for(const Index* it = window_begin; it != window_end; ++it)
    {
      if(!prefix && std::binary_search(scratch.begin(), scratch.end(), *it))
        continue;
      // The descriptor and sheet weights multiply: one exp of the sum of their exponents.
      double exponent = param.peers == Normal_height_peers::SIMILAR
                          ? squared_distance(descriptors[i], descriptors[*it]) * inv
                          : 0.;
      if(param.sheet_tau > 0.)
      {
        const Eigen::Vector3d& q = points[*it];
        const double r = (q - frames[i].mean).dot(frames[i].normal) - fitted_height_at(fi, points[i], frames[i], tangent2, q);
        exponent += r * r * inv_sheet;
      }
      const double w = std::exp(-exponent);
      sw += w; sw2 += w * w;
      swr += w * (fits[*it].centre_height - fits[*it].fitted_height());
    }
  }
  double correction = 0.;
  Normal_height_result result;
  // Weights whose squares underflow (every peer extremely unlike the point) give no usable
  // spread: no correction, no effective peer (rather than 0 / 0).
  if(sw > 0. && sw2 > 0. && sw * sw > 0.)
  {
    const double m = swr / sw;
    const double var = param.residual_spread * param.residual_spread * sw2 / (sw * sw);
    const double den = m * m + param.shrinkage * var;
    correction = den > 0. ? m * m * m / den : 0.;
    result.effective_peers = sw * sw / sw2;
  }
  const double target = fi.fitted_height() + correction;
  result.position = points[i] + param.damping * (target - fi.centre_height) * frames[i].normal;
  return result;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_NORMAL_HEIGHT_UPDATE_H
