// Smooths points stored with a colour in a std::vector, through a property map, reporting progress
// with the callback and stopping after a time budget (the points are then left unchanged).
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
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef std::array<unsigned char, 3> Color;
typedef std::pair<Point, Color> Point_with_color;
typedef CGAL::First_of_pair_property_map<Point_with_color> Point_map;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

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

  const auto start = std::chrono::steady_clock::now();
  const std::function<bool(double)> progress = [&](double advancement)
  {
    static int last = -1;
    const int percent = int(advancement * 100);
    if(percent / 10 != last / 10)
      std::cerr << "\r" << percent << "%" << std::flush;
    last = percent;
    // Give up after a minute: returning false leaves every point where it was.
    return std::chrono::steady_clock::now() - start < std::chrono::minutes(1);
  };

  const CGAL::Nonlocal_smoothing::Statistics stats =
    CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(points,
      NLP::combine(CGAL::parameters::point_map(Point_map()).callback(progress).number_of_iterations(2),
                   NLP::number_of_neighbors(30u),
                   NLP::iteration_scheme(CGAL::Nonlocal_smoothing::Iteration_scheme::REUSE_FIRST_SEARCH)));
  std::cerr << std::endl;

  if(stats.interrupted)
  {
    std::cerr << "interrupted: the points were left unchanged" << std::endl;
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
