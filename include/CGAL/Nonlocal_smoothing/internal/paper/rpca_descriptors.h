// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_RPCA_DESCRIPTORS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_RPCA_DESCRIPTORS_H

#include <CGAL/Nonlocal_smoothing/internal/paper/canonical_alignment.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>
#include <CGAL/for_each.h>

#include <array>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

typedef std::array<double, 3> Rpca_descriptor;

// The paper's patch descriptor: the singular values (decreasing) of the low-rank part of the RPCA of
// the centred 3 x K patch, written in its principal axes (rotation-invariant) or in the input's
// axes (the paper's literal reading). `on_done` is called once per patch (progress reporting).
template <typename ConcurrencyTag, typename RpcaTraits, typename OnDone>
std::vector<Rpca_descriptor>
compute_rpca_descriptors(const std::vector<Eigen::Vector3d>& points, const Patches& patches,
                         const RpcaTraits& rpca, bool principal_axes, const OnDone& on_done)
{
  std::vector<Rpca_descriptor> descriptors(points.size());
  const std::vector<Index> ids = iota_indices(points.size());
  CGAL::for_each<ConcurrencyTag>(ids, [&](Index i) -> bool
  {
    if(!on_done())
      return false;
    typename RpcaTraits::Matrix centred;
    centred_patch(points, patches, i, centred);
    if(principal_axes)
      centred = signed_eigenframe(centred).lazyProduct(centred).eval(); // eval: the product reads centred
    const auto values = rpca.decompose(centred).singular_values;
    descriptors[i] = {{ double(values[0]), double(values[1]), double(values[2]) }};
    return true;
  });
  return descriptors;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_RPCA_DESCRIPTORS_H
