// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include <nonlocal_smooth_tool/command_line.h>

#include <nonlocal_smooth_tool/options.h>
#include <nonlocal_smooth_tool/smooth.h>
#include "tiled_run.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <climits>
#include <cstring>
#include <iomanip>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

namespace T = nonlocal_smooth_tool;
namespace NL = CGAL::Nonlocal_smoothing;
namespace S = CGAL::Nonlocal_smoothing::support;

namespace {

constexpr int exit_runtime_error = 1;
constexpr int exit_usage_error = 2;
constexpr int exit_interrupted = 130;

struct Runtime_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Interrupted {};

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

std::string join(const std::vector<std::string>& v)
{
  std::string s;
  for(const std::string& x : v)
    s += (s.empty() ? "" : ", ") + x;
  return s;
}

void warn(const T::Front_end& f, const T::Options& o, const std::string& message)
{
  if(!o.quiet)
    *f.err << f.name << ": warning: " << message << std::endl;
}

std::string directory_of(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  if(slash == std::string::npos)
    return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Everything that can be decided before reading the input, so that a mistake costs nothing.
void check_paths(const T::Options& o)
{
  const auto in_format = T::format_from_path(o.input);
  if(!in_format)
    throw T::Usage_error("INPUT " + in_quotes(o.input) + ": " + T::unsupported_format_message(o.input));
  const auto out_format = T::format_from_path(o.output);
  if(!out_format)
    throw T::Usage_error("OUTPUT " + in_quotes(o.output) + ": " + T::unsupported_format_message(o.output));
  if(o.ply_encoding != T::Ply_encoding::FOLLOW_INPUT && *out_format != T::File_format::PLY)
    throw T::Usage_error("--binary and --ascii apply to PLY output only");

  struct stat in_st, out_st;
  const bool in_exists = ::stat(o.input.c_str(), &in_st) == 0;
  const bool out_exists = ::stat(o.output.c_str(), &out_st) == 0;
  const bool same = in_exists && out_exists && in_st.st_dev == out_st.st_dev && in_st.st_ino == out_st.st_ino;
  if(o.in_place)
  {
    if(!same && in_exists)
      throw T::Usage_error("--in-place: OUTPUT must be omitted or be INPUT");
  }
  else if(same)
    throw T::Usage_error("OUTPUT " + in_quotes(o.output) + " is the INPUT file; use --in-place to replace it");
  else if(out_exists && S_ISDIR(out_st.st_mode))
    throw T::Usage_error("OUTPUT " + in_quotes(o.output) + " is a directory");
  else if(out_exists && !o.force)
    throw T::Usage_error("OUTPUT " + in_quotes(o.output) + " exists; use --force to overwrite it");

  const std::string dir = directory_of(o.output);
  struct stat dir_st;
  if(::stat(dir.c_str(), &dir_st) != 0 || !S_ISDIR(dir_st.st_mode))
    throw Runtime_error("cannot write " + in_quotes(o.output) + ": directory " + in_quotes(dir) + " does not exist");
  if(::access(dir.c_str(), W_OK) != 0)
    throw Runtime_error("cannot write " + in_quotes(o.output) + ": directory " + in_quotes(dir) + " is not writable");
}

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The improved variant's reading of its own result, as both summaries print it: the noise it
// measured and its estimate of the RMS distance from the surface before and after, from the noisy
// data alone (Stein's unbiased risk estimate; doc/design_notes.md, section 4h, on its accuracy).
void print_risk_estimate(std::ostream& os, const NL::Statistics& st)
{
  if(st.variant != NL::Variant::IMPROVED || !(st.noise_sigma > 0.))
    return;
  os << std::defaultfloat << std::setprecision(4) << "  estimated error        noise " << st.noise_sigma
     << ", RMS distance from the surface " << st.estimated_error_before << " before, "
     << st.estimated_error_after << " after (input units; from the data, no ground truth; reads low where the "
     << "noise is above the point spacing)\n";
}

// The improved variant's neighbourhoods, as both summaries print them.
void print_improved_parameters(std::ostream& os, const NL::Statistics& st)
{
  os << ", peer window = " << st.peer_window_size << ", sheet fits = " << (st.sheet_following_fits ? "yes" : "no");
  if(st.wide_fit_size != 0)
    os << ", wide fits = " << st.wide_fit_size;
  if(st.move_fraction != 1.)
    os << ", moves x " << st.move_fraction;
}

void print_summary(std::ostream& os, const std::string& name, const T::Options& o, const NL::Statistics& st, double read_seconds,
                   double write_seconds, double total_seconds)
{
  const T::Smoothing_options& s = o.smoothing;
  NL::Stage_times t;
  for(const NL::Iteration_statistics& it : st.iterations)
  {
    t.neighbors += it.times.neighbors;
    t.descriptors += it.times.descriptors;
    t.frames += it.times.frames;
    t.search_index += it.times.search_index;
    t.update += it.times.update;
  }
  std::ostringstream threads;
  if(s.sequential || !T::parallel_available())
    threads << "sequential";
  else if(s.threads)
    threads << "at most " << *s.threads << " threads";
  else
    threads << "parallel";

  // Each variant's own parameters only: the other variant's do not exist for it.
  const bool paper = st.variant == NL::Variant::PAPER;
  os << std::setprecision(4);
  os << name << ": " << o.input << " -> " << o.output << "\n"
     << "  points                 " << st.number_of_points;
  if(st.number_of_distinct_points != st.number_of_points)
    os << " (" << st.number_of_distinct_points << " distinct)";
  os << "\n  parameters             K = " << st.number_of_neighbors;
  if(paper)
    os << ", theta = " << st.similarity_threshold;
  else
    print_improved_parameters(os, st);
  os << ", iterations = " << st.iterations_done;
  if(paper)
    os << ", scheme = " << (s.scheme == NL::Iteration_scheme::REUSE_FIRST_SEARCH ? 2 : 1);
  if(s.radius && *s.radius > 0)
    os << ", radius = " << *s.radius;
  if(paper && s.max_similar && *s.max_similar > 0)
    os << ", max similar = " << *s.max_similar;
  if(paper)
    os << ", descriptor frame = " << S::descriptor_frame_name(s.descriptor_frame.value_or(NL::Descriptor_frame::PRINCIPAL_AXES));
  os << ", variant = " << S::variant_name(st.variant) << (s.variant ? "" : " (default)") << ", " << threads.str() << "\n";
  os << std::fixed << std::setprecision(3)
     << "  time (s)               read " << read_seconds << ", neighbors " << t.neighbors << ", descriptors "
     << t.descriptors << ", frames " << t.frames << ", search index " << t.search_index << ", update " << t.update
     << ", write " << write_seconds << ", total " << total_seconds << "\n";
  // The improved variant weighs peers rather than selecting similar patches: its count is the
  // effective number of weighted peers.
  os << std::setprecision(1) << (paper ? "  mean similar patches   " : "  mean weighted peers    ");
  for(std::size_t i = 0; i < st.iterations.size(); ++i)
    os << (i ? ", " : "") << st.iterations[i].mean_similar_patches << " (iteration " << i + 1 << ", min "
       << st.iterations[i].min_similar_patches << ", max " << st.iterations[i].max_similar_patches << ")";
  // The share of the points whose wide fit agreed with their own and replaced it.
  if(!paper && st.wide_fit_size != 0 && st.number_of_distinct_points != 0)
  {
    os << "\n  wide fits taken        ";
    for(std::size_t i = 0; i < st.iterations.size(); ++i)
      os << (i ? ", " : "") << 100. * double(st.iterations[i].wide_fits_adopted) / double(st.number_of_distinct_points)
         << "% (iteration " << i + 1 << ")";
  }
  os << std::defaultfloat << std::setprecision(4) << "\n  mean displacement      " << st.mean_displacement << " (input units; "
     << 100. * st.mean_displacement / st.bounding_box_diagonal << "% of the bounding-box diagonal "
     << st.bounding_box_diagonal << ")\n";
  print_risk_estimate(os, st);
  os << std::flush;
}

// Shows the progress and stops on Ctrl-C. Test hook: NONLOCAL_SMOOTH_TEST_INTERRUPT behaves as if
// Ctrl-C was pressed as soon as the algorithm reports progress.
std::function<bool(double)> progress_callback(const T::Front_end& f, T::Progress_display& progress)
{
  const bool test_interrupt = std::getenv("NONLOCAL_SMOOTH_TEST_INTERRUPT") != nullptr;
  return [&f, &progress, test_interrupt](double fraction) {
    if(test_interrupt && !f.interrupt_requested())
      std::raise(SIGINT);
    progress.update(fraction);
    return !f.interrupt_requested();
  };
}

void print_tiled_summary(std::ostream& os, const std::string& name, const T::Options& o, const T::Tiled_run_report& r, double total_seconds)
{
  const NL::Statistics& st = r.stats;
  os << std::setprecision(4);
  os << name << ": " << o.input << " -> " << o.output << " (in tiles)\n"
     << "  points                 " << st.number_of_points << "\n"
     << "  parameters             K = " << st.number_of_neighbors;
  print_improved_parameters(os, st);
  os << ", iterations = " << st.iterations_done << ", variant = improved\n"
     << "  tiles                  " << st.number_of_tiles << " of at most " << r.tile_points
     << " points, halo " << r.halo << " (input units), largest tile with its halo " << r.largest_tile
     << " points, " << st.points_in_halos << " halo points in all\n"
     << std::fixed << std::setprecision(3) << "  time (s)               total " << total_seconds << "\n"
     << std::defaultfloat << std::setprecision(4) << "  mean displacement      " << st.mean_displacement
     << " (input units)\n";
  print_risk_estimate(os, st);
  os << std::flush;
}

// Clouds larger than memory: PLY to PLY in tiles, streamed.
int run_in_tiles(const T::Front_end& f, const T::Options& o, std::chrono::steady_clock::time_point start)
{
  if(*T::format_from_path(o.input) != T::File_format::PLY || *T::format_from_path(o.output) != T::File_format::PLY)
    throw T::Usage_error(std::string(o.tile_points ? "--tile-points" : "--max-memory") +
                         ": INPUT and OUTPUT must be PLY files");
  const std::unique_ptr<T::Progress_display> display = f.make_progress(!o.quiet);
  T::Progress_display& progress = *display;
  const std::function<bool(double)> callback = progress_callback(f, progress);
  std::optional<bool> binary;
  if(o.ply_encoding != T::Ply_encoding::FOLLOW_INPUT)
    binary = o.ply_encoding == T::Ply_encoding::BINARY;
  std::string write_path = o.output;
  if(char* resolved = ::realpath(o.output.c_str(), nullptr))
  {
    write_path = resolved;
    std::free(resolved);
  }
  T::Tiled_run_report report;
  try
  {
    report = T::smooth_ply_in_tiles(o.input, write_path, o.smoothing, T::Tile_request{o.tile_points, o.max_memory_bytes},
                                    binary, progress, callback, [&f] { return f.interrupt_requested(); },
                                    f.temporary_files);
  }
  catch(const std::invalid_argument& e)
  {
    progress.abandon();
    throw Runtime_error(e.what());
  }
  catch(const T::Write_cancelled&)
  {
    progress.end(false);
    throw Interrupted();
  }
  if(report.stats.interrupted || f.interrupt_requested())
    throw Interrupted();
  if(!report.dropped.empty())
    warn(f, o, "not kept from the input (a run in tiles writes x, y, z only): " + join(report.dropped));
  if(!o.quiet)
    print_tiled_summary(*f.out, f.name, o, report, seconds_since(start));
  return 0;
}

int run(const T::Front_end& f, const std::vector<std::string>& args)
{
  const auto start = std::chrono::steady_clock::now();
  const T::Options o = T::parse_options(args);
  if(o.help)
  {
    *f.out << T::usage_text(f.usage_name);
    return 0;
  }
  if(o.version)
  {
    *f.out << T::version_text(f.name) << std::endl;
    return 0;
  }
  check_paths(o);
  if(f.install_interrupt_handler)
    f.install_interrupt_handler();
  if(o.tile_points || o.max_memory_bytes)
    return run_in_tiles(f, o, start);

  const std::unique_ptr<T::Progress_display> display = f.make_progress(!o.quiet);
  T::Progress_display& progress = *display;

  // Reading.
  progress.begin("reading");
  T::Point_set points;
  const T::Read_info info = T::read_point_set_file(o.input, points);
  progress.end();
  const double read_seconds = seconds_since(start);
  if(f.interrupt_requested())
    throw Interrupted();

  const T::File_format out_format = *T::format_from_path(o.output);
  if(!info.dropped.empty())
  {
    if(o.in_place)
      throw Runtime_error("INPUT " + in_quotes(o.input) + " also holds " + join(info.dropped) +
                          ", which cannot be kept; write to a new file instead of --in-place");
    warn(f, o, "not kept from the input: " + join(info.dropped));
  }
  const std::vector<std::string> lost = T::properties_not_storable(points, out_format);
  if(!lost.empty())
    warn(f, o, std::string(T::format_name(out_format)) + " output cannot store the properties " + join(lost) +
              "; use .ply to keep them");
  if(out_format == T::File_format::PWN && !points.has_normal_map())
    throw Runtime_error("OUTPUT " + in_quotes(o.output) + ": PWN needs normals and the input has none; use .xyz or .ply");

  if(points.size() == 0)
    throw Runtime_error("INPUT " + in_quotes(o.input) + " has no points");
  const std::size_t k = o.smoothing.neighbors ? *o.smoothing.neighbors
                                               : NL::default_number_of_neighbors(
                                                   S::number_of_distinct_points(points, points.point_map()));
  if(points.size() <= k)
    throw Runtime_error("INPUT " + in_quotes(o.input) + " has " + std::to_string(points.size()) +
                        (points.size() == 1 ? " point" : " points") + ", too few for K = " + std::to_string(k) + " (at least " + std::to_string(k + 1) +
                        " needed; lower --neighbors)");
  // With K given, the options' check has compared --peer-window with it; a default K is measured
  // by the library, which rejects a window smaller than it.

  // Smoothing.
  const std::function<bool(double)> callback = progress_callback(f, progress);
  progress.begin("smoothing");
  NL::Statistics stats;
  try
  {
    stats = T::smooth(points, o.smoothing, callback);
  }
  catch(const std::invalid_argument& e)
  {
    progress.abandon();
    throw Runtime_error(e.what());
  }
  if(stats.interrupted || f.interrupt_requested())
  {
    progress.end(false);
    throw Interrupted();
  }
  progress.end();

  // Writing.
  const auto write_start = std::chrono::steady_clock::now();
  bool binary = true;
  if(o.ply_encoding == T::Ply_encoding::ASCII)
    binary = false;
  else if(o.ply_encoding == T::Ply_encoding::FOLLOW_INPUT && info.format == T::File_format::PLY)
    binary = info.ply_binary;
  // Through a symbolic link, replace the file it points to, not the link.
  std::string write_path = o.output;
  if(char* resolved = ::realpath(o.output.c_str(), nullptr))
  {
    write_path = resolved;
    std::free(resolved);
  }
  progress.begin("writing");
  try
  {
    T::write_point_set_file_atomically(write_path, points, out_format, binary, info.ply_comments,
                                       [&f] { return f.interrupt_requested(); }, f.temporary_files);
  }
  catch(const T::Write_cancelled&)
  {
    progress.end(false);
    throw Interrupted();
  }
  progress.end();
  const double write_seconds = seconds_since(write_start);

  if(!o.quiet)
    print_summary(*f.out, f.name, o, stats, read_seconds, write_seconds, seconds_since(start));
  return 0;
}

} // namespace

namespace nonlocal_smooth_tool {

int run_command_line(const std::vector<std::string>& args, const Front_end& f)
{
  std::ostream& err = *f.err;
  const std::string error = f.name + ": error: ";
  try
  {
    return run(f, args);
  }
  catch(const Usage_error& e)
  {
    err << error << e.what() << std::endl;
    return exit_usage_error;
  }
  catch(const Interrupted&)
  {
    err << f.name << ": interrupted, output not written" << std::endl;
    return exit_interrupted;
  }
  catch(const Io_error& e)
  {
    err << error << e.what() << std::endl;
    return exit_runtime_error;
  }
  catch(const Runtime_error& e)
  {
    err << error << e.what() << std::endl;
    return exit_runtime_error;
  }
  catch(const std::bad_alloc&)
  {
    err << error << "out of memory" << std::endl;
    return exit_runtime_error;
  }
  catch(const std::exception& e)
  {
    err << error << e.what() << std::endl;
    return exit_runtime_error;
  }
}

} // namespace nonlocal_smooth_tool
