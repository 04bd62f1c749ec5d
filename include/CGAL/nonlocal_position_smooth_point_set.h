// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_POSITION_SMOOTH_POINT_SET_H
#define CGAL_NONLOCAL_POSITION_SMOOTH_POINT_SET_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Eigen_rpca_traits.h>
#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Nonlocal_smoothing/statistics.h>
#include <CGAL/Nonlocal_smoothing/internal/common/distinct_positions.h>
#include <CGAL/Nonlocal_smoothing/internal/common/hilbert_order.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/default_settings.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/improved_pipeline.h>
#include <CGAL/Nonlocal_smoothing/internal/common/normalized_frame.h>
#include <CGAL/Nonlocal_smoothing/internal/paper/paper_pipeline.h>
#include <CGAL/Nonlocal_smoothing/internal/common/progress.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/risk_estimate.h>
#include <CGAL/Nonlocal_smoothing/internal/common/variant_parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {

/// \cond SKIP_IN_MANUAL
namespace Nonlocal_smoothing {
namespace internal {

// The improved variant's choices into `stats`.
inline void record_improved_choices(const Improved_choice& choice, Statistics& stats)
{
  stats.number_of_neighbors = choice.settings.k;
  stats.peer_window_size = choice.settings.window;
  stats.wide_fit_size = choice.settings.wide_k;
  stats.sheet_following_fits = choice.readings.sheet_fits;
  stats.move_fraction = choice.readings.move_fraction;
  stats.median_noise_excess = choice.readings.median_excess;
}

// The improved variant's reading of its own result (`estimate_risk()`) into `stats`, in the input's units.
inline void record_risk_estimate(const Risk_estimate& risk, const Normalized_frame& frame, Statistics& stats)
{
  stats.noise_sigma = frame.to_input_length(risk.noise_sigma);
  stats.estimated_error_before = frame.to_input_length(risk.error_before);
  stats.estimated_error_after = frame.to_input_length(risk.error_after);
  stats.estimated_error_full_moves = frame.to_input_length(risk.error_full_moves);
}

// Moves every input point by `fraction` of the way to the smoothed position of its distinct
// position, back in the input's frame; returns the mean distance moved (measured in the normalised
// frame, so that it does not overflow for huge coordinates). The input points are the only copy of
// the input the run keeps, so the fraction is applied here, and `squared_moves` (if not null) gets
// the squared full moves |d_i|^2 of the distinct positions, in the normalised frame.
template <typename PointRange, typename PointMap>
double write_positions(PointRange& points, PointMap point_map, const Normalized_frame& frame,
                       const Distinct_positions& distinct, const std::vector<Eigen::Vector3d>& smoothed,
                       double fraction = 1., std::vector<float>* squared_moves = nullptr)
{
  if(squared_moves != nullptr)
    squared_moves->assign(smoothed.size(), 0.f);
  typedef typename boost::property_traits<PointMap>::value_type Point;
  double sum_move = 0.;
  std::size_t i = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i)
  {
    const auto& before = get(point_map, *it);
    const Eigen::Vector3d q(CGAL::to_double(before.x()), CGAL::to_double(before.y()), CGAL::to_double(before.z()));
    const Eigen::Vector3d input = frame.to_normalized(q);
    if(squared_moves != nullptr)
      (*squared_moves)[distinct[i]] = float((smoothed[distinct[i]] - input).squaredNorm());
    const Eigen::Vector3d moved = fraction == 1. ? smoothed[distinct[i]]
                                                 : Eigen::Vector3d(input + fraction * (smoothed[distinct[i]] - input));
    sum_move += (moved - input).norm();
    const Eigen::Vector3d p = frame.to_input(moved);
    put(point_map, *it, Point(p.x(), p.y(), p.z()));
  }
  return i > 0 ? frame.to_input_length(sum_move / double(i)) : 0.;
}

} // namespace internal
} // namespace Nonlocal_smoothing
/// \endcond

