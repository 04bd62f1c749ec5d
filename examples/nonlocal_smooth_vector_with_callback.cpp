// The paper's variant with its own parameters, on points stored with a colour in a std::vector and
// accessed through a property map; the callback reports progress and can cancel the run, in which
// case every point is left where it was. The example cancels a first run halfway (as a Cancel
// button would), checks that nothing moved, then smooths for real.
//   nonlocal_smooth_vector_with_callback [input.ply|xyz [output.ply|xyz]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/IO/write_points.h>
#include <CGAL/property_map.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef std::array<unsigned char, 3> Color;
typedef std::pair<Point, Color> Point_with_color;
typedef CGAL::First_of_pair_property_map<Point_with_color> Point_map;
namespace NLS = CGAL::Nonlocal_smoothing;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

// The paper's variant: K = 30 suits a few thousand points (the paper uses K in [50, 150] for 20k to
// 100k points); theta is measured where the cloud's bounding box has unit diagonal; two iterations
// of scheme 2 (the second reuses the first iteration's similar patches).
template <typename ConcurrencyTag>
NLS::Statistics smooth(std::vector<Point_with_color>& points, const std::function<bool(double)>& callback)
{
  return CGAL::nonlocal_position_smooth_point_set<ConcurrencyTag>(points,
    NLP::combine(CGAL::parameters::point_map(Point_map()).callback(callback).number_of_iterations(2),
                 NLP::variant(NLS::Variant::PAPER),
                 NLP::number_of_neighbors(30u),
                 NLP::similarity_threshold(0.01),
                 NLP::iteration_scheme(NLS::Iteration_scheme::REUSE_FIRST_SEARCH)));
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "data/noisy_fandisk_3k.ply";
  const std::string output = argc > 2 ? argv[2] : "smoothed.xyz";

  std::vector<Point_with_color> points;
  if(!CGAL::IO::read_points(input, std::back_inserter(points), CGAL::parameters::point_map(Point_map())))
  {
    std::cerr << "Error: cannot read points from " << input << std::endl;
    return EXIT_FAILURE;
  }
  for(std::size_t i = 0; i < points.size(); ++i) // tag each point: colours follow their points
    points[i].second = {{ (unsigned char)(i % 256), 128, 255 }};

  // 1. A callback that cancels: it returns false once half of the work is done. Sequentially the
  // callback runs in the computing thread, so the run stops exactly there; with Parallel_tag it runs
  // on a thread of its own and the run stops shortly after.
  const std::vector<Point_with_color> before = points;
  const NLS::Statistics cancelled =
    smooth<CGAL::Sequential_tag>(points, [](double advancement) { return advancement < 0.5; });
  if(!cancelled.interrupted || points != before)
  {
    std::cerr << "Error: the cancelled run should have left every point unchanged" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "cancelled halfway: " << cancelled.iterations_done << " iterations kept, points unchanged" << std::endl;

  // 2. A callback that prints the progress and gives up after a time budget.
  const auto start = std::chrono::steady_clock::now();
  int last_tenth = -1;
  const std::function<bool(double)> progress = [&](double advancement)
  {
    // With CGAL::Parallel_tag this runs on a thread of its own, one call at a time.
    const int tenth = int(advancement * 10);
    if(tenth != last_tenth)
      std::cerr << "\r" << 10 * tenth << "%" << std::flush;
    last_tenth = tenth;
    return std::chrono::steady_clock::now() - start < std::chrono::minutes(1);
  };
  const NLS::Statistics stats = smooth<CGAL::Parallel_if_available_tag>(points, progress);
  std::cerr << std::endl;
  if(stats.interrupted)
  {
    std::cerr << "interrupted after a minute: the points were left unchanged" << std::endl;
    return EXIT_FAILURE;
  }
  for(std::size_t it = 0; it < stats.iterations.size(); ++it)
    std::cout << "iteration " << it + 1 << ": " << stats.iterations[it].mean_similar_patches
              << " similar patches per point, mean displacement " << stats.iterations[it].mean_displacement
              << ", " << stats.iterations[it].times.total() << " s" << std::endl;

  if(!CGAL::IO::write_points(output, points, CGAL::parameters::point_map(Point_map()).stream_precision(17)))
  {
    std::cerr << "Error: cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
