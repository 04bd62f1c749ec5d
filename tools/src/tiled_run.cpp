// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "tiled_run.h"

#include <CGAL/IO/PLY.h>
#include <CGAL/IO/write_ply_points.h>
#include <CGAL/Nonlocal_smoothing/internal/tile_settings.h>
#include <CGAL/Nonlocal_smoothing/tiling.h>

#include <boost/range/counting_range.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

namespace nonlocal_smooth_tool {

namespace {

using CGAL::Nonlocal_smoothing::Tiling;

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

Tiling::Point coordinates(const Point_3& p) { return Tiling::Point{{p.x(), p.y(), p.z()}}; }

// A point of a tile's file: its index in the input and its coordinates.
struct Tile_entry
{
  std::uint64_t index;
  double xyz[3];
};
static_assert(sizeof(Tile_entry) == 32, "tile files hold 32-byte entries");

// A directory next to the output for the tiles' files and the smoothed positions, removed with its
// content however the run ends.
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

  std::string file(const std::string& name) const { return m_path + "/" + name; }

private:
  std::string m_path;
};

std::string tile_file_name(std::size_t t) { return "tile-" + std::to_string(t) + ".bin"; }

[[noreturn]] void scratch_failure(const std::string& output, const std::string& what)
{
  throw Io_error("cannot write " + in_quotes(output) + ": scratch file: " + what);
}

// The positions written so far, read back in input order by CGAL's PLY writer (a readable property
// map from the point index, reading the file forward).
class Smoothed_positions_map
{
public:
  typedef std::uint64_t key_type;
  typedef Point_3 value_type;
  typedef Point_3 reference;
  typedef boost::readable_property_map_tag category;

  explicit Smoothed_positions_map(const std::string& path)
    : m_in(std::make_shared<std::ifstream>(path, std::ios::binary)), m_next(std::make_shared<std::uint64_t>(0))
  {}
  bool good() const { return bool(*m_in); }

  friend Point_3 get(const Smoothed_positions_map& m, std::uint64_t i)
  {
    if(i != *m.m_next)
      m.m_in->seekg(std::streamoff(i * 24));
    double c[3] = {0., 0., 0.};
    m.m_in->read(reinterpret_cast<char*>(c), sizeof(c));
    *m.m_next = i + 1;
    return Point_3(c[0], c[1], c[2]);
  }

private:
  std::shared_ptr<std::ifstream> m_in;
  std::shared_ptr<std::uint64_t> m_next;
};

// The tiles of the stream with `tile_points` core points at most, the settings measured on the
// largest core, and the number of points of each tile with its halo: what
// CGAL::nonlocal_position_smooth_point_set_in_tiles() computes on the points in memory.
struct Cut
{
  Tiling tiling;
  Tile_settings settings;
  std::vector<std::size_t> reach;
  std::size_t largest_core = 0;
};

Cut cut(const Ply_point_stream& in, const std::vector<Tiling::Point>& sample, std::size_t stride,
        std::size_t tile_points, const Smoothing_options& options)
{
  const std::size_t n = std::size_t(in.size());
  const Tiling cores(sample, stride, tile_points, 0.);
  const auto for_each_point = [&in](const auto& f) {
    in.for_each_point([&f](std::uint64_t, const Point_3& p) { f(coordinates(p)); });
  };
  const std::vector<Eigen::Vector3d> core = CGAL::Nonlocal_smoothing::internal::largest_core(for_each_point, cores);
  Cut c;
  c.largest_core = core.size();
  c.settings = tile_settings(core, n, options);
  if(tile_points < 2 * std::size_t(c.settings.window + 1))
    throw std::invalid_argument("nonlocal_position_smooth_point_set_in_tiles: tile_points must be at least twice "
                                "the peer window + 1 (" + std::to_string(2 * std::size_t(c.settings.window + 1)) + ")");
  c.tiling = Tiling(sample, stride, tile_points, c.settings.halo);
  c.reach.assign(c.tiling.size(), 0);
  in.for_each_point([&](std::uint64_t, const Point_3& p) {
    c.tiling.for_each_tile_reaching(coordinates(p), [&c](std::size_t t) { ++c.reach[t]; });
  });
  return c;
}

} // namespace

