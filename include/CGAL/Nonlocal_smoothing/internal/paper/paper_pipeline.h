// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_PAPER_PIPELINE_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_PAPER_PIPELINE_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Nonlocal_smoothing/statistics.h>
#include <CGAL/Nonlocal_smoothing/internal/paper/canonical_alignment.h>
#include <CGAL/Nonlocal_smoothing/internal/paper/canonical_mean_update.h>
#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/common/iteration_statistics.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>
#include <CGAL/Nonlocal_smoothing/internal/common/progress.h>
#include <CGAL/Nonlocal_smoothing/internal/paper/rpca_descriptors.h>
#include <CGAL/Nonlocal_smoothing/internal/paper/similar_patch_search.h>
#include <CGAL/Nonlocal_smoothing/internal/common/stopwatch.h>

#include <CGAL/for_each.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The paper's parameters, in the normalised frame (unit bounding-box diagonal).
struct Paper_settings
{
  unsigned int k = 0;            // patch size K
  double radius = 0.;            // patch radius, 0 for none
  unsigned int iterations = 1;
  CGAL::Nonlocal_smoothing::Iteration_scheme scheme =
    CGAL::Nonlocal_smoothing::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES;
  std::size_t cap = 0;           // most similar patches kept per point, 0 for all
  double theta = 0.;             // similarity threshold
  bool principal_axes = true;    // descriptors written in the patches' principal axes
};

// Units of progress per point and iteration: descriptors, canonical frames, update.
constexpr std::size_t paper_progress_units = 3;

// The paper's filter on normalised positions: per iteration, K-nearest patches, RPCA singular-value
// descriptors and a descriptor-space search for the patches within theta (once with scheme 2),
// canonical frames, then every point moves to the mean of the flipped, aligned central points of its
// similar patches. Three units of progress per point and iteration. Returns false, with `positions`
// unspecified, if the callback stopped it; `frame` converts distances to the input's units.
template <typename ConcurrencyTag, typename RpcaTraits>
bool paper_pipeline(std::vector<Eigen::Vector3d>& positions, const Paper_settings& settings,
                    const RpcaTraits& rpca, Progress<ConcurrencyTag>& progress, const Normalized_frame& frame,
                    CGAL::Nonlocal_smoothing::Statistics& stats)
{
  using CGAL::Nonlocal_smoothing::Iteration_scheme;
  const std::size_t n = positions.size();
  auto advance = [&progress]() { return progress.advance(); };
  // A cap of at least the number of points keeps every patch within theta, like no cap.
  const std::size_t cap = settings.cap >= n ? 0 : settings.cap;

  std::unique_ptr<Similar_patch_search<3> > search;
  std::vector<Eigen::Vector3d> updated(n);
  std::vector<std::size_t> similar_count(n);
  for(unsigned int it = 0; it < settings.iterations; ++it)
  {
    CGAL::Nonlocal_smoothing::Iteration_statistics is;
    Stopwatch watch;
    const Patches patches = settings.radius > 0. ? compute_patches<ConcurrencyTag>(positions, settings.k, settings.radius)
                                                 : compute_unordered_nearest_patches<ConcurrencyTag>(positions, settings.k);
    is.times.neighbors = watch.lap();

    if(!search || settings.scheme == Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES)
    {
      search.reset();
      const std::vector<Rpca_descriptor> descriptors = compute_rpca_descriptors<ConcurrencyTag>(positions, patches, rpca, settings.principal_axes, advance);
      is.times.descriptors = watch.lap();
      if(progress.stopped())
        return false;
      search.reset(new Similar_patch_search<3>(descriptors, settings.theta));
      is.times.search_index = watch.lap();
    }
    else
      progress.skip(n); // the reused search skips the descriptor pass

    const std::vector<Canonical_patch> canonical =
      compute_canonical_patches<ConcurrencyTag>(positions, patches, search->order(), advance);
    is.times.frames = watch.lap();
    if(progress.stopped())
      return false;

    // Points in search order: consecutive queries have similar descriptors, hence largely the same
    // similar patches, which stay in cache from one query to the next (each point's result does not
    // depend on the order).
    CGAL::for_each<ConcurrencyTag>(search->order(), [&](Index i) -> bool
    {
      if(!progress.advance())
        return false;
      static thread_local std::vector<Index> similar;
      static thread_local Similar_patch_search<3>::Scratch scratch;
      search->find(i, cap, similar, scratch);
      similar_count[i] = similar.size();
      updated[i] = canonical_mean_update(search->position_of(i), similar, canonical);
      return true;
    });
    is.times.update = watch.lap();
    if(progress.stopped())
      return false;

    record_iteration(positions, updated, similar_count, frame, is);
    positions.swap(updated);
    stats.iterations.push_back(is);
    ++stats.iterations_done;
  }
  return true;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_PAPER_PIPELINE_H
