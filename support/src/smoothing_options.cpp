// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>

#include <CGAL/Nonlocal_smoothing/internal/improved/wide_fit_rule.h>

#include <boost/program_options/errors.hpp>
#include <boost/program_options/parsers.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

namespace po = boost::program_options;

namespace {

constexpr unsigned long long max_neighbors = 100000;
constexpr unsigned long long max_peer_window = 1000000;
constexpr unsigned long long max_wide_fit_size = max_peer_window; // a wide patch is a window of points too
constexpr unsigned long long max_iterations = 100;
constexpr unsigned long long max_threads = 4096;

[[noreturn]] void bad_value(const std::string& name, const std::string& expected, const std::string& got)
{
  throw Option_error(name + ": expected " + expected + ", got '" + got + "'");
}

std::string parse_choice(const std::string& name, const std::string& text, const std::vector<std::string>& choices)
{
  std::string list;
  for(const std::string& c : choices)
  {
    if(c == text)
      return c;
    list += (list.empty() ? "" : "|") + c;
  }
  bad_value(name, "one of " + list, text);
}

std::string before_equal_sign(const std::string& s) { return s.substr(0, s.find('=')); }

// How the user wrote a parsed option: a long name as typed, a short one (possibly grouped, "-qk")
// as its own letter.
std::string written_name(const po::option& option, const po::options_description& description)
{
  const std::string token = option.original_tokens.empty() ? std::string() : option.original_tokens.front();
  if(token.compare(0, 2, "--") == 0)
    return before_equal_sign(token);
  if(const po::option_description* d = description.find_nothrow(option.string_key, false))
    return d->canonical_display_name(po::command_line_style::allow_dash_for_short);
  return option.string_key;
}

// Boost names the option of a syntax error by its long name; the user may have typed the short
// one, which Boost reports as the original token once the option name is cleared.
std::string written_name(po::error_with_option_name& e)
{
  const std::string long_name = e.get_option_name();
  e.set_option_name("");
  const std::string token = e.get_option_name();
  if(token.compare(0, 2, "--") == 0)
    return before_equal_sign(token);
  if(token.size() >= 2 && token[0] == '-')
    return std::string("-") + token.back(); // the last of grouped short options takes the value
  return long_name;
}

std::string number_text(double x)
{
  std::ostringstream s;
  s << x;
  return s.str();
}

} // namespace

