// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include <CGAL/Nonlocal_smoothing/support/io/tile_files.h>

#include <CGAL/IO/PLY.h>
#include <CGAL/IO/write_ply_points.h>
#include <CGAL/Nonlocal_smoothing/tiling.h>

#include <boost/range/counting_range.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {
namespace io {

namespace {

using Nonlocal_smoothing::Tiling;

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

Tiling::Point coordinates(const Point_3& p) { return Tiling::Point{{p.x(), p.y(), p.z()}}; }

[[noreturn]] void scratch_failure(const std::string& what)
{
  throw Io_error("scratch file: " + what);
}

// The positions assembled so far, read back in input order by CGAL's PLY writer (a readable property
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
        std::size_t tile_points, const Tile_settings_measure& measure)
{
  const std::size_t n = std::size_t(in.size());
  const Tiling cores(sample, stride, tile_points, 0.);
  const auto for_each_point = [&in](const auto& f) {
    in.for_each_point([&f](std::uint64_t, const Point_3& p) { f(coordinates(p)); });
  };
  const std::vector<Eigen::Vector3d> core = CGAL::Nonlocal_smoothing::internal::largest_core(for_each_point, cores);
  Cut c;
  c.largest_core = core.size();
  c.settings = measure(core, n);
  if(tile_points < 2 * std::size_t(c.settings.window + 1))
    throw std::invalid_argument("nonlocal_position_smooth_point_set_in_tiles: tile_points must be at least twice "
                                "the peer window + 1 (" + std::to_string(2 * std::size_t(c.settings.window + 1)) + ")");
  c.tiling = Tiling(sample, stride, tile_points, c.settings.halo);
  c.reach.assign(c.tiling.size(), 0);
  for_each_point([&c](const Tiling::Point& p) {
    c.tiling.for_each_tile_reaching(p, [&c](std::size_t t) { ++c.reach[t]; });
  });
  return c;
}

} // namespace

std::string tile_file(const std::string& dir, std::size_t t) { return dir + "/tile-" + std::to_string(t) + ".bin"; }
std::string result_file(const std::string& dir, std::size_t t) { return dir + "/result-" + std::to_string(t) + ".bin"; }

Tile_plan plan_tiles(const std::string& input, const std::string& dir, const Tile_request& request,
                     const Tile_settings_measure& measure)
{
  Tile_plan plan;
  const Ply_point_stream in(input);
  plan.points = in.size();
  plan.binary_input = in.binary();
  plan.dropped = in.other_contents();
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
    // The least budget: 10,000 points besides the program, rounded up to whole MiB.
    const std::uint64_t least = tiled_run_base_bytes + 10000 * tile_bytes_per_point;
    if(*request.max_memory_bytes <= least)
      throw std::invalid_argument("--max-memory: at least " + std::to_string((least >> 20) + 1) + " MiB are needed");
    budget_points = std::size_t((*request.max_memory_bytes - tiled_run_base_bytes) / tile_bytes_per_point);
  }
  std::size_t tile_points = request.tile_points ? *request.tile_points : budget_points / 2;
  Cut c = cut(in, sample, stride, tile_points, measure);
  std::size_t largest_reach = *std::max_element(c.reach.begin(), c.reach.end());
  for(int attempt = 0; !request.tile_points && largest_reach > budget_points && attempt < 8; ++attempt)
  {
    // Smaller than the largest core, so that the cut changes.
    tile_points = (std::min)(std::size_t(double(tile_points) * 0.95 * double(budget_points) / double(largest_reach)),
                             c.largest_core - 1);
    c = cut(in, sample, stride, tile_points, measure);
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
  std::vector<std::unique_ptr<std::ofstream>> files;
  for(std::size_t t = 0; t < tiling.size(); ++t)
  {
    files.push_back(std::make_unique<std::ofstream>(tile_file(dir, t), std::ios::binary));
    if(!*files.back())
      scratch_failure(std::strerror(errno));
  }
  in.for_each_point([&](std::uint64_t i, const Point_3& p) {
    const Tiling::Point q = coordinates(p);
    const std::size_t own = tiling.tile_of(q);
    tiling.for_each_tile_reaching(q, [&](std::size_t t) {
      const Tile_entry e{t == own ? (i | core_flag) : i, {p.x(), p.y(), p.z()}};
      files[t]->write(reinterpret_cast<const char*>(&e), sizeof(e));
    });
  });
  for(auto& f : files)
  {
    f->close();
    if(!*f)
      scratch_failure("write error");
  }
  plan.tile_points = tile_points;
  plan.settings = c.settings;
  plan.reach = c.reach;
  return plan;
}

void assemble_tiles(const std::string& dir, const Tile_plan& plan, const std::string& output, bool binary,
                    const std::function<bool()>& cancelled, Temporary_file_registry* registry)
{
  // The result files' positions at their input indices, then the output streamed from there.
  const std::string smoothed_path = dir + "/smoothed.bin";
  const int smoothed = ::open(smoothed_path.c_str(), O_RDWR | O_CREAT | O_TRUNC, 0600);
  if(smoothed < 0 || ::ftruncate(smoothed, off_t(plan.points) * 24) != 0)
    scratch_failure(std::strerror(errno));
  const std::unique_ptr<int, void (*)(int*)> close_smoothed(new int(smoothed), [](int* fd) { ::close(*fd); delete fd; });
  std::uint64_t written = 0;
  for(std::size_t t = 0; t < plan.tiles(); ++t)
  {
    std::ifstream in(result_file(dir, t), std::ios::binary);
    if(!in)
      scratch_failure("no result for tile " + std::to_string(t));
    Tile_entry e;
    while(in.read(reinterpret_cast<char*>(&e), sizeof(e)))
    {
      const std::uint64_t i = e.index & ~core_flag;
      if(i >= plan.points)
        scratch_failure("result of tile " + std::to_string(t) + " holds point " + std::to_string(i));
      if(::pwrite(smoothed, e.xyz, sizeof(e.xyz), off_t(i * 24)) != off_t(sizeof(e.xyz)))
        scratch_failure(std::strerror(errno));
      ++written;
    }
  }
  if(written != plan.points)
    scratch_failure("the tiles' results hold " + std::to_string(written) + " points, not " +
                    std::to_string(plan.points));

  write_file_atomically(output, [&](std::ostream& os) {
    const Smoothed_positions_map map(smoothed_path);
    if(!map.good())
      return false;
    CGAL::IO::set_mode(os, binary ? CGAL::IO::BINARY : CGAL::IO::ASCII);
    os.precision(17);
    return CGAL::IO::write_PLY_with_properties(os, boost::counting_range(std::uint64_t(0), plan.points),
                                               CGAL::IO::make_ply_point_writer(map)) && map.good();
  }, cancelled, registry);
}

} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL
