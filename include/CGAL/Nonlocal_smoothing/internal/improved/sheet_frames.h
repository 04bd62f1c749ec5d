// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_SHEET_FRAMES_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_SHEET_FRAMES_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/internal/improved/height_fits.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/normal_noise_estimation.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/oriented_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>

#include <CGAL/for_each.h>

#include <Eigen/Core>

#include <cmath>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The frame of a patch turned to the tangent plane of its fitted quadric at the central point.
// A patch that holds points of both sides of a thin wall has a PCA plane tilted towards the other
// side (its points lie off to one side of the centre); the sheet-weighted fit follows the
// centre's own side, and its slope (b, c) at the centre says by how much the plane is tilted:
// the surface normal is n - b t1 - c t2 (slopes in the unscaled tangent coordinates). The normal
// keeps its orientation; the mean, hence the heights' origin, is unchanged.
inline Oriented_frame tilt_frame(const Oriented_frame& f, const Height_fit& fit)
{
  const double b = fit.coefficients[1] * fit.inverse_scale, c = fit.coefficients[2] * fit.inverse_scale;
  Oriented_frame g = f;
  const Eigen::Vector3d n = f.normal - b * f.tangent1 - c * f.tangent2();
  const double len = n.norm();
  if(!(len > 0.) || !std::isfinite(len))
    return g;
  g.normal = n / len;
  const Eigen::Vector3d t = f.tangent1 - f.tangent1.dot(g.normal) * g.normal;
  if(!(t.norm() > 0.))
    return f;
  g.tangent1 = t.normalized();
  return g;
}

// Sheet-following fits of every patch (`Sheet_weights`), with the frames turned to each fit's
// tangent plane and fitted again, `tilts` times. `sheet.sigma` is the noise that sets the weights.
// One unit of progress per point and fit (1 + tilts); false if `advance` stopped it.
template <typename ConcurrencyTag, typename PatchRows, typename Advance>
bool compute_sheet_fits(const std::vector<Eigen::Vector3d>& points, const PatchRows& patches,
                        std::vector<Oriented_frame>& frames, const Sheet_weights& sheet, unsigned int tilts,
                        Advance& advance, std::vector<Height_fit>& fits)
{
  if(!compute_height_fits<ConcurrencyTag>(points, patches, frames, sheet, advance, fits))
    return false;
  No_progress always;
  for(unsigned int t = 0; t < tilts; ++t)
  {
    for_each_point<ConcurrencyTag>(points.size(), always, [&](Index i) { frames[i] = tilt_frame(frames[i], fits[i]); });
    if(!compute_height_fits<ConcurrencyTag>(points, patches, frames, sheet, advance, fits))
      return false;
  }
  return true;
}

template <typename ConcurrencyTag, typename PatchRows>
std::vector<Height_fit> compute_sheet_fits(const std::vector<Eigen::Vector3d>& points, const PatchRows& patches,
                                           std::vector<Oriented_frame>& frames, const Sheet_weights& sheet,
                                           unsigned int tilts)
{
  std::vector<Height_fit> fits;
  No_progress always;
  compute_sheet_fits<ConcurrencyTag>(points, patches, frames, sheet, tilts, always, fits);
  return fits;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_SHEET_FRAMES_H
