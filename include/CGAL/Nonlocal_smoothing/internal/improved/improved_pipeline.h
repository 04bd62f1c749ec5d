// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_IMPROVED_PIPELINE_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_IMPROVED_PIPELINE_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/statistics.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/data_scale.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/height_ring_descriptor.h>
#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/common/iteration_statistics.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/move_damping.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/nearest_windows.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/normal_height_update.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/normal_noise_estimation.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/oriented_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/compact_patches.h>
#include <CGAL/Nonlocal_smoothing/internal/common/freed_memory.h>
#include <CGAL/Nonlocal_smoothing/internal/common/progress.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/sheet_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/common/stopwatch.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/wide_fits.h>

#include <CGAL/for_each.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The improved variant's parameters, in the normalised frame (unit bounding-box diagonal).
struct Improved_settings
{
  unsigned int k = 0;             // patch size K: the local fit, frame and descriptor
  double radius = 0.;             // patch radius, 0 for none
  unsigned int window = 0;        // peer window: peers are the window's points outside the own patch
  unsigned int iterations = 2;
  Normal_height_parameters update; // the update's weights (bandwidth, shrinkage, damping)
  // Fits that keep to the centre's own sheet (`Sheet_weights`, sigma set per iteration from the
  // core fits); tau_in_sigmas = 0 switches them off (the plain quadric of every patch point).
  Sheet_weights sheet;
  unsigned int noise_core = pilot_neighbors; // points of the core fits that measure the noise
  bool sheet_peers = true;         // peers weighted by their height over the centre's fitted sheet
  unsigned int tilts = 1;          // frames turned to the sheet fit's tangent plane and fitted again
  double refit_below = 0.9;        // refit at the sheet fits' noise when it is below this fraction of the core's
  // Moves larger than the noise explains are shortened (threshold 0: off; the public function
  // switches it off where the fits are plain).
  Move_damping move_damping;
  // Whether the damping's reference leaves out the fits below the floor of one noise
  // (`estimate_single_sheet_median_noise()`): on the input's fits (the first iteration), not on
  // those of the smoothed cloud, whose residuals are not those of one noise.
  bool damping_floor = true;
  // The wide fits (`adopt_agreeing_wide_fits()`): their patch size, 0 for none, and the test's
  // agreement in standard deviations. With the sheet fits only.
  unsigned int wide_k = 0;
  double wide_agreement_in_sds = Wide_fit_rule().agreement_in_sds;
};

// Units of progress per point in one iteration: neighbours, frames, orientation, core fits, the
// sheet fits (1 + tilts, twice when they are refitted), descriptors, wide fits, update, damping of
// the moves. Stages that do not run (no refit, no sheet weights, no wide fits, no damping) are
// skipped in one step, so that the progress reaches 1.
inline std::size_t improved_progress_units(const Improved_settings& settings)
{
  return 8 + 2 * (1 + std::size_t(settings.tilts));
}

