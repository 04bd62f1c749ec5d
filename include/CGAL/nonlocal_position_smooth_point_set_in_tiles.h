// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_POSITION_SMOOTH_POINT_SET_IN_TILES_H
#define CGAL_NONLOCAL_POSITION_SMOOTH_POINT_SET_IN_TILES_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/nonlocal_position_smooth_point_set.h>
#include <CGAL/Nonlocal_smoothing/tiling.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/default_settings.h>
#include <CGAL/Nonlocal_smoothing/internal/common/distinct_positions.h>
#include <CGAL/Nonlocal_smoothing/internal/common/normalized_frame.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>
#include <CGAL/Nonlocal_smoothing/internal/common/tile_settings.h>

#include <algorithm>
#include <optional>
#include <cmath>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {

/// \cond SKIP_IN_MANUAL
namespace Nonlocal_smoothing {
namespace internal {

template <typename Point>
Tiling::Point tiling_point(const Point& p)
{
  return Tiling::Point{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

// The named parameters of one tile's run: the settings shared by all tiles, and `callback`.
inline auto tile_parameters(const Tile_settings& s, double radius, const std::function<bool(double)>& callback)
{
  return CGAL::Nonlocal_smoothing::parameters::combine(
           CGAL::parameters::number_of_iterations(s.iterations).neighbor_radius(radius).callback(callback),
           CGAL::Nonlocal_smoothing::parameters::number_of_neighbors(s.k),
           CGAL::Nonlocal_smoothing::parameters::peer_window_size(s.window),
           CGAL::Nonlocal_smoothing::parameters::wide_fit_size(s.wide_k),
           CGAL::Nonlocal_smoothing::parameters::move_fraction(s.move_fraction),
           CGAL::Nonlocal_smoothing::parameters::sheet_following(s.sheet_fits ? Sheet_following::ALWAYS
                                                                             : Sheet_following::NEVER));
}

// Smooths one tile (its core and halo points, in input order) with the shared settings; the error
// of a tile that cannot be smoothed names the tile.
template <typename ConcurrencyTag, typename Point>
CGAL::Nonlocal_smoothing::Statistics
smooth_tile(std::vector<Point>& tile, std::size_t t, const Tile_settings& s, double radius,
            const std::function<bool(double)>& callback)
{
  try
  {
    return CGAL::nonlocal_position_smooth_point_set<ConcurrencyTag>(tile, tile_parameters(s, radius, callback));
  }
  catch(const std::invalid_argument& e)
  {
    throw std::invalid_argument("tile " + std::to_string(t) + " (" + std::to_string(tile.size()) +
                                " points with its halo): " + e.what());
  }
}

// The 99th percentile of the distance from a point of `index` to its `k`-th nearest neighbour, over
// at most 4096 points taken at a regular stride.
inline double neighbor_radius_quantile(const Neighbor_index& index, const std::vector<Eigen::Vector3d>& positions,
                                       unsigned int k)
{
  const std::size_t n = positions.size();
  const unsigned int kk = (unsigned int)((std::min<std::size_t>)(k, n));
  const std::size_t stride = (std::max<std::size_t>)(1, n / 4096);
  std::vector<Index> row(kk);
  std::vector<double> radii;
  for(std::size_t i = 0; i < n; i += stride)
  {
    const Index m = index.query(Index(i), kk, 0., row.data());
    double r = 0.;
    for(Index j = 0; j < m; ++j)
      r = (std::max)(r, (positions[row[j]] - positions[i]).norm());
    radii.push_back(r);
  }
  const std::size_t q = (radii.size() * 99) / 100;
  std::nth_element(radii.begin(), radii.begin() + std::ptrdiff_t(q), radii.end());
  return radii[q];
}

// The settings of a run in tiles of a cloud of `n` points, measured on `sample` (the core points of
// one tile, in the input's units): whether the fits follow the sheets, the fraction of the moves
// applied and the improved variant's default K from its pilot on that tile (as the public function
// measures them on the whole cloud, with the paper's table for n points), the default window 5K, the wide fits' patch as given or as
// the public function chooses it for that K (sheet fits, no `radius`), and the halo of
// `tile_halo_width()` at the measured window and patch radii (the wide patch's, where there is one).
// `k` or `window` 0 means the default, an empty `move_fraction` the one from the data (a given one
// is checked by the caller).
template <typename ConcurrencyTag>
Tile_settings measure_tile_settings(const std::vector<Eigen::Vector3d>& sample, std::size_t n, unsigned int k,
                                    unsigned int window, unsigned int iterations,
                                    Sheet_following sheet_following = Sheet_following::FROM_DATA,
                                    double radius = 0., std::optional<unsigned int> wide_k = std::nullopt,
                                    std::optional<double> move_fraction = std::nullopt)
{
  Normalized_frame frame(sample.begin(), sample.end(), CGAL::Identity_property_map<Eigen::Vector3d>());
  const std::vector<Eigen::Vector3d> positions = distinct_positions(frame.take_points()).points;
  const Neighbor_index index(positions);
  Given_parameters given;
  given.k = k != 0 ? std::optional<unsigned int>(k) : std::nullopt;
  given.window = window != 0 ? std::optional<unsigned int>(window) : std::nullopt;
  given.wide_k = wide_k;
  given.move_fraction = move_fraction;
  given.sheet_following = sheet_following;
  given.iterations = iterations;
  const Improved_choice choice =
    choose_improved_settings<ConcurrencyTag>(given, frame.to_normalized_length(radius), positions, index, n);
  Tile_settings s;
  s.sheet_fits = choice.readings.sheet_fits;
  s.move_fraction = choice.readings.move_fraction;
  s.median_noise_excess = choice.readings.median_excess;
  s.k = choice.settings.k;
  s.window = choice.settings.window;
  s.wide_k = wide_k ? *wide_k : choice.settings.wide_k;
  s.iterations = iterations;
  s.window_radius = frame.to_input_length(neighbor_radius_quantile(index, positions, s.window));
  s.patch_radius = frame.to_input_length(neighbor_radius_quantile(index, positions, (std::max)(s.k, s.wide_k)));
  s.halo = tile_halo_width(s.window_radius, s.patch_radius, s.iterations);
  return s;
}

} // namespace internal
} // namespace Nonlocal_smoothing
/// \endcond

/**
   \ingroup PkgNonlocalSmoothingRef

   Smooths `points` as `nonlocal_position_smooth_point_set()` with the improved variant does, one
   spatial tile at a time, so that the working memory is that of one tile (at most `tile_points`
   points and its halo) instead of the whole cloud's; the points themselves stay where they are.

   The tiles are those of `CGAL::Nonlocal_smoothing::Tiling` on the points, with halos as wide as
   the filter's reach: `iterations` times the radius of the peer window plus the radius of a patch,
   both the 99th percentile measured on the tile with the most points (the width is reported, in
   the input's units, by the tool). Every tile is smoothed with the same \f$K\f$, peer window and iterations: the
   ones given, or \f$K\f$ measured by the pilot on the tile with the most points (as the public
   function measures it on the whole cloud), the default window \f$5K\f$, and 2 iterations. Each
   tile's core points get the tile's result.

   A point sees the same neighbourhoods as in one run of the whole cloud with these parameters (every
   point whose window and nearby patches are no wider than those percentiles: about 99% of the
   points where the density is like that of the measured tile).
   The result is not bitwise that run's: the noise level, the median radius and the residual
   statistics are measured per tile, and the orientation of the frames propagates within each tile,
   so a core point may differ from the single run where these differ; the manual gives the measured
   differences. Sequential and parallel runs are bitwise identical, and so are this function and the
   tool's tiled run (`nonlocal_smooth --tile-points`) on the same points.

   \tparam ConcurrencyTag as for `nonlocal_position_smooth_point_set()`; the tiles run one after
                          the other, each in parallel.
   \param points input point range, modified in place
   \param tile_points the most points in a tile's core
   \param np the named parameters of `nonlocal_position_smooth_point_set()` that the improved
             variant reads: `point_map`, `geom_traits`, `number_of_neighbors`, `neighbor_radius`,
             `number_of_iterations`, `peer_window_size`, `sheet_following`, `wide_fit_size`, `move_fraction`,
             `callback` (called with the progress of the whole run; a `false` leaves every point
             unchanged).

   \returns the number of tiles and halo points, \f$K\f$, the window and the mean displacement;
            per-iteration statistics are those of the tiles and are not returned.

   \throws std::invalid_argument on the paper's variant (its similar patches are searched over the
           whole cloud, so it has no bounded reach), `tile_points` below twice the peer window + 1, a tile
           whose points cannot be smoothed (the message names it), and the errors of
           `nonlocal_position_smooth_point_set()`. The points are then left unchanged.
*/
template <typename ConcurrencyTag,
          typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Nonlocal_smoothing::Statistics
nonlocal_position_smooth_point_set_in_tiles(PointRange& points, std::size_t tile_points,
                                            const NamedParameters& np = parameters::default_values())
{
  namespace NL = Nonlocal_smoothing::internal;
  namespace NLnp = Nonlocal_smoothing::internal_np;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Nonlocal_smoothing::Tiling;
  using Nonlocal_smoothing::Variant;

  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Point_map PointMap;
  typedef typename NP_helper::Geom_traits Kernel;
  typedef typename Kernel::Point_3 Point;

  const std::string who = "nonlocal_position_smooth_point_set_in_tiles: ";
  const Variant variant = choose_parameter(get_parameter(np, NLnp::variant), Nonlocal_smoothing::default_variant);
  if(variant == Variant::PAPER)
    throw std::invalid_argument(who + "the paper's variant searches similar patches over the whole cloud "
                                      "and cannot run in tiles");
  NL::reject_parameters_of_other_variant<NamedParameters>(variant);
  const PointMap point_map = NP_helper::get_point_map(points, np);
  const unsigned int k = choose_parameter(get_parameter(np, NLnp::number_of_neighbors), 0u);
  const unsigned int window = choose_parameter(get_parameter(np, NLnp::peer_window_size), 0u);
  const Nonlocal_smoothing::Sheet_following sheet_following =
    choose_parameter(get_parameter(np, NLnp::sheet_following), Nonlocal_smoothing::Sheet_following::FROM_DATA);
  const unsigned int iterations = choose_parameter(get_parameter(np, internal_np::number_of_iterations),
                                                   Nonlocal_smoothing::default_number_of_iterations(variant));
  const double radius = CGAL::to_double(choose_parameter(get_parameter(np, internal_np::neighbor_radius),
                                                         typename Kernel::FT(0)));
  std::optional<unsigned int> wide_k;
  if(!parameters::is_default_parameter<NamedParameters, NLnp::wide_fit_size_t>::value)
    wide_k = choose_parameter(get_parameter(np, NLnp::wide_fit_size), 0u);
  const std::optional<double> move_fraction =
    choose_parameter(get_parameter(np, NLnp::move_fraction), std::optional<double>());
  NL::check_move_fraction(move_fraction);
  const std::function<bool(double)> callback = choose_parameter(get_parameter(np, internal_np::callback),
                                                                std::function<bool(double)>());

  std::vector<Tiling::Point> coords;
  for(auto it = points.begin(); it != points.end(); ++it)
  {
    coords.push_back(NL::tiling_point(get(point_map, *it)));
    for(double c : coords.back())
      if(!std::isfinite(c))
        throw std::invalid_argument(who + "point " + std::to_string(coords.size() - 1) +
                                    " has a non-finite coordinate");
  }
  const std::size_t n = coords.size();
  if(n == 0)
    throw std::invalid_argument(who + "empty point range");

  // The cores first; the halo width follows from the spacing measured on the largest core.
  const std::size_t stride = Tiling::sample_stride(n);
  std::vector<Tiling::Point> sample;
  for(std::size_t i = 0; i < n; i += stride)
    sample.push_back(coords[i]);
  const NL::Tile_settings settings = NL::measure_tile_settings<ConcurrencyTag>(
    NL::largest_core([&coords](const auto& f) { std::for_each(coords.begin(), coords.end(), f); },
                     Tiling(sample, stride, tile_points, 0.)),
    n, k, window, iterations, sheet_following, radius, wide_k, move_fraction);
  if(tile_points < 2 * std::size_t(settings.window + 1))
    throw std::invalid_argument(who + "tile_points must be at least twice the peer window + 1 (" +
                                std::to_string(2 * std::size_t(settings.window + 1)) + ")");
  const Tiling tiling(std::move(sample), stride, tile_points, settings.halo);

  // Progress: the points smoothed so far, halos included, against all of them.
  std::vector<std::size_t> reach(tiling.size(), 0);
  for(const Tiling::Point& p : coords)
    tiling.for_each_tile_reaching(p, [&reach](std::size_t t) { ++reach[t]; });
  std::size_t total = 0;
  for(std::size_t r : reach)
    total += r;

  Nonlocal_smoothing::Statistics stats;
  stats.variant = variant;
  stats.number_of_points = n;
  stats.number_of_neighbors = settings.k;
  stats.peer_window_size = settings.window;
  stats.sheet_following_fits = settings.sheet_fits;
  stats.wide_fit_size = settings.wide_k;
  stats.move_fraction = settings.move_fraction;
  stats.median_noise_excess = settings.median_noise_excess;
  stats.number_of_tiles = tiling.size();
  stats.points_in_halos = total - n;

  std::vector<Point> smoothed(n);
  std::vector<Point> tile;
  std::size_t done = 0;
  double sigma_sum = 0., before_sum = 0., after_sum = 0., full_sum = 0.;
  for(std::size_t t = 0; t < tiling.size(); ++t)
  {
    tile.clear();
    std::size_t i = 0;
    for(auto it = points.begin(); it != points.end(); ++it, ++i)
      if(tiling.reaches(t, coords[i]))
        tile.push_back(get(point_map, *it));
    std::function<bool(double)> tile_callback;
    if(callback)
      tile_callback = [&callback, done, total, size = tile.size()](double f) {
        return callback((double(done) + f * double(size)) / double(total));
      };
    const Nonlocal_smoothing::Statistics ts = NL::smooth_tile<ConcurrencyTag>(tile, t, settings, radius, tile_callback);
    if(ts.interrupted)
    {
      stats.interrupted = true;
      return stats;
    }
    // The tiles' noise readings and risk estimates, weighted by their points (mean squares for the errors).
    const double w = double(tile.size());
    sigma_sum += w * ts.noise_sigma;
    before_sum += w * ts.estimated_error_before * ts.estimated_error_before;
    after_sum += w * ts.estimated_error_after * ts.estimated_error_after;
    full_sum += w * ts.estimated_error_full_moves * ts.estimated_error_full_moves;
    std::size_t j = 0;
    i = 0;
    for(const Tiling::Point& p : coords)
    {
      if(tiling.reaches(t, p))
      {
        if(tiling.tile_of(p) == t)
          smoothed[i] = tile[j];
        ++j;
      }
      ++i;
    }
    done += tile.size();
  }

  double sum_move = 0.;
  std::size_t i = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i)
  {
    sum_move += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(point_map, *it), smoothed[i])));
    put(point_map, *it, smoothed[i]);
  }
  stats.iterations_done = settings.iterations;
  stats.mean_displacement = sum_move / double(n);
  if(done > 0)
  {
    const double all = double(done);
    stats.noise_sigma = sigma_sum / all;
    stats.estimated_error_before = std::sqrt(before_sum / all);
    stats.estimated_error_after = std::sqrt(after_sum / all);
    stats.estimated_error_full_moves = std::sqrt(full_sum / all);
  }
  return stats;
}

} // namespace CGAL

#endif // CGAL_NONLOCAL_POSITION_SMOOTH_POINT_SET_IN_TILES_H
