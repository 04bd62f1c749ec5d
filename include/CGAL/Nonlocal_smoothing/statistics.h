// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_STATISTICS_H
#define CGAL_NONLOCAL_SMOOTHING_STATISTICS_H

#include <CGAL/Nonlocal_smoothing/parameters.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Nonlocal_smoothing {

/// \ingroup PkgNonlocalSmoothingRef
/// Wall-clock seconds spent in each stage of one iteration.
struct Stage_times
{
  double neighbors = 0;     ///< k-nearest-neighbour patches
  double descriptors = 0;   ///< RPCA and singular values (0 when a search is reused)
  double frames = 0;        ///< canonical frames and octant sub-patch PCA
  double search_index = 0;  ///< building the descriptor-space grid
  double update = 0;        ///< the update: similar-patch queries, flip choices and averaging (paper's variant);
                            ///< peer windows, weighted residual means and the damping of the moves (improved variant)
  double total() const { return neighbors + descriptors + frames + search_index + update; }
};

/// \ingroup PkgNonlocalSmoothingRef
/// What one iteration did; distances are in the units of the input.
struct Iteration_statistics
{
  double mean_similar_patches = 0;        ///< mean of \f$|T_i|\f$ (the point itself included)
  std::size_t min_similar_patches = 0;    ///< minimum of \f$|T_i|\f$
  std::size_t max_similar_patches = 0;    ///< maximum of \f$|T_i|\f$
  double mean_displacement = 0;           ///< mean distance a point moved (before the `move_fraction`, which
                                          ///< `Statistics::mean_displacement` includes)
  double max_displacement = 0;            ///< largest distance a point moved (before the `move_fraction`)
  std::size_t wide_fits_adopted = 0;      ///< points whose wide fit replaced their own (improved variant,
                                          ///< `wide_fit_size`); 0 where the wide fits did not run
  Stage_times times;
};

/// \ingroup PkgNonlocalSmoothingRef
/// Returned by `CGAL::nonlocal_position_smooth_point_set()`, to tune the threshold and follow the run.
struct Statistics
{
  Variant variant = default_variant;      ///< the variant that ran
  std::size_t number_of_points = 0;       ///< points of the input
  std::size_t number_of_distinct_points = 0; ///< distinct positions: repeated points are smoothed once and share the result
  std::size_t number_of_neighbors = 0;   ///< \f$K\f$ actually used
  std::size_t peer_window_size = 0;      ///< the improved variant's peer window actually used (0 with the paper's)
  bool sheet_following_fits = false;      ///< the improved variant's fits followed each point's own sheet (`Sheet_following`)
  std::size_t wide_fit_size = 0;          ///< the improved variant's wide patch (`wide_fit_size`), 0 for none
  double move_fraction = 1;               ///< the fraction of its smoothed displacement each point was moved by (`move_fraction`)
  double noise_sigma = 0;                 ///< the improved variant's reading of the input's noise on its noise balls: the
                                          ///< standard deviation along the surface normals, in the input's units (0 with the
                                          ///< paper's variant); it reads high on clouds made mostly of parts thinner than a ball
  double estimated_error_before = 0;      ///< the input's RMS distance from the surface, as the improved variant estimates it
                                          ///< (`noise_sigma`)
  double estimated_error_after = 0;       ///< the result's RMS distance from the surface, by Stein's unbiased risk estimate from
                                          ///< the noisy data alone (no ground truth; as good as `noise_sigma`: at noise well
                                          ///< above the point spacing it reads low); 0 with the paper's variant
  double estimated_error_full_moves = 0;  ///< the same estimate for every point moved the whole way (fraction 1)
  double median_noise_excess = 0;         ///< the improved variant's reading of the cloud: the median noise ball's residual over
                                          ///< the noise (about 1 on smooth single sheets; `sheet_following`, `move_fraction`),
                                          ///< 0 with the paper's variant; a run in tiles
                                          ///< reads it once, on the sample its settings are measured on
  double similarity_threshold = 0;        ///< \f$\theta\f$ actually used, in the normalised frame (0 with the improved variant)
  double bounding_box_diagonal = 0;       ///< length of the input's bounding-box diagonal (the unit of \f$\theta\f$)
  std::size_t iterations_done = 0;        ///< completed iterations
  bool interrupted = false;               ///< the callback asked to stop; the points were left unchanged
  std::vector<Iteration_statistics> iterations; ///< one entry per completed iteration (empty after a run in tiles)
  std::size_t number_of_tiles = 0;        ///< tiles of a run in tiles (`nonlocal_position_smooth_point_set_in_tiles()`), 0 otherwise
  std::size_t points_in_halos = 0;        ///< points read again as the halo of another tile, summed over the tiles

  /// Mean similar-patch count of the first iteration (0 if none ran).
  double mean_similar_patches() const { return iterations.empty() ? 0. : iterations.front().mean_similar_patches; }
  /// Mean displacement of all iterations together: mean distance between input and output positions.
  double mean_displacement = 0;
};

} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_STATISTICS_H
