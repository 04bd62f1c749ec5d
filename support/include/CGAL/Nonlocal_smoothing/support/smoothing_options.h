// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Support code for tests, benchmarks and tools (not part of the installed package): the
// command-line options that map to the parameters of CGAL::nonlocal_position_smooth_point_set(),
// parsed with Boost.Program_options, shared by the nonlocal_smooth tool and the benchmark programs
// so that an option means the same thing, and is checked the same way, in all of them.

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_SMOOTHING_OPTIONS_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_SMOOTHING_OPTIONS_H

#include <CGAL/Nonlocal_smoothing/parameters.h>

#include <CGAL/number_utils.h>

#include <boost/program_options/options_description.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

// A bad option or value; the message names the option as the user wrote it.
struct Option_error : std::invalid_argument
{
  using std::invalid_argument::invalid_argument;
};

// What the user chose; options not given stay empty, so that the library's defaults apply.
struct Smoothing_options
{
  std::optional<Variant> variant;                    // empty: the library's default_variant
  std::optional<unsigned int> neighbors;             // K
  std::optional<double> radius;                      // input units, 0 = none
  std::optional<unsigned int> iterations;
  // The improved variant's.
  std::optional<unsigned int> peer_window;
  std::optional<Sheet_following> sheet_following;   // empty: chosen from the data
  std::optional<unsigned int> wide_fit_size;         // empty: the library's rule, 0 = no wide fits
  std::optional<double> move_fraction;               // empty: chosen from the data
  // The paper's.
  std::optional<double> threshold;
  std::optional<Iteration_scheme> scheme;
  std::optional<std::size_t> max_similar;            // 0 = no cap
  std::optional<Descriptor_frame> descriptor_frame;
  // How to run.
  bool sequential = false;
  std::optional<unsigned int> threads;

  // How each option given was written ("--theta", "-k", or a methods-file key), by its long name:
  // messages name an option the way the user knows it.
  std::map<std::string, std::string> written;

  Variant chosen_variant() const { return variant.value_or(default_variant); }
};

// The options, by group, for a program's option table and its --help; each option's long name is
// the key set_smoothing_option() takes. Common: --variant, -k/--neighbors, --radius, -n/--iterations.
boost::program_options::options_description common_smoothing_options();
// --peer-window, --sheet-fits, --wide-fit-size, --move-fraction.
boost::program_options::options_description improved_variant_options();
// --theta/--threshold, --scheme, --max-similar, --descriptor-frame.
boost::program_options::options_description paper_variant_options();
// --threads, --sequential.
boost::program_options::options_description execution_options();

// Sets the option of long name `name` (as in the tables above) from its text `value`; `written` is
// how the user wrote the option. False if `name` is not one of these options (nothing is set);
// throws Option_error on a bad value.
bool set_smoothing_option(Smoothing_options& o, const std::string& name, const std::string& written,
                          const std::string& value);

// The checks between options: an option of the other variant (the library would throw), --sequential
// with --threads, a peer window smaller than K, a wide patch not larger than K or given with a
// radius. Throws Option_error.
void check_smoothing_options(const Smoothing_options& o);

// A command line parsed against `description` by Boost.Program_options.
struct Command_line
{
  struct Option
  {
    std::string name;     // long name
    std::string written;  // as on the command line, e.g. "-q"
    std::string value;    // empty for a flag
  };
  Smoothing_options smoothing;    // the options set_smoothing_option() knows
  std::vector<Option> others;     // the other options, in command-line order
  std::vector<std::string> positional;
};

// Long and short forms, `--name=value` and `--name value`, grouped short flags, `--` ending the
// options; abbreviated long options are not accepted (a removed option would silently become
// another). A repeated option: the last one wins. Throws Option_error on an unknown option, a
// missing value, a value given to a flag or a bad value; check_smoothing_options() is left to the
// caller, which may have --help to answer first.
Command_line parse_command_line(const std::vector<std::string>& args,
                                const boost::program_options::options_description& description);

// Whole-text numbers in a range, for option values; messages "NAME: expected ..., got 'TEXT'".
unsigned long long parse_unsigned(const std::string& name, const std::string& text,
                                  unsigned long long min, unsigned long long max);
// Finite, >= min (or > min when !min_inclusive).
double parse_number(const std::string& name, const std::string& text, double min, bool min_inclusive);

// The names the options use: "improved" / "paper", "principal-axes" / "input-axes", "auto" /
// "always" / "never".
std::string variant_name(Variant v);
std::string sheet_following_name(Sheet_following s);
std::string descriptor_frame_name(Descriptor_frame f);

// The number of distinct positions of `points`: the library smooths each position once and takes its
// default K from this number, so a caller that needs the default K beforehand counts them the same
// way. A non-finite coordinate (which the library rejects) makes it count every point.
template <typename PointRange, typename PointMap>
std::size_t number_of_distinct_points(const PointRange& points, PointMap point_map)
{
  std::vector<std::array<double, 3> > xyz;
  for(const auto& item : points)
  {
    const auto& p = get(point_map, item);
    xyz.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    if(!std::isfinite(xyz.back()[0]) || !std::isfinite(xyz.back()[1]) || !std::isfinite(xyz.back()[2]))
      return std::size_t(std::distance(points.begin(), points.end()));
  }
  std::sort(xyz.begin(), xyz.end());
  return std::size_t(std::unique(xyz.begin(), xyz.end()) - xyz.begin());
}

// Limits the number of threads of parallel code (TBB) for its lifetime when `threads` is set;
// does nothing without TBB.
class Thread_limit
{
  struct Impl;
  std::unique_ptr<Impl> m_impl;
public:
  explicit Thread_limit(std::optional<unsigned int> threads);
  ~Thread_limit();
  Thread_limit(const Thread_limit&) = delete;
  Thread_limit& operator=(const Thread_limit&) = delete;
};

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_SMOOTHING_OPTIONS_H
