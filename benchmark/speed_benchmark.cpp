// Speed and memory of CGAL::nonlocal_position_smooth_point_set alone (issue 2 targets): one
// configuration per process so that getrusage's peak RSS belongs to that configuration.
// Usage: nonlocal_speed_benchmark --help
#include "arguments.h"
#include "protocol.h"
#include "resources.h"

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace NS = CGAL::Nonlocal_smoothing::support;
namespace NL = CGAL::Nonlocal_smoothing;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;
using namespace nonlocal_benchmark;

namespace {

const char* usage =
  "nonlocal_speed_benchmark [options]\n"
  "  --model NAME|PATH  ground-truth mesh (default fandisk_large in CGAL's data/meshes)\n"
  "  --n N              points (default 50000)\n"
  "  --noise L          noise sigma / bbox diagonal (default 0.01)\n"
  "  --K K              patch size (default 100)\n"
  "  --theta T          similarity threshold (default: the library's, 0.01)\n"
  "  --iters I          iterations (default 1)\n"
  "  --scheme 1|2       iteration scheme (default 1)\n"
  "  --cap C            maximum_similar_patches (default 0 = no cap)\n"
  "  --tag parallel|sequential  (default parallel)\n"
  "  --variant default|paper  the library's default variant, or the paper's (RPCA singular values,\n"
  "                     octant flips, canonical mean) (default: default)\n"
  "  --seed S           sampling/noise seed (default 1)\n"
  "  --csv FILE         append one line of results to FILE (header written if new)\n";

template <typename Tag, typename NP>
NL::Statistics run(std::vector<NS::Point_3>& points, const NP& np)
{
  return CGAL::nonlocal_position_smooth_point_set<Tag>(points, np);
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    std::string model = "fandisk_large", tag = "parallel", csv, variant = "default";
    std::size_t n = 50000, cap = 0;
    double noise = 0.01, theta = NL::default_similarity_threshold;
    unsigned int K = 100, iters = 1, seed = 1;
    int scheme = 1;
    Arguments args(argc, argv);
    while(args.next())
    {
      const std::string& a = args.option();
      auto value = [&]() { return args.value(); };
      if(a == "--help" || a == "-h") { std::cout << usage; return 0; }
      else if(a == "--model") model = value();
      else if(a == "--n") n = std::stoull(value());
      else if(a == "--noise") noise = std::stod(value());
      else if(a == "--K") K = unsigned(std::stoul(value()));
      else if(a == "--theta") theta = std::stod(value());
      else if(a == "--iters") iters = unsigned(std::stoul(value()));
      else if(a == "--scheme") scheme = std::stoi(value());
      else if(a == "--cap") cap = std::stoull(value());
      else if(a == "--tag") tag = value();
      else if(a == "--variant") variant = value();
      else if(a == "--seed") seed = unsigned(std::stoul(value()));
      else if(a == "--csv") csv = value();
      else throw std::invalid_argument("unknown option " + a + " (see --help)");
    }
    if(variant != "default" && variant != "paper")
      throw std::invalid_argument("--variant must be default or paper");
    if(tag != "parallel" && tag != "sequential")
      throw std::invalid_argument("--tag must be parallel or sequential");
    if(scheme != 1 && scheme != 2)
      throw std::invalid_argument("--scheme must be 1 or 2");
    NS::Surface_mesh mesh = NS::read_mesh(model_path(NONLOCAL_MESH_DIR, model));
    std::vector<NS::Point_3> points = noisy_copy(ground_truth(mesh, n, seed), noise, seed);
    const double rss_before = current_rss_mb();

    const auto np = NLP::maximum_similar_patches(
      cap, NLP::iteration_scheme(scheme == 1 ? NL::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES
                                             : NL::Iteration_scheme::REUSE_FIRST_SEARCH,
                                 NLP::number_of_neighbors(K, NLP::similarity_threshold(theta).number_of_iterations(iters))));
    Timer timer;
    const auto paper = NLP::update_rule(NL::Update_rule::CANONICAL_MEAN,
                         NLP::frame_orientation(NL::Frame_orientation::OCTANT_FLIPS,
                           NLP::descriptor(NL::Descriptor::RPCA_SINGULAR_VALUES, np)));
    const NL::Statistics stats =
      variant == "paper" ? (tag == "parallel" ? run<CGAL::Parallel_tag>(points, paper)
                                              : run<CGAL::Sequential_tag>(points, paper))
                         : (tag == "parallel" ? run<CGAL::Parallel_tag>(points, np)
                                              : run<CGAL::Sequential_tag>(points, np));
    const double seconds = timer.seconds();
    const double peak = process_peak_rss_mb();

    const std::string name = model_name(model);
    std::cout << std::fixed << std::setprecision(3) << name << " N=" << n << " K=" << K << " theta=" << theta
              << " cap=" << cap << " variant=" << variant << " scheme=" << scheme << " iters=" << iters << " tag=" << tag << "\n"
              << "  total " << seconds << " s, peak RSS " << std::setprecision(1) << peak << " MiB (before the call "
              << rss_before << " MiB)\n";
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
      const bool fresh = !std::filesystem::exists(csv);
      std::ofstream out(csv, std::ios::app);
      if(fresh)
        out << "model,variant,n,K,theta,cap,scheme,iters,tag,seconds,peak_rss_mb,rss_before_mb,mean_similar,"
               "max_similar,t_neighbors,t_descriptors,t_frames,t_search_index,t_update\n";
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
          << ',' << scheme << ',' << iters << ',' << tag << ',' << seconds << ',' << peak << ',' << rss_before << ','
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