/**
   \ingroup PkgNonlocalSmoothingRef

   Removes noise from `points` while keeping sharp features, from point positions only (no normals),
   with a non-local position filter: a point is corrected with what similar patches elsewhere in the
   cloud say about their own noise.

   Two variants share the patches (a point and its \f$K\f$ nearest neighbours) and the parameter
   interface; `variant` chooses:
   - `Variant::IMPROVED` (the default): the patches' PCA frames are oriented consistently by
     minimum-spanning-tree propagation, every patch gets a local quadric fit and a sign-aware
     height-ring descriptor, and each point moves along its normal to its fitted height, corrected by
     the descriptor-weighted mean fit residual of the peer patches found among its
     `peer_window_size` nearest points. The noise level is estimated from the data, so that no
     threshold needs to be chosen. The fits keep to the point's own sheet: points whose residual
     to the fit is large against the noise (the other side of a wall thinner than the patch) get
     Gaussian weights near zero, starting from the point's 8 nearest neighbours, and peers are
     weighted by their height over that sheet, so that thin walls and plates stay two surfaces.
     Where the patch is small (\f$K \leq 16\f$) or large (\f$K \geq 45\f$), each point is also fitted
     on its \f$4K\f$ or \f$2K\f$ nearest points, and that fit is used where it agrees with the small
     one (see `wide_fit_size`).
     With these fits, moves larger than the noise explains are shortened (Wiener's rule on the
     mean squared move of the point's 16 nearest points, beyond 1.5 noise sigmas), so that
     points whose patch misleads the fit move less. On a cloud made mostly of parts thinner than the
     patches, where the noise read on the fits is too high for that rule, every move is shortened
     (see `move_fraction`).
     By default the patch size follows the data: a pilot fit on the 8 nearest points measures the
     noise \f$\sigma\f$ along the normal and the point spacing \f$s\f$, and
     \f$K = 100\,(\sigma/s)^2\f$, i.e. a patch radius of about \f$5.6\sigma\f$, clamped to
     \f$[12, K_{\mathrm{table}}]\f$ with \f$K_{\mathrm{table}}\f$ the paper's table below; both
     lengths are measured in the normalised frame, so \f$K\f$ does not change under translation,
     scaling or rotation.
   - `Variant::PAPER`: the filter of Wang, Jiang, Lu and Wang, *Rethinking Point Cloud Filtering: A
     Non-Local Position Based Approach*. A patch's descriptor is the vector of singular values of the
     low-rank part of its robust PCA; the patches whose descriptors lie closer than \f$\theta\f$ are
     similar; each is mapped to the canonical frame of its covariance, flipped by the axis reflection
     that best aligns it with the query patch (octant sub-patch PCA test), and the point moves to the
     mean of the aligned central points, mapped back to the query's frame.

   A parameter that the chosen variant does not use is rejected. Points at exactly the same position
   are smoothed once and all get the same result. The result does not depend on the position or scale
   of the input: the filter works in the frame where the input's bounding box is centred at the
   origin with unit diagonal. See the user manual for the design choices and measurements.
   As this method relocates the points, it should not be called on containers sorted w.r.t. point locations.

   \tparam ConcurrencyTag enables sequential versus parallel algorithm. Possible values are `Sequential_tag`,
                          `Parallel_tag`, and `Parallel_if_available_tag`. Results are bitwise identical.
   \tparam PointRange is a model of `Range`. The value type of its iterator is the key type of the
                      named parameter `point_map`.

   \param points input point range, modified in place
   \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below;
             the package's own parameters are in `CGAL::Nonlocal_smoothing::parameters` and combine with
             \cgal's through `CGAL::Nonlocal_smoothing::parameters::combine()`

   \cgalNamedParamsBegin
     \cgalParamNBegin{point_map}
       \cgalParamDescription{a property map associating points to the elements of the point set `points`}
       \cgalParamType{a model of `ReadWritePropertyMap` whose key type is the value type
                      of the iterator of `PointRange` and whose value type is `geom_traits::Point_3`}
       \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`}
     \cgalParamNEnd
     \cgalParamNBegin{variant}
       \cgalParamDescription{the filter that runs; `CGAL::Nonlocal_smoothing::parameters::variant()`}
       \cgalParamType{`CGAL::Nonlocal_smoothing::Variant`}
       \cgalParamDefault{`Variant::IMPROVED`}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_neighbors}
       \cgalParamDescription{both variants: the patch size \f$K\f$ (the point itself included);
                             `CGAL::Nonlocal_smoothing::parameters::number_of_neighbors()`}
       \cgalParamType{unsigned int}
       \cgalParamDefault{improved variant: from the data, \f$K = 100\,(\sigma/s)^2\f$ with \f$\sigma\f$ the
                         measured noise and \f$s\f$ the measured spacing, clamped to \f$[12, K_{\mathrm{table}}]\f$,
                         or \f$K_{\mathrm{table}}\f$ where the fits do not follow the sheets (see `sheet_following`)
                         (`Statistics::number_of_neighbors` reports the value used); paper's variant:
                         \f$K_{\mathrm{table}}\f$ = `CGAL::Nonlocal_smoothing::default_number_of_neighbors()` of the number
                         of distinct points: 50 below 20k points, 80 below 40k, 100 below 80k, 120 above (the paper's guidance)}
       \cgalParamExtra{\f$K \geq 3\f$ and the range must hold more than \f$K\f$ distinct points (by default more than
                       \f$K_{\mathrm{table}}\f$, in both variants).}
     \cgalParamNEnd
     \cgalParamNBegin{neighbor_radius}
       \cgalParamDescription{both variants: the spherical neighborhood radius, in the units of the input}
       \cgalParamType{floating scalar value}
       \cgalParamDefault{`0` (no limit)}
       \cgalParamExtra{If provided, a patch is the points within this radius, at most \f$K\f$ of them,
                       as in `CGAL::jet_smooth_point_set()`.}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_iterations}
       \cgalParamDescription{both variants: the number of iterations}
       \cgalParamType{unsigned int}
       \cgalParamDefault{`CGAL::Nonlocal_smoothing::default_number_of_iterations()`: `2` with the improved variant,
                         `1` with the paper's}
     \cgalParamNEnd
     \cgalParamNBegin{peer_window_size}
       \cgalParamDescription{improved variant only: the number of nearest points among which a patch's peers
                             are found (its own \f$K\f$ points excluded);
                             `CGAL::Nonlocal_smoothing::parameters::peer_window_size()`}
       \cgalParamType{unsigned int}
       \cgalParamDefault{`CGAL::Nonlocal_smoothing::default_peer_window_size()`: \f$5K\f$, of the \f$K\f$ in use
                         (given or chosen from the data)}
       \cgalParamExtra{At least \f$K\f$; memory and time grow linearly with it.}
     \cgalParamNEnd
     \cgalParamNBegin{sheet_following}
       \cgalParamDescription{improved variant only: whether the quadric fits follow each point's own sheet,
                             so that the two sides of a wall thinner than the patch stay apart;
                             `CGAL::Nonlocal_smoothing::parameters::sheet_following()`}
       \cgalParamType{`CGAL::Nonlocal_smoothing::Sheet_following`}
       \cgalParamDefault{`Sheet_following::FROM_DATA`: they do, unless the noise measured on the cloud is above
                         2 point spacings on a shape mostly smooth at the scale of the noise
                         (`Statistics::sheet_following_fits` reports the choice)}
     \cgalParamNEnd
     \cgalParamNBegin{wide_fit_size}
       \cgalParamDescription{improved variant with sheet-following fits only: the size of a second, wider patch
                             (the point's nearest points) whose sheet fit replaces the point's own fit where the two
                             put the surface within 3 standard deviations of their difference, so that flat and smooth
                             parts are fitted on more points while detail, edges and thin walls keep the small patch;
                             `0` for none; `CGAL::Nonlocal_smoothing::parameters::wide_fit_size()`}
       \cgalParamType{unsigned int}
       \cgalParamDefault{\f$4K\f$ where \f$K \leq 16\f$ (from the data: noise below about 0.4 point spacing, or
                         given), \f$2K\f$ where \f$K \geq 45\f$ (noise above about 2/3 of the spacing), `0`
                         between them and with `neighbor_radius` or plain fits (`Statistics::wide_fit_size`
                         reports the value used, `Iteration_statistics::wide_fits_adopted` how many points took
                         their wide fit)}
       \cgalParamExtra{`0` or larger than \f$K\f$, and the range must hold more distinct points; not with
                       `neighbor_radius`. The wide fits add no memory; each costs a second fit and a search of
                       its nearest points, about two thirds of a call's time again.}
     \cgalParamNEnd
     \cgalParamNBegin{move_fraction}
       \cgalParamDescription{improved variant only: the fraction of its smoothed displacement by which every point is
                             moved; `CGAL::Nonlocal_smoothing::parameters::move_fraction()`}
       \cgalParamType{`double` in \f$(0, 1]\f$, or `std::optional<double>` (empty: from the data)}
       \cgalParamDefault{from the data: `1`, except on a cloud whose noise \f$\sigma\f$ is below 0.8 point spacing
                         and whose median noise ball (a ball of at least 4 noise sigmas and 24 points, of radius
                         \f$R\f$) holds much more than the noise, as where most balls take in the other side of a
                         wall, a fin or a rim: with \f$e\f$ its plain-fit residual over the noise
                         (`Statistics::median_noise_excess`) and \f$x = (e^2 - 1)(4\sigma/R)^2\f$, the fraction is
                         \f$(0.15 / x)^{1.5}\f$ where \f$x > 0.15\f$ (`Statistics::move_fraction` reports the value used)}
       \cgalParamExtra{`1` moves every point to its smoothed position.}
     \cgalParamNEnd
     \cgalParamNBegin{similarity_threshold}
       \cgalParamDescription{paper's variant only: the threshold \f$\theta\f$ on the Euclidean distance between
                             descriptors, in the frame where the input's bounding box has unit diagonal;
                             `CGAL::Nonlocal_smoothing::parameters::similarity_threshold()`}
       \cgalParamType{double}
       \cgalParamDefault{`0.01`: about 700 to 1000 similar patches per point on 10k-point CAD and scanned models with K = 50}
       \cgalParamExtra{Descriptors grow like \f$\sqrt{K}\f$ times the patch radius: with more points or a
                       larger \f$K\f$, adjust \f$\theta\f$ using `Statistics::mean_similar_patches()`.}
     \cgalParamNEnd
     \cgalParamNBegin{iteration_scheme}
       \cgalParamDescription{paper's variant only: whether later iterations recompute similar sets (scheme 1) or
                             reuse the first search (scheme 2); `CGAL::Nonlocal_smoothing::parameters::iteration_scheme()`}
       \cgalParamType{`CGAL::Nonlocal_smoothing::Iteration_scheme`}
       \cgalParamDefault{`Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES`}
     \cgalParamNEnd
     \cgalParamNBegin{maximum_similar_patches}
       \cgalParamDescription{paper's variant only: a cap on \f$|T_i|\f$: only the nearest patches in descriptor
                             space are kept; `CGAL::Nonlocal_smoothing::parameters::maximum_similar_patches()`}
       \cgalParamType{std::size_t}
       \cgalParamDefault{`0` (no cap, as the paper)}
     \cgalParamNEnd
     \cgalParamNBegin{rpca_traits}
       \cgalParamDescription{paper's variant only: the robust PCA used for descriptors;
                             `CGAL::Nonlocal_smoothing::parameters::rpca_traits()`}
       \cgalParamType{a model of `RpcaTraits`}
       \cgalParamDefault{`CGAL::Eigen_rpca_traits()`}
     \cgalParamNEnd
     \cgalParamNBegin{descriptor_frame}
       \cgalParamDescription{paper's variant only: the axes in which patches are written before their robust PCA;
                             `CGAL::Nonlocal_smoothing::parameters::descriptor_frame()`}
       \cgalParamType{`CGAL::Nonlocal_smoothing::Descriptor_frame`}
       \cgalParamDefault{`Descriptor_frame::PRINCIPAL_AXES`, which makes the result rotation-equivariant;
                         `Descriptor_frame::INPUT_AXES` reproduces the paper's reference implementation}
     \cgalParamNEnd
     \cgalParamNBegin{callback}
       \cgalParamDescription{a mechanism to get feedback on the advancement of the algorithm
                             while it's running and to interrupt it if needed}
       \cgalParamType{an instance of `std::function<bool(double)>`.}
       \cgalParamDefault{unused}
       \cgalParamExtra{It is called regularly when the algorithm is running: the current advancement
                       (between 0. and 1.) is passed as parameter. If it returns `true`, then the
                       algorithm continues its execution normally; if it returns `false`, the algorithm
                       is stopped and *all* points are left unchanged. The function is copied.}
       \cgalParamExtra{When `CGAL::Parallel_tag` is used, the `callback` mechanism is called asynchronously
                       on a separate thread and shouldn't access or modify the variables that are
                       parameters of the algorithm.}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `Kernel`}
       \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \returns what the run did (variant, distinct points, similar-set or peer counts, displacements, stage times).

   \throws std::invalid_argument on a parameter the chosen variant does not use, an unknown variant,
           an empty range, fewer than \f$K+1\f$ distinct points, \f$K < 3\f$, a peer window smaller than
           \f$K\f$, \f$\theta \leq 0\f$, zero iterations, a negative radius, non-finite coordinates, or all
           points identical. The points are then left unchanged.
*/

