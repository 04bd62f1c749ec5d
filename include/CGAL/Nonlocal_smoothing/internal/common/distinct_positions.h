// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_DISTINCT_POSITIONS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_DISTINCT_POSITIONS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Scans repeat points (merged scans, quantised coordinates). Exact repeats carry no information for
// a filter that works on neighbourhoods, skew every patch they fall in, and make CGAL's KD-tree
// recurse once per copy (a stack overflow at some tens of thousands of copies). The pipelines run
// on the distinct positions; every copy gets the result of its position.
struct Distinct_positions
{
  std::vector<Eigen::Vector3d> points;     // distinct positions, in the order of first occurrence
  std::vector<Index> representative; // per input point, its position in `points`; empty if there
                                     // was no repeat (then input i is points[i])

  Index operator[](std::size_t input) const
  {
    return representative.empty() ? Index(input) : representative[input];
  }
};

// Distinct positions of `positions` (equal coordinates compare equal, so -0 and +0 are one position).
// Without repeats the positions are returned unchanged, in their order, so that the result does not
// depend on this step.
inline Distinct_positions distinct_positions(std::vector<Eigen::Vector3d> positions)
{
  const std::size_t n = positions.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  auto less = [&](std::size_t a, std::size_t b)
  {
    const Eigen::Vector3d& p = positions[a];
    const Eigen::Vector3d& q = positions[b];
    if(p.x() != q.x()) return p.x() < q.x();
    if(p.y() != q.y()) return p.y() < q.y();
    if(p.z() != q.z()) return p.z() < q.z();
    return a < b; // the first occurrence leads its group
  };
  std::sort(order.begin(), order.end(), less);

  // first[i]: the first occurrence of the position of input point i.
  std::vector<std::size_t> first(n);
  bool repeats = false;
  for(std::size_t s = 0; s < n; ++s)
  {
    if(s > 0 && positions[order[s]] == positions[order[s - 1]])
    {
      first[order[s]] = first[order[s - 1]];
      repeats = true;
    }
    else
      first[order[s]] = order[s];
  }

  Distinct_positions result;
  if(!repeats)
  {
    result.points = std::move(positions);
    return result;
  }
  result.representative.resize(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    if(first[i] == i)
    {
      // Beyond the 32-bit indices this wraps; the public function's size check rejects such a cloud
      // before the map is read.
      result.representative[i] = Index(result.points.size());
      result.points.push_back(positions[i]);
    }
    else
      result.representative[i] = result.representative[first[i]];
  }
  return result;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_DISTINCT_POSITIONS_H
