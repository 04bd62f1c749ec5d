// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_CANONICAL_MEAN_UPDATE_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_CANONICAL_MEAN_UPDATE_H

#include <CGAL/Nonlocal_smoothing/internal/paper/canonical_alignment.h>
#include <CGAL/Nonlocal_smoothing/internal/paper/flip_screening_avx2.h>

#include <cstddef>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The sum of the flipped central points of the similar patches, sum_j S_{f_j} F_j (p_j - mean_j)
// below, with the SSE (or portable) screening of the flip test, and with the AVX2 one where the
// processor has it: the same flips, hence the same sum to the last bit.
inline Eigen::Vector3d flipped_centre_sum(const Canonical_patch& query, const std::vector<Index>& similar,
                                          const std::vector<Canonical_patch>& canonical)
{
  const Screening_query screening(query);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for(Index j : similar)
    sum += apply_flip(best_flip(screening, canonical[j]), canonical[j].centre);
  return sum;
}

#ifdef CGAL_NONLOCAL_SMOOTHING_AVX2
__attribute__((target("avx2"))) inline Eigen::Vector3d
flipped_centre_sum_avx2(const Canonical_patch& query, const std::vector<Index>& similar,
                        const std::vector<Canonical_patch>& canonical)
{
  // Two candidates at a time share one screening; the sum runs in the order of `similar` all the same.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const std::size_t size = similar.size();
  std::size_t c = 0;
  for(; c + 1 < size; c += 2)
  {
    const Canonical_patch* const pair[2] = { &canonical[similar[c]], &canonical[similar[c + 1]] };
    int flips[2];
    best_flips_avx2<2>(query, pair, flips);
    sum += apply_flip(flips[0], pair[0]->centre);
    sum += apply_flip(flips[1], pair[1]->centre);
  }
  if(c < size)
    sum += apply_flip(best_flip_avx2(query, canonical[similar[c]]), canonical[similar[c]].centre);
  return sum;
}
#endif

// The paper's position update of point i from its similar set T_i: each similar patch j is mapped to
// canonical space, flipped by its best flip f_j against patch i, and its central point taken; the
// mean of those central points is mapped back with F_i^{-1} = F_i^T.
// The paper's p_new = F_inv p^f leaves the patch mean implicit; the canonical space is that of the
// *centred* patch (the paper centres M before everything), so the mean is added back:
//   p_new = mean_i + F_i^T * (1/|T_i|) sum_j S_{f_j} F_j (p_j - mean_j).
// Without it every point would collapse to the origin.
// `query` and `similar` are positions in `canonical`.
inline Eigen::Vector3d canonical_mean_update(Index query_position, const std::vector<Index>& similar,
                                             const std::vector<Canonical_patch>& canonical)
{
  const Canonical_patch& query = canonical[query_position];
#ifdef CGAL_NONLOCAL_SMOOTHING_AVX2
  const Eigen::Vector3d sum = avx2_screening_available() ? flipped_centre_sum_avx2(query, similar, canonical)
                                                         : flipped_centre_sum(query, similar, canonical);
#else
  const Eigen::Vector3d sum = flipped_centre_sum(query, similar, canonical);
#endif
  return query.mean + query.frame.transpose() * (sum / double(similar.size()));
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_CANONICAL_MEAN_UPDATE_H
