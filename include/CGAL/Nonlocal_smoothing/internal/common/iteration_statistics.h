// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_ITERATION_STATISTICS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_ITERATION_STATISTICS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/statistics.h>
#include <CGAL/Nonlocal_smoothing/internal/common/normalized_frame.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Fills the counts and displacements of `stats` from one iteration that moved `before` to `after`
// (normalised positions; `frame` converts their distances to the input's units, without overflow). `similar[i]` is the
// size of the similar set of point i (the paper's variant) or its effective number of peers (the
// improved one).
inline void record_iteration(const std::vector<Eigen::Vector3d>& before, const std::vector<Eigen::Vector3d>& after,
                             const std::vector<std::size_t>& similar, const Normalized_frame& frame,
                             CGAL::Nonlocal_smoothing::Iteration_statistics& stats)
{
  const std::size_t n = before.size();
  // Moves are summed in the normalised frame and converted once: a sum of input-unit lengths
  // could overflow for coordinates near the largest double.
  double sum_count = 0., sum_move = 0., max_move = 0.;
  stats.min_similar_patches = n > 0 ? similar[0] : 0;
  stats.max_similar_patches = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    sum_count += double(similar[i]);
    stats.min_similar_patches = (std::min)(stats.min_similar_patches, similar[i]);
    stats.max_similar_patches = (std::max)(stats.max_similar_patches, similar[i]);
    const double move = (after[i] - before[i]).norm();
    sum_move += move;
    max_move = (std::max)(max_move, move);
  }
  stats.mean_similar_patches = n > 0 ? sum_count / double(n) : 0.;
  stats.mean_displacement = n > 0 ? frame.to_input_length(sum_move / double(n)) : 0.;
  stats.max_displacement = frame.to_input_length(max_move);
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_ITERATION_STATISTICS_H
