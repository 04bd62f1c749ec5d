// Speed and memory of CGAL::nonlocal_position_smooth_point_set alone (the speed targets): one
// configuration per process so that getrusage's peak RSS belongs to that configuration.
// Usage: nonlocal_speed_benchmark --help
#include "protocol.h"
#include "resources.h"

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/Nonlocal_smoothing/support/smooth_with_options.h>

#include <CGAL/jet_smooth_point_set.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace NS = CGAL::Nonlocal_smoothing::support;
namespace NL = CGAL::Nonlocal_smoothing;
namespace po = boost::program_options;
using namespace nonlocal_benchmark;

namespace {

po::options_description benchmark_options()
{
  po::options_description d("Benchmark");
  d.add_options()
    ("model", po::value<std::string>()->value_name("NAME|PATH"),
     "ground-truth mesh (default fandisk_large in CGAL's data/meshes)")
    ("points", po::value<std::string>()->value_name("N"), "points sampled on the mesh (default 50000)")
    ("noise", po::value<std::string>()->value_name("L"), "noise sigma / bounding-box diagonal (default 0.01)")
    ("seed", po::value<std::string>()->value_name("S"), "sampling and noise seed (default 1)")
    ("csv", po::value<std::string>()->value_name("FILE"), "append one line of results to FILE (header written if new)")
    ("default-call", "the library's default call: K, window and iterations chosen by the library, not 100 and 1")
    ("jet", "time CGAL::jet_smooth_point_set() with K = 100 (or -k) on the same cloud instead: the peer of the scan targets")
    ("help,h", "this help");
  return d;
}

const po::options_description& all_options()
{
  static const po::options_description all = [] {
    po::options_description d;
    d.add(benchmark_options())
      .add(NS::common_smoothing_options())
      .add(NS::improved_variant_options())
      .add(NS::paper_variant_options())
      .add(NS::execution_options());
    return d;
  }();
  return all;
}

// FNV-1a over the bits of the smoothed coordinates: two runs print the same digest iff their outputs
// are bitwise equal (up to hash collisions), so a speed change can be checked not to change results.
std::uint64_t output_digest(const std::vector<NS::Point_3>& points)
{
  std::uint64_t h = 14695981039346656037ull;
  for(const NS::Point_3& p : points)
    for(int d = 0; d < 3; ++d)
    {
      const double c = p[d];
      unsigned char bytes[sizeof(double)];
      std::memcpy(bytes, &c, sizeof(double));
      for(unsigned char b : bytes)
        h = (h ^ b) * 1099511628211ull;
    }
  return h;
}

const char* usage =
  "nonlocal_speed_benchmark [options]: time and peak memory of one call of\n"
  "CGAL::nonlocal_position_smooth_point_set() on a noisy sample of a mesh, per stage.\n"
  "The algorithm's options are the nonlocal_smooth tool's, with two defaults of this\n"
  "benchmark: K = 100 and one iteration (--default-call: the library's own defaults).\n";

// `csv` opened for appending one line, with the header line first if the file is new.
std::ofstream open_csv(const std::string& csv)
{
  const bool fresh = !std::filesystem::exists(csv);
  std::ofstream out(csv, std::ios::app);
  if(fresh)
    out << "model,variant,n,K,theta,cap,window,scheme,iters,tag,seconds,peak_rss_mb,rss_before_mb,mean_similar,"
           "max_similar,t_neighbors,t_descriptors,t_frames,t_search_index,t_update\n";
  return out;
}

// The peer of the scan targets, timed like the smoother: one call on the same cloud.
int run_jet(const std::string& model, std::size_t n, std::vector<NS::Point_3>& points, unsigned int k,
            const NS::Smoothing_options& o, double rss_before, const std::string& csv)
{
  Timer timer;
  if(o.sequential)
    CGAL::jet_smooth_point_set<CGAL::Sequential_tag>(points, k);
  else
  {
    const NS::Thread_limit limit(o.threads);
    CGAL::jet_smooth_point_set<CGAL::Parallel_tag>(points, k);
  }
  const double seconds = timer.seconds();
  const double peak = process_peak_rss_mb();
  const std::string tag = o.sequential ? "sequential" : "parallel";
  std::cout << std::fixed << std::setprecision(3) << model_name(model) << " N=" << n << " method=jet K=" << k
            << " tag=" << tag << "\n  total " << seconds << " s, peak RSS " << std::setprecision(1) << peak
            << " MiB (before the call " << rss_before << " MiB)\n";
  if(!csv.empty())
  {
    std::ofstream out = open_csv(csv);
    out << std::setprecision(6) << std::defaultfloat << model_name(model) << ",jet," << n << ',' << k << ",0,0,0,0,1,"
        << tag << ',' << seconds << ',' << peak << ',' << rss_before << ",0,0,0,0,0,0,0\n";
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    const NS::Command_line command_line =
      NS::parse_command_line(std::vector<std::string>(argv + 1, argv + argc), all_options());
    std::string model = "fandisk_large", csv;
    std::size_t n = 50000;
    double noise = 0.01;
    unsigned int seed = 1;
    bool default_call = false, jet = false;
    for(const NS::Command_line::Option& option : command_line.others)
    {
      const std::string& v = option.value;
      if(option.name == "help")
      {
        std::cout << usage << all_options();
        return 0;
      }
      else if(option.name == "model") model = v;
      else if(option.name == "points") n = std::size_t(NS::parse_unsigned(option.written, v, 1, 1u << 30));
      else if(option.name == "noise") noise = NS::parse_number(option.written, v, 0, true);
      else if(option.name == "seed") seed = unsigned(NS::parse_unsigned(option.written, v, 0, 0xffffffffu));
      else if(option.name == "csv") csv = v;
      else if(option.name == "default-call") default_call = true;
      else if(option.name == "jet") jet = true;
    }
    if(!command_line.positional.empty())
      throw NS::Option_error("unexpected argument '" + command_line.positional.front() + "' (see --help)");
    NS::Smoothing_options o = command_line.smoothing;
    // This benchmark's protocol: K = 100 and one iteration, whatever the library's defaults.
    if(!o.neighbors && (!default_call || jet))
      o.neighbors = 100;
    if(!o.iterations && !default_call)
      o.iterations = 1;
    NS::check_smoothing_options(o);
    const std::string tag = o.sequential ? "sequential" : "parallel";

    NS::Surface_mesh mesh = NS::read_mesh(model_path(NONLOCAL_MESH_DIR, model));
    std::vector<NS::Point_3> points = noisy_copy(ground_truth(mesh, n, seed), noise, seed);
    const double rss_before = current_rss_mb();

    if(jet)
      return run_jet(model, n, points, *o.neighbors, o, rss_before, csv);

    Timer timer;
    const NL::Statistics stats = [&] {
      const CGAL::Identity_property_map<NS::Point_3> identity;
      if(o.sequential)
        return NS::smooth_with_options<CGAL::Sequential_tag>(points, identity, o);
      const NS::Thread_limit limit(o.threads);
      return NS::smooth_with_options<CGAL::Parallel_tag>(points, identity, o);
    }();
    const double seconds = timer.seconds();
    const double peak = process_peak_rss_mb();

    const std::string name = model_name(model);
    const std::string variant = NS::variant_name(stats.variant);
    const std::size_t K = stats.number_of_neighbors, cap = o.max_similar.value_or(0), window = stats.peer_window_size;
    const double theta = stats.similarity_threshold; // 0 with the improved variant, which has none
    const int scheme = o.scheme == NL::Iteration_scheme::REUSE_FIRST_SEARCH ? 2 : 1;
    const std::size_t iters = stats.iterations_done;
    std::cout << std::fixed << std::setprecision(3) << name << " N=" << n << " variant=" << variant << " K=" << K;
    if(stats.variant == NL::Variant::PAPER)
      std::cout << " theta=" << theta << " cap=" << cap << " scheme=" << scheme;
    else
      std::cout << " window=" << window;
    std::cout << " iters=" << iters << " tag=" << tag;
    if(o.threads)
      std::cout << " threads=" << *o.threads;
    std::cout << "\n"
              << "  total " << seconds << " s, peak RSS " << std::setprecision(1) << peak << " MiB (before the call "
              << rss_before << " MiB), output digest " << std::hex << output_digest(points) << std::dec << "\n";
    std::cout << "  iter  similar(mean/min/max)   neighbors descriptors  frames  search_index  update   total\n";
    for(std::size_t i = 0; i < stats.iterations.size(); ++i)
    {
      const auto& it = stats.iterations[i];
      std::cout << std::setprecision(1) << "  " << std::setw(4) << i + 1 << "  " << std::setw(8)
                << it.mean_similar_patches << "/" << it.min_similar_patches << "/" << it.max_similar_patches
                << std::setprecision(3) << "   " << std::setw(9) << it.times.neighbors << " " << std::setw(11)
                << it.times.descriptors << " " << std::setw(7) << it.times.frames << " " << std::setw(13)
                << it.times.search_index << " " << std::setw(7) << it.times.update << " " << std::setw(7)
                << it.times.total() << "\n";
    }
    if(!csv.empty())
    {
      std::ofstream out = open_csv(csv);
      const auto& it0 = stats.iterations.front();
      double t[5] = {0, 0, 0, 0, 0};
      for(const auto& it : stats.iterations)
      {
        t[0] += it.times.neighbors;
        t[1] += it.times.descriptors;
        t[2] += it.times.frames;
        t[3] += it.times.search_index;
        t[4] += it.times.update;
      }
      out << std::setprecision(6) << std::defaultfloat << name << ',' << variant << ',' << n << ',' << K << ',' << theta << ',' << cap
          << ',' << window << ',' << scheme << ',' << iters << ',' << tag << ',' << seconds << ',' << peak << ',' << rss_before << ','
          << it0.mean_similar_patches << ',' << it0.max_similar_patches << ',' << t[0] << ',' << t[1] << ','
          << t[2] << ',' << t[3] << ',' << t[4] << '\n';
    }
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << "nonlocal_speed_benchmark: " << e.what() << std::endl;
    return 2;
  }
}
