// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_TILED_RUN_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_TILED_RUN_H

#include "progress.h"
#include "smooth.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace nonlocal_smooth_tool {

// How to cut the cloud: a number of points per tile, or a memory budget from which it follows.
struct Tile_request
{
  std::optional<std::size_t> tile_points;
  std::optional<std::uint64_t> max_memory_bytes;
};

struct Tiled_run_report
{
  CGAL::Nonlocal_smoothing::Statistics stats;
  std::size_t tile_points = 0;       // the most core points of a tile
  std::size_t largest_tile = 0;      // the most points of a tile with its halo
  double halo = 0.;                  // in the input's units
  std::vector<std::string> dropped;  // what the input holds besides x, y, z (not written)
};

// The memory a tile needs per point (halo included): the call's state (about 720 bytes a point,
// measured by benchmark/run_scan_speed.sh), the tile's points and indices (33 bytes), and a margin.
constexpr std::uint64_t tile_bytes_per_point = 800;
// What the tool holds besides the tile: the program and its libraries (the sample the tiles are
// cut from, at most 2^20 points, is freed before the tiles run).
constexpr std::uint64_t tiled_run_base_bytes = std::uint64_t(64) << 20;

// Smooths the PLY file `input` into the PLY file `output` one tile at a time, as
// CGAL::nonlocal_position_smooth_point_set_in_tiles() does in memory (bitwise the same result),
// without holding the cloud: the input is streamed several times (sample, tile sizes, the tiles'
// points into files of a scratch directory next to `output`), each tile is smoothed from its file,
// its core points' results go into a scratch file at their input positions, and the output is
// streamed from there, written as write_file_atomically() does. Only x, y, z are written, in
// binary PLY if `binary_output` says so or, when it is empty, if the input is binary.
// With a memory budget, the tiles are made smaller until the largest one, halo included, fits.
// Returns with stats.interrupted if `callback` stopped the run (nothing written). Throws Io_error on
// unreadable input or a failed write, std::invalid_argument on a tile that cannot be smoothed or
// a request that cannot be met.
Tiled_run_report smooth_ply_in_tiles(const std::string& input, const std::string& output,
                                     const Smoothing_options& options, const Tile_request& request,
                                     std::optional<bool> binary_output, Progress_reporter& progress,
                                     const std::function<bool(double)>& callback,
                                     const std::function<bool()>& cancelled);

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_TILED_RUN_H
