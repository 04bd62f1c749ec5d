// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_OPTIONS_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_OPTIONS_H

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nonlocal_smooth_tool {

// A mistake on the command line: the tool prints the message and exits with code 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

enum class Ply_encoding { FOLLOW_INPUT, BINARY, ASCII };

// Values the user did not give stay empty, so that the library's own defaults apply.
struct Options
{
  std::string input;
  std::string output;

  std::optional<std::size_t> neighbors;
  std::optional<double> threshold;
  std::optional<double> radius;
  std::optional<unsigned int> iterations;
  std::optional<int> scheme;                  // 1 or 2
  std::optional<std::size_t> max_similar;     // 0 = no cap

  // "default" = whatever the library defaults to; "paper" = the paper's choices; "improved" = the
  // sign-aware pipeline (oriented frames, height rings, normal-height update).
  std::optional<std::string> variant;        // empty = not given
  std::optional<std::string> descriptor;      // rpca | height-rings
  std::optional<std::string> frame;           // octant-flips | mst
  std::optional<std::string> update;          // canonical-mean | normal-height
  std::optional<std::string> descriptor_frame; // principal-axes | input-axes

  bool sequential = false;
  std::optional<unsigned int> threads;

  Ply_encoding ply_encoding = Ply_encoding::FOLLOW_INPUT;
  bool in_place = false;
  bool force = false;
  bool quiet = false;
  bool help = false;
  bool version = false;
};

// Throws Usage_error with a one-line message on any invalid argument.
Options parse_options(const std::vector<std::string>& args);

std::string usage_text();
std::string version_text();

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_OPTIONS_H
