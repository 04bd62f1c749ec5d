// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_MOVE_DAMPING_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_MOVE_DAMPING_H

#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/common/neighbor_index.h>
#include <CGAL/Nonlocal_smoothing/internal/common/point_loop.h>

#include <Eigen/Core>

#include <algorithm>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Moves that the noise cannot explain are partly the fit's own error, and are applied in part.
//
// Where the fit is right, a point's move is its noise, of mean square sigma^2. Where it is not (the
// patch reaches the other side of a thin wall, a detail is smaller than the patch), the move is the
// noise plus the fit's error b, and moving the point by the fraction d of its move leaves it at a
// mean squared distance (1 - d)^2 sigma^2 + d^2 b^2 from the surface, least for
// d = sigma^2 / (sigma^2 + b^2) = sigma^2 / E[move^2] (Wiener's rule). E[move^2] is measured as the
// mean squared move of the point's `neighbors` nearest points (itself included), and only the part
// above `threshold` sigma counts: d = min(1, (threshold sigma)^2 / mean), so that moves of the
// size of the noise, whose mean over 16 points varies by about a third, keep their full length.
// Measured on the PU-Net training split at 10k points (doc/design_notes.md, "The update's
// weights"): threshold 1.5 lowers the mean point-to-mesh distance by 2.5% at 1% noise and leaves
// 2% and 3% within 0.3%; threshold 1 gains 3.8% at 1% and loses 3.3% at 3%, where the smooth shapes
// want their full second-iteration moves.
struct Move_damping
{
  unsigned int neighbors = 16;
  double threshold = 1.5; // in noise sigmas; 0 switches the damping off

  bool active() const { return threshold > 0. && neighbors > 0; }

  // The fraction of the move applied to each point, from the squared moves of its neighbours.
  double fraction(double mean_squared_move, double sigma) const
  {
    const double allowed = threshold * threshold * sigma * sigma;
    return mean_squared_move > allowed ? allowed / mean_squared_move : 1.;
  }
};

// Shortens the moves `updated[i] - positions[i]` by `Move_damping::fraction()`, `index` being the
// KD-tree of `positions` and `sigma` the noise of the iteration's single-sheet fits
// (`estimate_single_sheet_median_noise()`). One unit of progress per point; returns false if the
// progress stopped the stage (`updated` is then unspecified). Each point's fraction depends only on
// the moves before the stage, so the result does not depend on the threads.
template <typename ConcurrencyTag, typename Advance>
bool damp_moves(const std::vector<Eigen::Vector3d>& positions, const Neighbor_index& index, double sigma,
                const Move_damping& damping, Advance& advance, std::vector<Eigen::Vector3d>& updated)
{
  const std::size_t n = positions.size();
  CGAL_precondition(updated.size() == n && index.size() == n);
  // Single precision is plenty for a ratio of mean squares (4 bytes per point).
  std::vector<float> squared_move(n);
  for(std::size_t i = 0; i < n; ++i)
    squared_move[i] = float((updated[i] - positions[i]).squaredNorm());
  const unsigned int k = (unsigned int)((std::min)(std::size_t(damping.neighbors), n));
  return for_each_point<ConcurrencyTag>(n, advance, [&](Index i)
  {
    static thread_local std::vector<Index> row;
    row.resize(k);
    const Index count = index.query(i, k, 0., row.data());
    double sum = 0.;
    for(Index j = 0; j < count; ++j)
      sum += double(squared_move[row[j]]);
    const double d = damping.fraction(sum / double(count), sigma);
    if(d < 1.)
      updated[i] = positions[i] + d * (updated[i] - positions[i]);
  });
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_MOVE_DAMPING_H
