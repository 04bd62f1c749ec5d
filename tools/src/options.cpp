// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include <nonlocal_smooth_tool/options.h>

#include <CGAL/version.h>

#include <sstream>

#ifndef NONLOCAL_SMOOTH_VERSION
#define NONLOCAL_SMOOTH_VERSION "unknown"
#endif

namespace nonlocal_smooth_tool {

namespace po = boost::program_options;
namespace S = CGAL::Nonlocal_smoothing::support;

namespace {

// The tool's own options, after the algorithm's (shared with the benchmarks).
po::options_description output_options()
{
  po::options_description d("Output");
  d.add_options()
    ("binary", "binary PLY OUTPUT (the default unless the input is ASCII PLY)")
    ("ascii", "ASCII PLY OUTPUT (the default if the input is ASCII PLY)")
    ("force", "overwrite OUTPUT if it exists (never the input)")
    ("in-place", "replace INPUT by the result (OUTPUT omitted or equal to INPUT)")
    ("quiet,q", "no progress and no summary, only errors")
    ("help,h", "this help")
    ("version,V", "version");
  return d;
}

// A run in tiles, for clouds larger than memory.
po::options_description tile_options()
{
  po::options_description d("Clouds larger than memory (PLY input and output, improved variant)");
  d.add_options()
    ("tile-points", po::value<std::string>()->value_name("N"),
     "smooth in spatial tiles of at most N points, each read with a halo as wide as the filter's "
     "reach, streaming the input and the output (x, y, z only are written)")
    ("max-memory", po::value<std::string>()->value_name("MIB"),
     "smooth in tiles small enough that the tool's memory stays under MIB mebibytes");
  return d;
}

const po::options_description& all_options()
{
  static const po::options_description all = [] {
    po::options_description d;
    d.add(S::common_smoothing_options())
      .add(S::improved_variant_options())
      .add(S::paper_variant_options())
      .add(S::execution_options())
      .add(tile_options())
      .add(output_options());
    return d;
  }();
  return all;
}

} // namespace

std::string version_text(const std::string& name)
{
  return name + " " + NONLOCAL_SMOOTH_VERSION + " (CGAL Non-local Smoothing; CGAL " +
         CGAL_STR(CGAL_VERSION) + ")";
}

std::string usage_text(const std::string& program)
{
  std::ostringstream s;
  s << "Usage: " << program << " INPUT OUTPUT [options]\n"
    << "       " << program << " INPUT --in-place [options]\n";
  s << R"(
Removes noise from a point cloud, keeping sharp features, with
CGAL::nonlocal_position_smooth_point_set().
The default, improved, algorithm fits each point's patch of K nearest neighbours
in its principal frame (frames oriented consistently over the cloud by a minimum
spanning tree), compares it with peer patches from a window of nearby points by
sign-aware height-ring descriptors, and moves the point along its normal by the
patch's fit corrected by the similarity-weighted mean residual of its peers; the
noise level is estimated from the data, so there is no threshold to set.
--variant paper selects the filter of "Rethinking point cloud filtering: a
non-local position based approach": similar patches anywhere in the cloud, found
by RPCA descriptors within a threshold theta, aligned by octant flips and
averaged in canonical frames.

Formats (by extension, any letter case): .ply (ASCII or binary), .xyz, .pwn, .off,
read and written by CGAL. PLY keeps every per-point property; XYZ, PWN and OFF keep
normals. What the output cannot hold is named in a warning.
Options not given take the library's defaults, printed in the summary; an option
of the other variant is an error.
)" << all_options() << R"(
The output is written to a temporary file next to OUTPUT and renamed at the end,
so an error or Ctrl-C never leaves a partial file.
Exit codes: 0 success, 1 runtime error (unreadable/invalid input, write failure),
2 usage error, 130 interrupted.
)";
  // Boost pads wrapped description lines with a blank: drop trailing blanks.
  std::string text;
  std::string line;
  std::istringstream lines(s.str());
  while(std::getline(lines, line))
    text += line.erase(line.find_last_not_of(' ') + 1) + "\n";
  return text;
}

Options parse_options(const std::vector<std::string>& args)
{
  const S::Command_line command_line = S::parse_command_line(args, all_options());
  Options o;
  o.smoothing = command_line.smoothing;
  for(const S::Command_line::Option& option : command_line.others)
  {
    if(option.name == "binary" || option.name == "ascii")
    {
      const Ply_encoding e = option.name == "binary" ? Ply_encoding::BINARY : Ply_encoding::ASCII;
      if(o.ply_encoding != Ply_encoding::FOLLOW_INPUT && o.ply_encoding != e)
        throw Usage_error("--binary and --ascii exclude each other");
      o.ply_encoding = e;
    }
    else if(option.name == "tile-points")
      o.tile_points = std::size_t(S::parse_unsigned(option.written, option.value, 2, std::uint64_t(1) << 32));
    else if(option.name == "max-memory")
      o.max_memory_bytes = std::uint64_t(S::parse_unsigned(option.written, option.value, 1, std::uint64_t(1) << 30)) << 20;
    else if(option.name == "force")
      o.force = true;
    else if(option.name == "in-place")
      o.in_place = true;
    else if(option.name == "quiet")
      o.quiet = true;
    else if(option.name == "help")
      o.help = true;
    else if(option.name == "version")
      o.version = true;
  }

  if(o.help || o.version)
    return o;
  S::check_smoothing_options(o.smoothing);
  if(o.tile_points && o.max_memory_bytes)
    throw Usage_error("--tile-points and --max-memory exclude each other");
  if((o.tile_points || o.max_memory_bytes) && o.smoothing.chosen_variant() == CGAL::Nonlocal_smoothing::Variant::PAPER)
    throw Usage_error(std::string(o.tile_points ? "--tile-points" : "--max-memory") +
                      ": the paper's variant searches similar patches over the whole cloud and cannot run in tiles");
  if(o.in_place && o.force)
    throw Usage_error("--in-place and --force exclude each other");

  const std::vector<std::string>& positional = command_line.positional;
  if(positional.empty())
    throw Usage_error("missing INPUT and OUTPUT (see --help)");
  if(positional.size() > 2)
    throw Usage_error("too many arguments: '" + positional[2] + "' (see --help)");
  o.input = positional[0];
  if(positional.size() == 2)
    o.output = positional[1];
  else if(o.in_place)
    o.output = o.input;
  else
    throw Usage_error("missing OUTPUT (or --in-place to replace INPUT)");
  return o;
}

} // namespace nonlocal_smooth_tool
