// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_TILE_FILES_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_TILE_FILES_H

#include <CGAL/Nonlocal_smoothing/support/io/point_set_io.h>

#include <CGAL/Nonlocal_smoothing/internal/common/tile_settings.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

// A run in tiles through files, in three steps that may run in different processes (the tool runs
// them in one; the Python package's smooth_tiled() runs the middle one as Dask tasks):
//  1. plan_tiles(): cuts a PLY file into tiles as CGAL::nonlocal_position_smooth_point_set_in_tiles()
//     does in memory, and writes each tile's points (core and halo) into its tile file;
//  2. for every tile, its tile file is smoothed into its result file (the core points);
//  3. assemble_tiles(): writes the output PLY from the result files.
// Tile file: entries of 32 bytes, in input order: the point's input index (bit 63 set for a core
// point) and its x, y, z as doubles, little-endian. Result file: the same entries for the core
// points only, in input order, with the smoothed coordinates.
namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {
namespace io {

struct Tile_entry
{
  std::uint64_t index;   // input index, with core_flag for a core point
  double xyz[3];
};
static_assert(sizeof(Tile_entry) == 32, "tile files hold 32-byte entries");
constexpr std::uint64_t core_flag = std::uint64_t(1) << 63;

std::string tile_file(const std::string& dir, std::size_t t);    // dir/tile-T.bin
std::string result_file(const std::string& dir, std::size_t t);  // dir/result-T.bin

// How to cut the cloud: a number of core points per tile, or a memory budget from which it follows.
struct Tile_request
{
  std::optional<std::size_t> tile_points;
  std::optional<std::uint64_t> max_memory_bytes;
};

// The memory a tile needs per point (halo included): the call's state (about 480 bytes a point
// with the default K at 100k and 1M points, measured by benchmark/run_scan_speed.sh), the tile's
// points and indices (33 bytes), and a margin of about 15%.
constexpr std::uint64_t tile_bytes_per_point = 600;
// What the tool holds besides the tile: the program and its libraries (the sample the tiles are
// cut from, at most 2^20 points, is freed before the tiles run).
constexpr std::uint64_t tiled_run_base_bytes = std::uint64_t(64) << 20;

using Tile_settings = CGAL::Nonlocal_smoothing::internal::Tile_settings;
// Measures the settings shared by the tiles of a cloud of `n` points on `core` (one tile's core
// points), as CGAL::nonlocal_position_smooth_point_set_in_tiles() does.
using Tile_settings_measure = std::function<Tile_settings(const std::vector<Eigen::Vector3d>& core, std::size_t n)>;

struct Tile_plan
{
  std::uint64_t points = 0;
  bool binary_input = false;
  std::vector<std::string> dropped;  // what the input holds besides x, y, z (not written)
  std::size_t tile_points = 0;       // the most core points of a tile
  Tile_settings settings;
  std::vector<std::size_t> reach;    // points of each tile with its halo
  std::size_t tiles() const { return reach.size(); }
};

// Step 1 into the existing directory `dir`. With a memory budget, the tiles are made smaller until
// the largest one, halo included, fits. Throws Io_error on unreadable input or a failed write,
// std::invalid_argument on a request that cannot be met (the message names the option).
Tile_plan plan_tiles(const std::string& input, const std::string& dir, const Tile_request& request,
                     const Tile_settings_measure& measure);

// Step 3: the result files of `plan` in `dir` into `output` (PLY with x, y, z as doubles, binary or
// ASCII), written as write_file_atomically() does. Throws Io_error if a result file is missing or
// incomplete.
void assemble_tiles(const std::string& dir, const Tile_plan& plan, const std::string& output, bool binary,
                    const std::function<bool()>& cancelled = {}, Temporary_file_registry* registry = nullptr);

} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_TILE_FILES_H