// One iteration of the improved filter (MST-oriented frames, height-ring descriptors, normal-height
// update) on normalised positions.
// No threshold to choose: the noise level is estimated on the current positions (so later
// iterations, seeing less noise, move less) and every scale follows it.
// Memory: what is kept per point is the K-point patch (`Compact_patches`: 2 bytes per member for
// most members), the frame, the fit and the descriptor; the peer window (5K points) is found point
// by point in the update (`Nearest_windows`) and never stored, and k-nearest patches are freed
// before the update.
// Progress: `improved_progress_units()` per point, inside every stage; when the callback stops the
// run the function returns false as soon as the current stage has stopped, and `updated` is
// unspecified. `peer_count[i]` receives the Kish effective number of peers of i, rounded.
// `index` is the KD-tree of `positions`; it is freed after the patches and built again for the
// update, and on return holds that second tree (or nothing, if the run was stopped before it).
// `record` receives the stage times and the number of wide fits taken.
template <typename ConcurrencyTag>
bool improved_iteration(const std::vector<Eigen::Vector3d>& positions, std::unique_ptr<const Neighbor_index>& index,
                        const Improved_settings& settings,
                        Progress<ConcurrencyTag>& progress, std::vector<Eigen::Vector3d>& updated,
                        std::vector<std::size_t>& peer_count,
                        CGAL::Nonlocal_smoothing::Iteration_statistics& record,
                        std::vector<float>* leverage = nullptr)
{
  CGAL::Nonlocal_smoothing::Stage_times& times = record.times;
  const unsigned int k = settings.k;
  const double radius = settings.radius;
  const std::size_t n = positions.size();
  const std::size_t fit_units = n * (1 + std::size_t(settings.tilts)); // one sheet-fit pass with its tilts
  auto advance = [&progress]() { return progress.advance(); };
  Stopwatch watch;

  // The orientation graph, the noise's core fits and the sheet weights read the rows' leading
  // members, which are the patch's nearest points (`sorted_patch_prefix` of them).
  const unsigned int graph_k = 10;
  CGAL_assertion(graph_k <= sorted_patch_prefix && settings.noise_core <= sorted_patch_prefix &&
                 settings.sheet.core <= sorted_patch_prefix);
  Compact_patches patches;
  if(!compute_compact_patches<ConcurrencyTag>(positions, *index, k, radius, advance, patches))
    return false;
  // The frames, fits and descriptors do not search: the KD-tree (about 64 bytes per point) is
  // built again for the update rather than kept through the iteration's peak.
  index.reset();
  return_freed_memory();
  times.neighbors = watch.lap();

  std::vector<Oriented_frame> frames;
  if(!compute_pca_frames<ConcurrencyTag>(positions, patches, advance, frames))
    return false;
  mst_orient_frames<ConcurrencyTag>(positions, patches, frames, graph_k, advance);
  return_freed_memory(); // the orientation's graph
  if(progress.stopped())
    return false;
  // The noise, measured first on the core of each patch (its nearest points, which stay on the
  // centre's side of a thin wall), sets the width of the sheet weights of the full fits.
  Sheet_weights sheet = settings.sheet;
  std::vector<Height_fit> fits;
  if(sheet.tau_in_sigmas > 0.)
  {
    const unsigned int core_k = (std::min)(settings.noise_core, (unsigned int)(patches.stride));
    if(!compute_height_fits<ConcurrencyTag>(positions, patches, frames, Sheet_weights(), advance, fits, core_k))
      return false;
    sheet.sigma = estimate_normal_noise_small_patches(fits, core_k);
    if(!compute_sheet_fits<ConcurrencyTag>(positions, patches, frames, sheet, settings.tilts, advance, fits))
      return false;
    // Where even the cores reach across walls (walls about two spacings thick) the core noise is
    // too high and so is the width of the sheet weights; the sheet fits' own residuals then
    // measure less noise. Fit once more at that level.
    const double refined = estimate_normal_noise(fits);
    if(refined < settings.refit_below * sheet.sigma)
    {
      sheet.sigma = refined;
      if(!compute_sheet_fits<ConcurrencyTag>(positions, patches, frames, sheet, settings.tilts, advance, fits))
        return false;
    }
    else
      progress.skip(fit_units);
  }
  else
  {
    progress.skip(n + fit_units); // the core fits and the refit do not run
    if(!compute_height_fits<ConcurrencyTag>(positions, patches, frames, Sheet_weights(), advance, fits))
      return false;
    progress.skip(fit_units - n);
  }
  times.frames = watch.lap();

  // The noise and the ring scale of the descriptors, and the damping's reference, are read on the
  // patches' own fits, before any is replaced by its wide fit.
  const double sigma = estimate_normal_noise(fits);
  const double r0 = median_radius(fits);
  // The damping's reference is the fits' noise, read on the fits that lie on one sheet (the moves it
  // judges are those of the fits across walls) and read noise at all (not those of a patch of one
  // scan line, whose points share the plane of their rays): without a noise reading (noise-free or
  // degenerate data) there is none, and the moves stay as they are.
  const double damping_sigma =
    settings.move_damping.active()
      ? estimate_single_sheet_median_noise(fits, (unsigned int)(patches.stride), settings.damping_floor)
      : 0.;
  std::vector<Height_ring_descriptor> descriptors;
  {
    Ring_count_histogram<Height_ring_layout::rings> counts(patches.stride);
    // The update recognises k-nearest patches by their reach: their rows are freed as the
    // descriptors are computed, block by block (the descriptors would otherwise be the peak's
    // 96 bytes per point on top of the rows' 260).
    const double scale = r0 > 0. ? r0 : 1.;
    const bool computed =
      radius == 0.
        ? compute_height_ring_descriptors_releasing_rows<ConcurrencyTag>(positions, patches, frames, scale, advance,
                                                                         descriptors, counts)
        : compute_height_ring_descriptors<ConcurrencyTag>(positions, patches, frames, scale, advance, descriptors,
                                                          counts);
    if(!computed)
      return false;
    normalize_descriptors(descriptors, counts, sigma);
  }
  times.descriptors = watch.lap();

  // The KD-tree again, for the wide fits and the windows.
  index.reset(new Neighbor_index(positions));
  times.neighbors += watch.lap();
  // The wide fits replace the patches' own where they agree (the descriptors keep the patches'
  // frames: they compare patches of one scale).
  if(settings.wide_k > k && sheet.sigma > 0.)
  {
    const double tolerance = wide_fit_tolerance(sheet.sigma, k, settings.wide_k, settings.wide_agreement_in_sds);
    if(!adopt_agreeing_wide_fits<ConcurrencyTag>(positions, *index, patches.visit_order, settings.wide_k, sheet,
                                                 settings.tilts, tolerance, advance, frames, fits,
                                                 record.wide_fits_adopted))
      return false;
    times.frames += watch.lap();
  }
  else
    progress.skip(n);

  // For the risk estimate of the result (`risk_estimate.h`): the fits' leverages on their centres.
  if(leverage != nullptr)
  {
    leverage->resize(n);
    for(std::size_t i = 0; i < n; ++i)
      (*leverage)[i] = fits[i].leverage;
  }

  // The update is given the peers without the own patch, which the NEAREST ablation would need.
  CGAL_precondition(settings.update.peers != Normal_height_peers::NEAREST);
  Normal_height_parameters param = settings.update;
  param.residual_spread = residual_spread(fits);
  param.sheet_tau = settings.sheet_peers ? sheet.tau_in_sigmas * sheet.sigma : 0.;
  double sum = 0.;
  for(const Height_fit& f : fits)
    sum += f.centre_height - f.fitted_height();
  param.global_mean_residual = sum / double(n);

  // The points are visited by rank in the patches' visit order, which the windows' blocks follow.
  // The update sees the peers only (the window without the own patch); k-nearest patches are
  // recognised by their reach, so their rows are freed first (half the memory of the iteration).
  updated.resize(n);
  peer_count.resize(n);
  auto update = [&](const auto& windows)
  {
    return for_each_point<ConcurrencyTag>(n, advance, [&](Index rank)
    {
      static thread_local std::vector<Index> peers, scratch;
      const Index i = windows.point_at(rank);
      peers.resize(windows.size());
      const Index w = windows.query(rank, peers.data());
      const Normal_height_result r = normal_height_update(i, positions, peers.data(), peers.data() + w,
                                                          peers.data(), peers.data(), frames, fits,
                                                          descriptors, param, scratch);
      updated[i] = r.position;
      peer_count[i] = std::size_t(std::lround(r.effective_peers));
    });
  };
  bool done = false;
  if(radius == 0.)
  {
    done = update(Nearest_windows<Patch_within_reach>(*index, patches.visit_order, settings.window,
                                                      Patch_within_reach(patches.reach)));
  }
  else
    done = update(Nearest_windows<Patch_members<Compact_patches> >(*index, patches.visit_order, settings.window,
                                                                   Patch_members<Compact_patches>(patches)));
  if(done && damping_sigma > 0.)
    done = damp_moves<ConcurrencyTag>(positions, *index, damping_sigma, settings.move_damping, advance, updated);
  else
    progress.skip(n);
  times.update = watch.lap();
  return done;
}

// The improved filter: `settings.iterations` times `improved_iteration()`. Returns false, with
// `positions` unspecified, if the callback stopped it; `frame` converts distances to the input's units.
// `first_index`, if given, is the KD-tree of the input positions (built to measure the defaults):
// the first iteration reuses it, the others build their own. `first_leverage`, if given, receives
// the first iteration's `Height_fit::leverage` of every point, for the risk estimate.
template <typename ConcurrencyTag>
bool improved_pipeline(std::vector<Eigen::Vector3d>& positions, const Improved_settings& settings,
                       Progress<ConcurrencyTag>& progress, const Normalized_frame& frame,
                       CGAL::Nonlocal_smoothing::Statistics& stats,
                       std::unique_ptr<const Neighbor_index> first_index = nullptr,
                       std::vector<float>* first_leverage = nullptr)
{
  std::vector<Eigen::Vector3d> updated;
  std::vector<std::size_t> peer_count;
  for(unsigned int it = 0; it < settings.iterations; ++it)
  {
    CGAL::Nonlocal_smoothing::Iteration_statistics is;
    Stopwatch watch;
    std::unique_ptr<const Neighbor_index> index = std::move(first_index);
    if(index == nullptr)
      index.reset(new Neighbor_index(positions));
    const double build = watch.lap();
    Improved_settings iteration_settings = settings;
    iteration_settings.damping_floor = it == 0;
    if(!improved_iteration<ConcurrencyTag>(positions, index, iteration_settings, progress, updated, peer_count, is,
                                           it == 0 ? first_leverage : nullptr))
      return false;
    index.reset();
    is.times.neighbors += build;
    record_iteration(positions, updated, peer_count, frame, is);
    positions.swap(updated);
    // The previous positions and the peer counts are not needed before the next update, where
    // they would be the peak's 32 bytes per point too many.
    std::vector<Eigen::Vector3d>().swap(updated);
    std::vector<std::size_t>().swap(peer_count);
    return_freed_memory(); // the iteration's KD-tree, fits, frames and descriptors
    stats.iterations.push_back(is);
    ++stats.iterations_done;
  }
  return true;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_IMPROVED_PIPELINE_H