Tiled_run_report smooth_ply_in_tiles(const std::string& input, const std::string& output,
                                     const Smoothing_options& options, const Tile_request& request,
                                     std::optional<bool> binary_output, Progress_reporter& progress,
                                     const std::function<bool(double)>& callback,
                                     const std::function<bool()>& cancelled)
{
  Tiled_run_report report;
  progress.begin("reading");
  const Ply_point_stream in(input);
  report.dropped = in.other_contents();
  const std::size_t n = std::size_t(in.size());
  if(n == 0)
    throw Io_error("INPUT " + in_quotes(input) + " has no points");

  // The sample the tiles are cut from, as the library takes it.
  const std::size_t stride = Tiling::sample_stride(n);
  std::vector<Tiling::Point> sample;
  in.for_each_point([&](std::uint64_t i, const Point_3& p) {
    if(i % stride == 0)
      sample.push_back(coordinates(p));
  });

  // With a budget, the largest tile with its halo must fit: the halos are known only once the tiles
  // are cut, so cut smaller until they do.
  std::size_t budget_points = 0;
  if(request.max_memory_bytes)
  {
    if(*request.max_memory_bytes <= tiled_run_base_bytes + 10000 * tile_bytes_per_point)
      throw std::invalid_argument("--max-memory: at least " +
                                  std::to_string((tiled_run_base_bytes + 10000 * tile_bytes_per_point) >> 20) +
                                  " MiB are needed");
    budget_points = std::size_t((*request.max_memory_bytes - tiled_run_base_bytes) / tile_bytes_per_point);
  }
  std::size_t tile_points = request.tile_points ? *request.tile_points : budget_points / 2;
  Cut c = cut(in, sample, stride, tile_points, options);
  std::size_t largest_reach = *std::max_element(c.reach.begin(), c.reach.end());
  for(int attempt = 0; !request.tile_points && largest_reach > budget_points && attempt < 8; ++attempt)
  {
    // Smaller than the largest core, so that the cut changes.
    tile_points = (std::min)(std::size_t(double(tile_points) * 0.95 * double(budget_points) / double(largest_reach)),
                             c.largest_core - 1);
    c = cut(in, sample, stride, tile_points, options);
    largest_reach = *std::max_element(c.reach.begin(), c.reach.end());
  }
  if(!request.tile_points && largest_reach > budget_points)
    throw std::invalid_argument("--max-memory: the halos of the tiles do not fit in the budget (" +
                                std::to_string(largest_reach) + " points in the largest tile, " +
                                std::to_string(budget_points) + " fit)");
  std::vector<Tiling::Point>().swap(sample);
  const Tiling& tiling = c.tiling;
  if(tiling.size() > 4096)
    throw std::invalid_argument("--tile-points: " + std::to_string(tiling.size()) + " tiles, more than 4096; "
                                "use larger tiles");

  // The tiles' points into their files, in input order.
  const Scratch_directory scratch(output);
  {
    std::vector<std::unique_ptr<std::ofstream>> files;
    for(std::size_t t = 0; t < tiling.size(); ++t)
    {
      files.push_back(std::make_unique<std::ofstream>(scratch.file(tile_file_name(t)), std::ios::binary));
      if(!*files.back())
        scratch_failure(output, std::strerror(errno));
    }
    in.for_each_point([&](std::uint64_t i, const Point_3& p) {
      const Tile_entry e{i, {p.x(), p.y(), p.z()}};
      tiling.for_each_tile_reaching(coordinates(p), [&](std::size_t t) {
        files[t]->write(reinterpret_cast<const char*>(&e), sizeof(e));
      });
    });
    for(auto& f : files)
    {
      f->close();
      if(!*f)
        scratch_failure(output, "write error");
    }
  }
  progress.end();

  // Each tile smoothed from its file; its core points' results go to their places in `smoothed`.
  const std::string smoothed_path = scratch.file("smoothed.bin");
  const int smoothed = ::open(smoothed_path.c_str(), O_RDWR | O_CREAT | O_TRUNC, 0600);
  if(smoothed < 0 || ::ftruncate(smoothed, off_t(n) * 24) != 0)
    scratch_failure(output, std::strerror(errno));
  const std::unique_ptr<int, void (*)(int*)> close_smoothed(new int(smoothed), [](int* fd) { ::close(*fd); delete fd; });

  std::size_t total = 0;
  for(std::size_t r : c.reach)
    total += r;
  Smoothing_options tile_options = options;
  tile_options.neighbors = c.settings.k;
  tile_options.peer_window = c.settings.window;
  tile_options.iterations = c.settings.iterations;

  progress.begin("smoothing");
  std::size_t done = 0;
  double sum_move = 0.;
  for(std::size_t t = 0; t < tiling.size(); ++t)
  {
    // The tile's points, their input indices, and whether they are in the core.
    Point_vector points;
    std::vector<std::uint64_t> index;
    std::vector<bool> in_core;
    {
      std::vector<Tile_entry> entries(c.reach[t]);
      const std::string path = scratch.file(tile_file_name(t));
      std::ifstream tile_in(path, std::ios::binary);
      tile_in.read(reinterpret_cast<char*>(entries.data()), std::streamsize(entries.size() * sizeof(Tile_entry)));
      if(!tile_in)
        scratch_failure(output, "cannot read back " + tile_file_name(t));
      tile_in.close();
      std::filesystem::remove(path);
      points.reserve(entries.size());
      index.reserve(entries.size());
      in_core.reserve(entries.size());
      for(const Tile_entry& e : entries)
      {
        points.emplace_back(e.xyz[0], e.xyz[1], e.xyz[2]);
        index.push_back(e.index);
        in_core.push_back(tiling.tile_of(coordinates(points.back())) == t);
      }
    }
    const Point_vector original = [&] {
      Point_vector core;
      for(std::size_t j = 0; j < points.size(); ++j)
        if(in_core[j])
          core.push_back(points[j]);
      return core;
    }();

    std::function<bool(double)> tile_callback = [&, size = points.size()](double f) {
      return callback((double(done) + f * double(size)) / double(total));
    };
    CGAL::Nonlocal_smoothing::Statistics ts;
    try
    {
      ts = smooth(points, tile_options, tile_callback);
    }
    catch(const std::invalid_argument& e)
    {
      throw std::invalid_argument("tile " + std::to_string(t) + " (" + std::to_string(points.size()) +
                                  " points with its halo): " + e.what());
    }
    if(ts.interrupted)
    {
      progress.end(false);
      report.stats.interrupted = true;
      return report;
    }
    for(std::size_t j = 0, c_j = 0; j < points.size(); ++j)
    {
      if(!in_core[j])
        continue;
      const double xyz[3] = {points[j].x(), points[j].y(), points[j].z()};
      if(::pwrite(smoothed, xyz, sizeof(xyz), off_t(index[j] * 24)) != off_t(sizeof(xyz)))
        scratch_failure(output, std::strerror(errno));
      sum_move += std::sqrt(CGAL::squared_distance(original[c_j++], points[j]));
    }
    done += points.size();
  }
  progress.end();

  progress.begin("writing");
  write_file_atomically(output, [&](std::ostream& os) {
    const Smoothed_positions_map map(smoothed_path);
    if(!map.good())
      return false;
    CGAL::IO::set_mode(os, binary_output.value_or(in.binary()) ? CGAL::IO::BINARY : CGAL::IO::ASCII);
    os.precision(17);
    return CGAL::IO::write_PLY_with_properties(os, boost::counting_range(std::uint64_t(0), std::uint64_t(n)),
                                               CGAL::IO::make_ply_point_writer(map)) && map.good();
  }, cancelled);
  progress.end();

  report.stats.number_of_points = n;
  report.stats.number_of_distinct_points = n;
  report.stats.number_of_neighbors = c.settings.k;
  report.stats.peer_window_size = c.settings.window;
  report.stats.iterations_done = c.settings.iterations;
  report.stats.number_of_tiles = tiling.size();
  report.stats.points_in_halos = total - n;
  report.stats.mean_displacement = sum_move / double(n);
  report.tile_points = tile_points;
  report.largest_tile = *std::max_element(c.reach.begin(), c.reach.end());
  report.halo = c.settings.halo;
  return report;
}

} // namespace nonlocal_smooth_tool