template <typename ConcurrencyTag,
          typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Nonlocal_smoothing::Statistics
nonlocal_position_smooth_point_set(PointRange& points,
                                   const NamedParameters& np = parameters::default_values())
{
  namespace NL = Nonlocal_smoothing::internal;
  namespace NLnp = Nonlocal_smoothing::internal_np;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Nonlocal_smoothing::Variant;

  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Point_map PointMap;
  typedef typename NP_helper::Geom_traits Kernel;
  typedef typename internal_np::Lookup_named_param_def<NLnp::rpca_traits_t, NamedParameters,
                                                       Eigen_rpca_traits>::type Rpca;

  // The parameters, in one block; the values given are checked before any pass over the points.
  const Variant variant = choose_parameter(get_parameter(np, NLnp::variant), Nonlocal_smoothing::default_variant);
  NL::reject_parameters_of_other_variant<NamedParameters>(variant);
  const PointMap point_map = NP_helper::get_point_map(points, np);
  if(points.begin() == points.end())
    throw std::invalid_argument("nonlocal_position_smooth_point_set: empty point range");
  NL::Given_parameters given;
  given.k = NL::given_value<unsigned int>(np, NLnp::number_of_neighbors);
  given.iterations = choose_parameter(get_parameter(np, internal_np::number_of_iterations),
                                      Nonlocal_smoothing::default_number_of_iterations(variant));
  given.radius = CGAL::to_double(choose_parameter(get_parameter(np, internal_np::neighbor_radius),
                                                  typename Kernel::FT(0)));
  given.window = NL::given_value<unsigned int>(np, NLnp::peer_window_size);
  given.wide_k = NL::given_value<unsigned int>(np, NLnp::wide_fit_size);
  given.move_fraction = choose_parameter(get_parameter(np, NLnp::move_fraction), std::optional<double>());
  given.sheet_following = choose_parameter(get_parameter(np, NLnp::sheet_following),
                                           Nonlocal_smoothing::Sheet_following::FROM_DATA);
  NL::Paper_settings paper;
  paper.theta = choose_parameter(get_parameter(np, NLnp::similarity_threshold),
                                 Nonlocal_smoothing::default_similarity_threshold);
  paper.scheme = choose_parameter(get_parameter(np, NLnp::iteration_scheme),
                                  Nonlocal_smoothing::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES);
  paper.cap = choose_parameter(get_parameter(np, NLnp::maximum_similar_patches), std::size_t(0));
  paper.principal_axes = choose_parameter(get_parameter(np, NLnp::descriptor_frame),
                                          Nonlocal_smoothing::Descriptor_frame::PRINCIPAL_AXES)
                         == Nonlocal_smoothing::Descriptor_frame::PRINCIPAL_AXES;
  const Rpca rpca = choose_parameter<Rpca>(get_parameter(np, NLnp::rpca_traits));
  const std::function<bool(double)> callback = choose_parameter(get_parameter(np, internal_np::callback),
                                                                std::function<bool(double)>());
  NL::check_given_parameters(given, paper.theta, paper.scheme);

  // Normalised frame, then distinct positions: the pipelines see each position once (the improved
  // variant's in the order in which it visits them). A default K needs at least the paper's
  // table's K + 1 distinct points.
  NL::Normalized_frame frame(points.begin(), points.end(), point_map);
  NL::Distinct_positions distinct = NL::distinct_positions(frame.take_points());
  if(variant == Variant::IMPROVED)
    NL::sort_along_hilbert_curve(distinct);
  std::vector<Eigen::Vector3d> positions = std::move(distinct.points);
  const std::size_t n = positions.size();
  const unsigned int minimum_k = given.k ? *given.k : Nonlocal_smoothing::default_number_of_neighbors(n);
  NL::check_enough_points(minimum_k, n);
  const std::size_t largest_n = std::size_t((std::numeric_limits<NL::Index>::max)());

  Nonlocal_smoothing::Statistics stats;
  stats.variant = variant;
  stats.number_of_points = std::size_t(std::distance(points.begin(), points.end()));
  stats.number_of_distinct_points = n;
  stats.bounding_box_diagonal = frame.diagonal();
  bool done = false;
  std::vector<float> leverage; // the improved variant's first fits' leverages, for the risk estimate
  NL::Choices_from_data readings;
  if(variant == Variant::PAPER)
  {
    paper.k = given.k ? *given.k : minimum_k;
    NL::check_parameter_values(paper.k, minimum_k, n, largest_n, given.iterations, given.radius, paper.theta,
                               paper.scheme, given.window.value_or(Nonlocal_smoothing::default_peer_window_size(paper.k)));
    paper.radius = frame.to_normalized_length(given.radius);
    paper.iterations = given.iterations;
    stats.number_of_neighbors = paper.k;
    stats.similarity_threshold = paper.theta;
    NL::Progress<ConcurrencyTag> progress(callback, std::size_t(given.iterations) * NL::paper_progress_units * n);
    done = NL::paper_pipeline<ConcurrencyTag>(positions, paper, rpca, progress, frame, stats);
    progress.finish();
  }
  else
  {
    // One KD-tree of the input serves the choices from the data and the first iteration.
    std::unique_ptr<const NL::Neighbor_index> index(new NL::Neighbor_index(positions));
    const NL::Improved_choice choice = NL::choose_improved_settings<ConcurrencyTag>(
      given, frame.to_normalized_length(given.radius), positions, *index, n);
    const NL::Improved_settings& improved = choice.settings;
    NL::check_parameter_values(improved.k, minimum_k, n, largest_n, given.iterations, given.radius, paper.theta,
                               paper.scheme, improved.window, given.wide_k.value_or(improved.wide_k));
    readings = choice.readings;
    NL::record_improved_choices(choice, stats);
    NL::Progress<ConcurrencyTag> progress(callback,
                                          std::size_t(given.iterations) * NL::improved_progress_units(improved) * n);
    done = NL::improved_pipeline<ConcurrencyTag>(positions, improved, progress, frame, stats, std::move(index),
                                                 &leverage);
    progress.finish();
  }

  if(!done)
  {
    stats.interrupted = true;
    stats.iterations_done = 0;
    stats.iterations.clear();
    return stats;
  }
  std::vector<float> squared_moves;
  stats.mean_displacement = NL::write_positions(points, point_map, frame, distinct, positions, readings.move_fraction,
                                                variant == Variant::IMPROVED ? &squared_moves : nullptr);
  if(variant == Variant::IMPROVED)
    NL::record_risk_estimate(NL::estimate_risk(squared_moves, leverage, readings.noise_sigma, readings.move_fraction),
                             frame, stats);
  return stats;
}

} // namespace CGAL

#endif // CGAL_NONLOCAL_POSITION_SMOOTH_POINT_SET_H