unsigned long long parse_unsigned(const std::string& name, const std::string& text,
                                  unsigned long long min, unsigned long long max)
{
  std::ostringstream expected;
  expected << "an integer in [" << min << ", " << max << "]";
  // strtoull accepts "-1" (wrapping around) and leading blanks; an option value must not.
  if(text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    bad_value(name, expected.str(), text);
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if(errno == ERANGE || v < min || v > max)
    bad_value(name, expected.str(), text);
  return v;
}

double parse_number(const std::string& name, const std::string& text, double min, bool min_inclusive)
{
  const std::string expected = std::string("a number ") + (min_inclusive ? ">= " : "> ") + number_text(min);
  if(text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
    bad_value(name, expected, text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if(*end != '\0' || errno == ERANGE || !std::isfinite(v) || v < min || (!min_inclusive && v == min))
    bad_value(name, expected, text);
  return v;
}

std::string variant_name(Variant v) { return v == Variant::PAPER ? "paper" : "improved"; }

std::string sheet_following_name(Sheet_following s)
{
  return s == Sheet_following::ALWAYS ? "always" : s == Sheet_following::NEVER ? "never" : "auto";
}

std::string descriptor_frame_name(Descriptor_frame f)
{
  return f == Descriptor_frame::INPUT_AXES ? "input-axes" : "principal-axes";
}

po::options_description common_smoothing_options()
{
  po::options_description d("Options of both variants");
  d.add_options()
    ("variant", po::value<std::string>()->value_name("V"),
     "improved (the default) or paper; 'default' is the library's default")
    ("neighbors,k", po::value<std::string>()->value_name("K"),
     "patch size K, nearest neighbours with the point itself (integer >= 3; default: with the improved "
     "variant from the data, 100 (sigma / s)^2 for the measured noise sigma and spacing s, within [12, "
     "the table], the table where the fits do not follow the sheets; with the paper's, the table; the "
     "table: 50 below 20k points, 80 below 40k, 100 below 80k, else 120)")
    ("radius", po::value<std::string>()->value_name("R"),
     "also limit patches to radius R, input units (>= 0; 0 = none, the default)")
    ("iterations,n", po::value<std::string>()->value_name("N"),
     ("number of iterations (1.." + std::to_string(max_iterations) + "; default " +
      std::to_string(default_number_of_iterations(Variant::IMPROVED)) + " with the improved variant, " +
      std::to_string(default_number_of_iterations(Variant::PAPER)) + " with the paper's)").c_str());
  return d;
}

po::options_description improved_variant_options()
{
  const internal::Wide_fit_rule wide;
  po::options_description d("Improved variant (the default)");
  d.add_options()
    ("peer-window", po::value<std::string>()->value_name("W"),
     ("peer patches come from the W nearest points (integer >= K; default " +
      std::to_string(default_peer_window_size(1)) + "K)").c_str())
    ("sheet-fits", po::value<std::string>()->value_name("S"),
     "fits follow each point's own sheet, keeping thin walls apart: auto (the default: unless the "
     "measured noise is above 2 point spacings on a shape mostly smooth at that scale), always or never")
    ("wide-fit-size", po::value<std::string>()->value_name("W"),
     ("with the sheet fits, each point is also fitted on its W nearest points, and that fit is used where "
      "it agrees with the patch's own (0 = none; default " + std::to_string(wide.factor) + "K where K <= " +
      std::to_string(wide.up_to) + ", " + std::to_string(wide.large_factor) + "K where K >= " +
      std::to_string(wide.large_from) + ", none between or with --radius; about 70% more time where it runs)")
       .c_str())
    ("move-fraction", po::value<std::string>()->value_name("F"),
     "move each point by the fraction F of its smoothed displacement (0 < F <= 1; default: 1, except on "
     "clouds made mostly of parts thinner than the patches, where the moves are shortened from a reading "
     "of the noise)");
  return d;
}

po::options_description paper_variant_options()
{
  po::options_description d("Paper's variant (--variant paper)");
  d.add_options()
    ("theta", po::value<std::string>()->value_name("T"),
     ("similarity threshold on descriptor distances (> 0; default " + number_text(default_similarity_threshold) +
      "), in the frame where the input's bounding-box diagonal is 1").c_str())
    ("threshold", po::value<std::string>()->value_name("T"), "same as --theta")
    ("scheme", po::value<std::string>()->value_name("1|2"),
     "1: search similar patches again at each iteration (the default); 2: reuse the first iteration's")
    ("max-similar", po::value<std::string>()->value_name("M"),
     "keep at most M similar patches per point, the nearest in descriptor space (0 = no cap, the default)")
    ("descriptor-frame", po::value<std::string>()->value_name("F"),
     "axes of a patch before its RPCA: principal-axes (the default, rotation-invariant) or input-axes "
     "(the paper's reference implementation)");
  return d;
}

po::options_description execution_options()
{
  po::options_description d("Execution");
  d.add_options()
    ("threads", po::value<std::string>()->value_name("N"), "use at most N threads (>= 1; default: all cores)")
    ("sequential", "run the sequential code path (the results are the same)");
  return d;
}

bool set_smoothing_option(Smoothing_options& o, const std::string& name, const std::string& written,
                          const std::string& value)
{
  if(name == "variant")
  {
    const std::string v = parse_choice(written, value, {"improved", "paper", "default"});
    if(v == "default")
      o.variant.reset();
    else
      o.variant = v == "paper" ? Variant::PAPER : Variant::IMPROVED;
  }
  else if(name == "neighbors")
    o.neighbors = static_cast<unsigned int>(parse_unsigned(written, value, 3, max_neighbors));
  else if(name == "radius")
    o.radius = parse_number(written, value, 0, true);
  else if(name == "iterations")
    o.iterations = static_cast<unsigned int>(parse_unsigned(written, value, 1, max_iterations));
  else if(name == "peer-window")
    o.peer_window = static_cast<unsigned int>(parse_unsigned(written, value, 3, max_peer_window));
  else if(name == "wide-fit-size")
    o.wide_fit_size = static_cast<unsigned int>(parse_unsigned(written, value, 0, max_wide_fit_size));
  else if(name == "move-fraction")
  {
    o.move_fraction = parse_number(written, value, 0, false);
    if(*o.move_fraction > 1.)
      bad_value(written, "a number > 0 and <= 1", value);
  }
  else if(name == "sheet-fits")
  {
    const std::string v = parse_choice(written, value, {"auto", "always", "never"});
    o.sheet_following = v == "always" ? Sheet_following::ALWAYS : v == "never" ? Sheet_following::NEVER
                                                                                : Sheet_following::FROM_DATA;
  }
  else if(name == "theta" || name == "threshold")
    o.threshold = parse_number(written, value, 0, false);
  else if(name == "scheme")
    o.scheme = parse_unsigned(written, value, 1, 2) == 1 ? Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES
                                                          : Iteration_scheme::REUSE_FIRST_SEARCH;
  else if(name == "max-similar")
    o.max_similar = std::size_t(parse_unsigned(written, value, 0, std::numeric_limits<std::size_t>::max()));
  else if(name == "descriptor-frame")
    o.descriptor_frame = parse_choice(written, value, {"principal-axes", "input-axes"}) == "input-axes"
                           ? Descriptor_frame::INPUT_AXES : Descriptor_frame::PRINCIPAL_AXES;
  else if(name == "threads")
    o.threads = static_cast<unsigned int>(parse_unsigned(written, value, 1, max_threads));
  else if(name == "sequential")
    o.sequential = true;
  else
    return false;
  // --theta and --threshold are one option: remember the last spelling under one key.
  o.written[name == "threshold" ? "theta" : name] = written;
  return true;
}

void check_smoothing_options(const Smoothing_options& o)
{
  auto written = [&](const std::string& name) {
    auto it = o.written.find(name);
    return it == o.written.end() ? "--" + name : it->second;
  };
  if(o.chosen_variant() == Variant::IMPROVED)
  {
    const std::string not_improved = std::string(" applies to the paper's variant only, not to the improved one") +
                                     (o.variant ? "" : " (the default)");
    if(o.threshold)
      throw Option_error(written("theta") + not_improved);
    if(o.scheme)
      throw Option_error(written("scheme") + not_improved);
    if(o.max_similar)
      throw Option_error(written("max-similar") + not_improved);
    if(o.descriptor_frame)
      throw Option_error(written("descriptor-frame") + not_improved);
  }
  else if(o.peer_window)
    throw Option_error(written("peer-window") + " applies to the improved variant only, not to the paper's");
  else if(o.sheet_following)
    throw Option_error(written("sheet-fits") + " applies to the improved variant only, not to the paper's");
  else if(o.wide_fit_size)
    throw Option_error(written("wide-fit-size") + " applies to the improved variant only, not to the paper's");
  else if(o.move_fraction)
    throw Option_error(written("move-fraction") + " applies to the improved variant only, not to the paper's");
  if(o.sequential && o.threads)
    throw Option_error(written("sequential") + " and " + written("threads") + " exclude each other");
  if(o.peer_window && o.neighbors && *o.peer_window < *o.neighbors)
    throw Option_error(written("peer-window") + ": the window (" + std::to_string(*o.peer_window) +
                       ") must hold at least the K = " + std::to_string(*o.neighbors) + " points of a patch");
  if(o.wide_fit_size && *o.wide_fit_size != 0)
  {
    if(o.neighbors && *o.wide_fit_size <= *o.neighbors)
      throw Option_error(written("wide-fit-size") + ": the wide patch (" + std::to_string(*o.wide_fit_size) +
                         ") must be larger than K = " + std::to_string(*o.neighbors) + ", or 0 for none");
    if(o.radius && *o.radius > 0.)
      throw Option_error(written("wide-fit-size") + " is for k-nearest patches, not with " + written("radius"));
  }
}

Command_line parse_command_line(const std::vector<std::string>& args, const po::options_description& description)
{
  namespace style = po::command_line_style;
  po::parsed_options parsed(&description);
  try
  {
    parsed = po::command_line_parser(args).options(description)
               .style(style::default_style & ~style::allow_guessing).run();
  }
  catch(po::unknown_option& e)
  {
    throw Option_error("unknown option '" + before_equal_sign(e.get_option_name()) + "' (see --help)");
  }
  catch(po::invalid_command_line_syntax& e)
  {
    const po::invalid_command_line_syntax::kind_t kind = e.kind();
    const std::string name = written_name(e);
    if(kind == po::invalid_command_line_syntax::extra_parameter)
      throw Option_error(name + " takes no value");
    if(kind == po::invalid_command_line_syntax::missing_parameter ||
       kind == po::invalid_command_line_syntax::empty_adjacent_parameter)
      throw Option_error(name + ": missing value");
    throw Option_error(name + ": " + e.what());
  }
  catch(po::error& e)
  {
    throw Option_error(e.what());
  }

  Command_line result;
  for(const po::option& option : parsed.options)
  {
    const std::string value = option.value.empty() ? std::string() : option.value.front();
    if(option.string_key.empty())
    {
      result.positional.push_back(value);
      continue;
    }
    const std::string written = written_name(option, description);
    if(!set_smoothing_option(result.smoothing, option.string_key, written, value))
      result.others.push_back({option.string_key, written, value});
  }
  return result;
}

struct Thread_limit::Impl
{
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> control;
#endif
};

Thread_limit::Thread_limit(std::optional<unsigned int> threads) : m_impl(new Impl)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(threads)
    m_impl->control.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, *threads));
#else
  (void)threads;
#endif
}

Thread_limit::~Thread_limit() = default;

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL
