// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "options.h"

#include <CGAL/version.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#ifndef NONLOCAL_SMOOTH_VERSION
#define NONLOCAL_SMOOTH_VERSION "unknown"
#endif

namespace nonlocal_smooth_tool {
namespace {

[[noreturn]] void bad_value(const std::string& option, const std::string& expected, const std::string& got)
{
  throw Usage_error(option + ": expected " + expected + ", got '" + got + "'");
}

// strtoull accepts "-1" (wrapping around) and leading blanks; we do not.
unsigned long long parse_unsigned(const std::string& option, const std::string& text,
                                  unsigned long long min, unsigned long long max)
{
  std::ostringstream expected;
  expected << "an integer in [" << min << ", " << max << "]";
  if(text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    bad_value(option, expected.str(), text);
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if(errno == ERANGE || v < min || v > max)
    bad_value(option, expected.str(), text);
  return v;
}

double parse_double(const std::string& option, const std::string& text, double min, bool min_inclusive)
{
  const std::string expected = std::string("a number ") + (min_inclusive ? ">= " : "> ") +
                               (min == 0 ? "0" : std::to_string(min));
  if(text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
    bad_value(option, expected, text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if(*end != '\0' || errno == ERANGE || !std::isfinite(v) || v < min || (!min_inclusive && v == min))
    bad_value(option, expected, text);
  return v;
}

std::string parse_choice(const std::string& option, const std::string& text,
                         const std::vector<std::string>& choices)
{
  std::string list;
  for(const std::string& c : choices)
  {
    if(c == text)
      return c;
    list += (list.empty() ? "" : "|") + c;
  }
  bad_value(option, "one of " + list, text);
}

} // namespace

std::string version_text()
{
  return std::string("nonlocal_smooth ") + NONLOCAL_SMOOTH_VERSION + " (CGAL Non-local Smoothing; CGAL " +
         CGAL_STR(CGAL_VERSION) + ")";
}

std::string usage_text()
{
  return
R"(Usage: nonlocal_smooth INPUT OUTPUT [options]
       nonlocal_smooth INPUT --in-place [options]

Smooths a point cloud with the non-local filter of "Rethinking point cloud filtering"
(similar patches found by RPCA descriptors, averaged in canonical frames).
Formats (by extension, any letter case): .ply (ASCII or binary), .xyz, .pwn, .off.
Normals, colours and every other per-point property are kept with their point.

Algorithm (unset values take the library's defaults, printed in the summary):
  -k, --neighbors K        patch size K, number of nearest neighbours (integer >= 3)
      --threshold, --theta T
                           similarity threshold theta (> 0), in the frame where the
                           input's bounding-box diagonal is 1
      --radius R           also limit patches to radius R, input units (>= 0, 0 = none)
  -n, --iterations N       number of iterations (1..100)
      --scheme 1|2         1: search similar patches again at each iteration;
                           2: reuse the first iteration's similar patches
      --max-similar M      cap on similar patches per point (0 = no cap)
      --variant paper|improved|default
                           paper: the paper's descriptor, frames and update rule;
                           improved: height-ring descriptors, MST-oriented frames and
                           normal-height update; default: the library's defaults
      --descriptor rpca|height-rings
      --frame octant-flips|mst
      --update canonical-mean|normal-height
      --descriptor-frame principal-axes|input-axes
                           override one part of --variant paper or improved
Execution:
      --threads N          use at most N threads (>= 1)
      --sequential         run the sequential code path
Output:
      --binary, --ascii    PLY encoding of OUTPUT (default: as the input if it is PLY,
                           else binary)
      --force              overwrite OUTPUT if it exists (never the input)
      --in-place           replace INPUT by the result (OUTPUT omitted or equal to INPUT)
  -q, --quiet              no progress and no summary, only errors
  -h, --help               this help
  -V, --version            version

The output is written to a temporary file next to OUTPUT and renamed at the end,
so an error or Ctrl-C never leaves a partial file.
Exit codes: 0 success, 1 runtime error (unreadable/invalid input, write failure),
2 usage error, 130 interrupted.
)";
}

Options parse_options(const std::vector<std::string>& args)
{
  Options o;
  std::vector<std::string> positional;
  bool only_positional = false;

  // Options taking a value; the setter parses and stores it.
  using Setter = std::function<void(const std::string& name, const std::string& value)>;
  const std::map<std::string, Setter> with_value = {
    {"--neighbors", [&](auto& n, auto& v) { o.neighbors = parse_unsigned(n, v, 3, 100000); }},
    {"-k",          [&](auto& n, auto& v) { o.neighbors = parse_unsigned(n, v, 3, 100000); }},
    {"--threshold", [&](auto& n, auto& v) { o.threshold = parse_double(n, v, 0, false); }},
    {"--theta",     [&](auto& n, auto& v) { o.threshold = parse_double(n, v, 0, false); }},
    {"--radius",    [&](auto& n, auto& v) { o.radius = parse_double(n, v, 0, true); }},
    {"--iterations",[&](auto& n, auto& v) { o.iterations = static_cast<unsigned int>(parse_unsigned(n, v, 1, 100)); }},
    {"-n",          [&](auto& n, auto& v) { o.iterations = static_cast<unsigned int>(parse_unsigned(n, v, 1, 100)); }},
    {"--scheme",    [&](auto& n, auto& v) { o.scheme = static_cast<int>(parse_unsigned(n, v, 1, 2)); }},
    {"--max-similar",[&](auto& n, auto& v) {
       o.max_similar = parse_unsigned(n, v, 0, std::numeric_limits<std::size_t>::max()); }},
    {"--variant",   [&](auto& n, auto& v) { o.variant = parse_choice(n, v, {"paper", "improved", "default"}); }},
    {"--descriptor",[&](auto& n, auto& v) { o.descriptor = parse_choice(n, v, {"rpca", "height-rings"}); }},
    {"--frame",     [&](auto& n, auto& v) { o.frame = parse_choice(n, v, {"octant-flips", "mst"}); }},
    {"--update",    [&](auto& n, auto& v) { o.update = parse_choice(n, v, {"canonical-mean", "normal-height"}); }},
    {"--descriptor-frame", [&](auto& n, auto& v) {
       o.descriptor_frame = parse_choice(n, v, {"principal-axes", "input-axes"}); }},
    {"--threads",   [&](auto& n, auto& v) { o.threads = static_cast<unsigned int>(parse_unsigned(n, v, 1, 4096)); }},
  };
  const std::map<std::string, std::function<void()>> flags = {
    {"--sequential", [&] { o.sequential = true; }},
    {"--binary",     [&] {
       if(o.ply_encoding == Ply_encoding::ASCII) throw Usage_error("--binary and --ascii exclude each other");
       o.ply_encoding = Ply_encoding::BINARY; }},
    {"--ascii",      [&] {
       if(o.ply_encoding == Ply_encoding::BINARY) throw Usage_error("--binary and --ascii exclude each other");
       o.ply_encoding = Ply_encoding::ASCII; }},
    {"--force",      [&] { o.force = true; }},
    {"--in-place",   [&] { o.in_place = true; }},
    {"--quiet",      [&] { o.quiet = true; }},
    {"-q",           [&] { o.quiet = true; }},
    {"--help",       [&] { o.help = true; }},
    {"-h",           [&] { o.help = true; }},
    {"--version",    [&] { o.version = true; }},
    {"-V",           [&] { o.version = true; }},
  };

  for(std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if(only_positional || arg.empty() || arg[0] != '-' || arg == "-")
    {
      positional.push_back(arg);
      continue;
    }
    if(arg == "--")
    {
      only_positional = true;
      continue;
    }
    std::string name = arg, value;
    bool has_inline_value = false;
    const std::size_t eq = arg.find('=');
    if(arg.compare(0, 2, "--") == 0 && eq != std::string::npos)
    {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      has_inline_value = true;
    }
    if(auto f = flags.find(name); f != flags.end())
    {
      if(has_inline_value)
        throw Usage_error(name + " takes no value");
      f->second();
      continue;
    }
    auto s = with_value.find(name);
    if(s == with_value.end())
      throw Usage_error("unknown option '" + name + "' (see --help)");
    if(!has_inline_value)
    {
      if(i + 1 >= args.size())
        throw Usage_error(name + ": missing value");
      value = args[++i];
    }
    s->second(name, value);
  }

  if(o.help || o.version)
    return o;
  if(o.sequential && o.threads)
    throw Usage_error("--sequential and --threads exclude each other");
  if(o.in_place && o.force)
    throw Usage_error("--in-place and --force exclude each other");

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
