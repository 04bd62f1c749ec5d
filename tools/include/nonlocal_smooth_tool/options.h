// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_OPTIONS_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_OPTIONS_H

#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nonlocal_smooth_tool {

// A mistake on the command line: the tool prints the message and exits with code 2.
using Usage_error = CGAL::Nonlocal_smoothing::support::Option_error;

enum class Ply_encoding { FOLLOW_INPUT, BINARY, ASCII };

struct Options
{
  std::string input;
  std::string output;

  // The algorithm's parameters and how to run it, shared with the benchmark programs.
  CGAL::Nonlocal_smoothing::support::Smoothing_options smoothing;

  // A run in tiles (PLY to PLY, streamed): core points per tile, or a memory budget in bytes.
  std::optional<std::size_t> tile_points;
  std::optional<std::uint64_t> max_memory_bytes;

  Ply_encoding ply_encoding = Ply_encoding::FOLLOW_INPUT;
  bool in_place = false;
  bool force = false;
  bool quiet = false;
  bool help = false;
  bool version = false;
};

// Throws Usage_error with a one-line message on any invalid argument.
Options parse_options(const std::vector<std::string>& args);

// `program` as the user types it: "nonlocal_smooth", "python3 -m cgal_nonlocal_smoothing".
std::string usage_text(const std::string& program = "nonlocal_smooth");
// `name` the program's name ("nonlocal_smooth", "cgal_nonlocal_smoothing").
std::string version_text(const std::string& name = "nonlocal_smooth");

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_OPTIONS_H
