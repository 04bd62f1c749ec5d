// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_WIDE_FITS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_WIDE_FITS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/internal/common/block_nearest_search.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/compact_patches.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/height_fits.h>
#include <CGAL/Nonlocal_smoothing/internal/common/neighbor_index.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/oriented_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/common/point_loop.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/sheet_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/wide_fit_rule.h>

#include <Eigen/Core>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The largest distance along the normal between the two fitted surface points that the test
// accepts, for noise `sigma`, patches of `k` points and wide patches of `wide_k` (> k).
inline double wide_fit_tolerance(double sigma, unsigned int k, unsigned int wide_k, double agreement_in_sds)
{
  if(wide_k <= k)
    return 0.;
  return agreement_in_sds * 2. * sigma * std::sqrt(1. / double(k) - 1. / double(wide_k));
}

// The surface point that a fit puts under point p (frame f): p moved along f's normal to the fitted
// height.
inline Eigen::Vector3d fitted_point(const Eigen::Vector3d& p, const Oriented_frame& f, const Height_fit& fit)
{
  return p + (fit.fitted_height() - fit.centre_height) * f.normal;
}

// Whether the wide fit (frame g) agrees with the small one (frame f) at point p, along f's normal.
inline bool wide_fit_agrees(const Eigen::Vector3d& p, const Oriented_frame& f, const Height_fit& fit,
                            const Oriented_frame& g, const Height_fit& wide, double tolerance)
{
  const double gap = (fitted_point(p, g, wide) - fitted_point(p, f, fit)).dot(f.normal);
  return std::isfinite(gap) && std::abs(gap) <= tolerance;
}

// The wide fit of point i on `row` (i, then its nearest points, the `sorted_patch_prefix` nearest
// first): the PCA frame of the row, oriented like `frame`, and the sheet fit turned to its tangent
// plane `tilts` times, as `compute_sheet_fits()` does for the small patches.
inline void wide_sheet_fit(const std::vector<Eigen::Vector3d>& points, const std::vector<Index>& row,
                           const Oriented_frame& frame, double scale, const Sheet_weights& sheet, unsigned int tilts,
                           Oriented_frame& wide_frame, Height_fit& wide)
{
  const Index i = row.front();
  const Index* begin = row.data();
  const Index* end = row.data() + row.size();
  wide_frame = pca_frame(points, begin, end);
  if(wide_frame.normal.dot(frame.normal) < 0.)
    flip(wide_frame);
  wide = fit_height(points, begin, end, i, wide_frame, scale, sheet);
  for(unsigned int t = 0; t < tilts; ++t)
  {
    wide_frame = tilt_frame(wide_frame, wide);
    wide = fit_height(points, begin, end, i, wide_frame, scale, sheet);
  }
}

// For every point, the sheet fit of its `wide_k` nearest points replaces its frame and fit where
// the two agree (`wide_fit_agrees()` at `tolerance`). `index`: the KD-tree of `points`, visited in
// `visit_order`; `frames` and `fits`: the small patches' (sheet fits with their tilted frames).
// The wide rows are searched block by block and never stored. One unit of progress per point;
// returns false if `advance` stopped it. `adopted` receives the number of points that took the
// wide fit.
template <typename ConcurrencyTag, typename Advance>
bool adopt_agreeing_wide_fits(const std::vector<Eigen::Vector3d>& points, const Neighbor_index& index,
                              const std::vector<Index>& visit_order, unsigned int wide_k,
                              const Sheet_weights& sheet, unsigned int tilts, double tolerance, Advance& advance,
                              std::vector<Oriented_frame>& frames, std::vector<Height_fit>& fits,
                              std::size_t& adopted)
{
  const std::size_t n = points.size();
  const Block_nearest_search search(index, visit_order, wide_k);
  // The conditioning scale of the wide fits (it only changes rounding): the small patches' median
  // radius, read before any fit is replaced.
  const double scale = median_radius(fits);
  std::atomic<std::size_t> count(0);
  const bool done = for_each_point<ConcurrencyTag>(n, advance, [&](Index rank)
  {
    static thread_local std::vector<Index> row;
    const Index i = search.point_at(rank);
    const Block_nearest_search::Neighbors others = search.others(rank);
    patch_row_with_sorted_prefix(i, others.points, others.squared_distances, row);
    Oriented_frame wide_frame;
    Height_fit wide;
    wide_sheet_fit(points, row, frames[i], scale, sheet, tilts, wide_frame, wide);
    if(wide_fit_agrees(points[i], frames[i], fits[i], wide_frame, wide, tolerance))
    {
      frames[i] = wide_frame;
      fits[i] = wide;
      count.fetch_add(1, std::memory_order_relaxed);
    }
  });
  adopted = count.load();
  return done;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_WIDE_FITS_H
