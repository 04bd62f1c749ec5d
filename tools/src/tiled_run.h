// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_TILED_RUN_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_TILED_RUN_H

#include <nonlocal_smooth_tool/io.h>
#include <nonlocal_smooth_tool/progress.h>
#include <nonlocal_smooth_tool/smooth.h>

#include <functional>
#include <optional>
#include <string>

namespace nonlocal_smooth_tool {

struct Tiled_run_report
{
  CGAL::Nonlocal_smoothing::Statistics stats;
  std::size_t tile_points = 0;       // the most core points of a tile
  std::size_t largest_tile = 0;      // the most points of a tile with its halo
  double halo = 0.;                  // in the input's units
  std::vector<std::string> dropped;  // what the input holds besides x, y, z (not written)
};

// Smooths the PLY file `input` into the PLY file `output` one tile at a time, as
// CGAL::nonlocal_position_smooth_point_set_in_tiles() does in memory (bitwise the same result),
// without holding the cloud: the three steps of tile_files.h in a scratch directory next to
// `output`, removed however the run ends. Only x, y, z are written, in binary PLY if
// `binary_output` says so or, when it is empty, if the input is binary.
// Returns with stats.interrupted if `callback` stopped the run (nothing written). The output is
// written as write_file_atomically() writes it, recording its temporary file in `temporary_files`
// if given. Throws Io_error on
// unreadable input or a failed write, std::invalid_argument on a tile that cannot be smoothed or
// a request that cannot be met.
Tiled_run_report smooth_ply_in_tiles(const std::string& input, const std::string& output,
                                     const Smoothing_options& options, const Tile_request& request,
                                     std::optional<bool> binary_output, Progress_display& progress,
                                     const std::function<bool(double)>& callback,
                                     const std::function<bool()>& cancelled,
                                     Temporary_file_registry* temporary_files = nullptr);

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_TILED_RUN_H
