// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_TILE_SETTINGS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_TILE_SETTINGS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/tiling.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The parameters every tile of a run in tiles uses, so that the tiles agree where they meet.
struct Tile_settings
{
  unsigned int k = 0;
  unsigned int window = 0;
  unsigned int iterations = 0;
  bool sheet_fits = true;    // the fits follow each point's sheet (measured once, like K)
  unsigned int wide_k = 0;   // the wide fits' patch size, 0 for none
  double move_fraction = 1.; // the fraction of the smoothed moves applied (measured once, like K)
  double median_noise_excess = 0.; // the noise balls' reading behind the two choices above, 0 if not read
  double window_radius = 0.; // the measured 99th percentile of the peer window's radius, input units
  double patch_radius = 0.;  // the same for the patch
  double halo = 0.;      // the halo width, in the input's units
};

// How far the result at a point can depend on other points: an iteration moves a point with its
// peer window (the `window` nearest points) and each peer's patch (its `k` nearest), so one iteration
// reaches the window's radius plus a patch's radius, and iterations chain. The radii are high
// quantiles measured on the cloud (`window_radius`, `patch_radius`), which the points' motion
// barely changes; `safety` widens the halo for the 1% of points whose neighbourhoods are wider.
// A wider halo buys little: the per-tile statistics, not the halo, dominate the difference with the
// single run (doc/design_notes.md, section 4c).
inline double tile_halo_width(double window_radius, double patch_radius, unsigned int iterations,
                              double safety = 1.)
{
  return safety * double(iterations) * (window_radius + patch_radius);
}

// The core points of the tile of `cores` with the most of them (the first of the largest), where the
// settings shared by all tiles are measured. `for_each_point(f)` calls f(p) for every point p of the
// cloud (a Tiling::Point), in the same order each time: twice, to count and to collect.
template <typename ForEachPoint>
std::vector<Eigen::Vector3d> largest_core(const ForEachPoint& for_each_point, const Tiling& cores)
{
  std::vector<std::size_t> count(cores.size(), 0);
  for_each_point([&](const Tiling::Point& p) { ++count[cores.tile_of(p)]; });
  const std::size_t largest = std::size_t(std::max_element(count.begin(), count.end()) - count.begin());
  std::vector<Eigen::Vector3d> core;
  core.reserve(count[largest]);
  for_each_point([&](const Tiling::Point& p) {
    if(cores.tile_of(p) == largest)
      core.emplace_back(p[0], p[1], p[2]);
  });
  return core;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_TILE_SETTINGS_H
