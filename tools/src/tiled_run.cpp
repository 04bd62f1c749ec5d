// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "tiled_run.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <stdlib.h>

namespace nonlocal_smooth_tool {

namespace {

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

// A directory next to the output for the tiles' files, removed with its content however the run ends.
class Scratch_directory
{
public:
  explicit Scratch_directory(const std::string& output)
  {
    const std::filesystem::path out(output);
    const std::filesystem::path dir = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
    std::string pattern = (dir / ("." + out.filename().string() + ".nonlocal-tiles-XXXXXX")).string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if(::mkdtemp(buffer.data()) == nullptr)
      throw Io_error("cannot write " + in_quotes(output) + ": cannot create a scratch directory: " + std::strerror(errno));
    m_path = buffer.data();
  }
  ~Scratch_directory()
  {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
  }
  Scratch_directory(const Scratch_directory&) = delete;
  Scratch_directory& operator=(const Scratch_directory&) = delete;

  const std::string& path() const { return m_path; }

private:
  std::string m_path;
};

struct Tile_outcome
{
  bool interrupted = false;
  double displacement = 0.;  // summed over the core points
  CGAL::Nonlocal_smoothing::Statistics stats; // the tile's run
};

// Step 2 of tile_files.h for tile t: its tile file smoothed with the shared settings, its core
// points' results into its result file; the tile file is removed.
Tile_outcome smooth_tile_file(const std::string& dir, std::size_t t, const Tile_plan& plan,
                              const Smoothing_options& options, const std::function<bool(double)>& callback)
{
  std::vector<Tile_entry> entries(plan.reach[t]);
  {
    std::ifstream in(tile_file(dir, t), std::ios::binary);
    in.read(reinterpret_cast<char*>(entries.data()), std::streamsize(entries.size() * sizeof(Tile_entry)));
    if(!in)
      throw Io_error("scratch file: cannot read back tile " + std::to_string(t));
  }
  std::filesystem::remove(tile_file(dir, t));
  Point_vector points;
  points.reserve(entries.size());
  for(const Tile_entry& e : entries)
    points.emplace_back(e.xyz[0], e.xyz[1], e.xyz[2]);

  Smoothing_options tile_options = options;
  tile_options.neighbors = plan.settings.k;
  tile_options.peer_window = plan.settings.window;
  tile_options.wide_fit_size = plan.settings.wide_k;
  tile_options.move_fraction = plan.settings.move_fraction;
  tile_options.iterations = plan.settings.iterations;
  tile_options.sheet_following = plan.settings.sheet_fits ? CGAL::Nonlocal_smoothing::Sheet_following::ALWAYS
                                                          : CGAL::Nonlocal_smoothing::Sheet_following::NEVER;
  Tile_outcome outcome;
  try
  {
    outcome.stats = smooth(points, tile_options, callback);
    outcome.interrupted = outcome.stats.interrupted;
  }
  catch(const std::invalid_argument& e)
  {
    throw std::invalid_argument("tile " + std::to_string(t) + " (" + std::to_string(points.size()) +
                                " points with its halo): " + e.what());
  }
  if(outcome.interrupted)
    return outcome;

  std::ofstream out(result_file(dir, t), std::ios::binary);
  for(std::size_t j = 0; j < entries.size(); ++j)
  {
    Tile_entry& e = entries[j];
    if(!(e.index & core_flag))
      continue;
    const Point_3 original(e.xyz[0], e.xyz[1], e.xyz[2]);
    outcome.displacement += std::sqrt(CGAL::squared_distance(original, points[j]));
    e.xyz[0] = points[j].x();
    e.xyz[1] = points[j].y();
    e.xyz[2] = points[j].z();
    out.write(reinterpret_cast<const char*>(&e), sizeof(e));
  }
  out.close();
  if(!out)
    throw Io_error("scratch file: cannot write the result of tile " + std::to_string(t));
  return outcome;
}

} // namespace

Tiled_run_report smooth_ply_in_tiles(const std::string& input, const std::string& output,
                                     const Smoothing_options& options, const Tile_request& request,
                                     std::optional<bool> binary_output, Progress_display& progress,
                                     const std::function<bool(double)>& callback,
                                     const std::function<bool()>& cancelled,
                                     Temporary_file_registry* temporary_files)
{
  Tiled_run_report report;
  const Scratch_directory scratch(output);
  progress.begin("reading");
  const Tile_plan plan = plan_tiles(input, scratch.path(), request,
                                    [&options](const std::vector<Eigen::Vector3d>& core, std::size_t n) {
                                      return tile_settings(core, n, options);
                                    });
  progress.end();
  report.dropped = plan.dropped;

  std::size_t total = 0;
  for(std::size_t r : plan.reach)
    total += r;
  progress.begin("smoothing");
  std::size_t done = 0;
  double displacement = 0.;
  double sigma_sum = 0., before_sum = 0., after_sum = 0., full_sum = 0.;
  for(std::size_t t = 0; t < plan.tiles(); ++t)
  {
    const std::size_t size = plan.reach[t];
    const Tile_outcome outcome = smooth_tile_file(scratch.path(), t, plan, options, [&](double f) {
      return callback((double(done) + f * double(size)) / double(total));
    });
    if(outcome.interrupted)
    {
      progress.end(false);
      report.stats.interrupted = true;
      return report;
    }
    displacement += outcome.displacement;
    // The tiles' readings and risk estimates, weighted by their points (mean squares for the errors).
    const double w = double(size);
    sigma_sum += w * outcome.stats.noise_sigma;
    before_sum += w * outcome.stats.estimated_error_before * outcome.stats.estimated_error_before;
    after_sum += w * outcome.stats.estimated_error_after * outcome.stats.estimated_error_after;
    full_sum += w * outcome.stats.estimated_error_full_moves * outcome.stats.estimated_error_full_moves;
    done += size;
  }
  progress.end();

  progress.begin("writing");
  assemble_tiles(scratch.path(), plan, output, binary_output.value_or(plan.binary_input), cancelled, temporary_files);
  progress.end();

  const std::size_t n = std::size_t(plan.points);
  report.stats.number_of_points = n;
  report.stats.number_of_distinct_points = n;
  report.stats.number_of_neighbors = plan.settings.k;
  report.stats.peer_window_size = plan.settings.window;
  report.stats.sheet_following_fits = plan.settings.sheet_fits;
  report.stats.wide_fit_size = plan.settings.wide_k;
  report.stats.move_fraction = plan.settings.move_fraction;
  if(done > 0)
  {
    const double all = double(done);
    report.stats.noise_sigma = sigma_sum / all;
    report.stats.estimated_error_before = std::sqrt(before_sum / all);
    report.stats.estimated_error_after = std::sqrt(after_sum / all);
    report.stats.estimated_error_full_moves = std::sqrt(full_sum / all);
  }
  report.stats.median_noise_excess = plan.settings.median_noise_excess;
  report.stats.iterations_done = plan.settings.iterations;
  report.stats.number_of_tiles = plan.tiles();
  report.stats.points_in_halos = total - n;
  report.stats.mean_displacement = displacement / double(n);
  report.tile_points = plan.tile_points;
  report.largest_tile = *std::max_element(plan.reach.begin(), plan.reach.end());
  report.halo = plan.settings.halo;
  return report;
}

} // namespace nonlocal_smooth_tool
