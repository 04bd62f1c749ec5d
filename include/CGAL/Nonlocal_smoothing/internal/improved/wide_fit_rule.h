// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_WIDE_FIT_RULE_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_WIDE_FIT_RULE_H

#include <CGAL/license/Point_set_processing_3.h>

#include <algorithm>
#include <cstddef>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// A second, wider scale for the patches. Where the noise is well below the spacing the data's K is
// small (K = 100 (sigma / s)^2, at least 12), so that a patch follows fine detail and stays on its
// side of a thin wall; on the flat and smooth parts of the same shape the small fit leaves most of
// the noise in (the variance of a quadric's height at the centre is about 4 sigma^2 / K). Each point
// is also fitted on its `factor` K nearest points, and that fit is used where it agrees with the
// small one: an intersection-of-confidence-intervals test, the two fitted surface points closer
// along the normal than `agreement_in_sds` standard deviations of their difference (for nested
// least-squares fits without bias, the variance of the difference is the difference of the
// variances, 4 sigma^2 (1/K - 1/K_wide)). Where the wide patch bends away from a quadric (edges,
// detail, the other side of a wall) its fit is biased and moves away from the small one, which is
// then kept. Where the noise is large against the spacing (K of `large_from` points and more, noise
// above about two thirds of the spacing) the K-point fit is noisy again, and a wide patch of
// `large_factor` K points pays too.
// Measured on the PU-Net training split at 10k and 50k points and on the CGAL-mesh clouds at 0.5%
// noise (doc/design_notes.md, "Two scales"): between the two ranges, and with larger factors, the
// wide fits cost the detailed shapes more than the smooth ones gain, hence the limits.
struct Wide_fit_rule
{
  unsigned int up_to = 16;        // patches of at most this many points get a wide fit of `factor` K
  unsigned int factor = 4;
  unsigned int large_from = 45;   // and patches of at least this many one of `large_factor` K
  unsigned int large_factor = 2;
  double agreement_in_sds = 3.;   // Gamma of the test

  // The wide patch for patches of `k` points in a cloud of `n` (at most n - 1 points): 0 (none)
  // between the two ranges or where it would not be wider.
  unsigned int wide_size(unsigned int k, std::size_t n) const
  {
    const unsigned int f = k <= up_to ? factor : (k >= large_from ? large_factor : 0u);
    if(f == 0 || n < 2)
      return 0;
    const unsigned int wide = (unsigned int)((std::min<std::size_t>)(std::size_t(f) * k, n - 1));
    return wide > k ? wide : 0;
  }
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_WIDE_FIT_RULE_H
