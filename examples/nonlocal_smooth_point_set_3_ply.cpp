// The default call: smooths a CGAL::Point_set_3 read from a PLY file with the library's defaults
// (the improved variant, 2 iterations, K from the number of points) and writes it back with all
// its other properties.
//   nonlocal_smooth_point_set_3_ply [input.ply [output.ply]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3> Point_set;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "data/noisy_fandisk_3k.ply";
  const std::string output = argc > 2 ? argv[2] : "smoothed.ply";

  Point_set points;
  if(!CGAL::IO::read_point_set(input, points) || points.empty())
  {
    std::cerr << "Error: cannot read points from " << input << std::endl;
    return EXIT_FAILURE;
  }

  // No parameter to choose: the improved variant estimates the noise level from the points.
  const CGAL::Nonlocal_smoothing::Statistics stats =
    CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(points);

  std::cout << stats.number_of_points << " points, K = " << stats.number_of_neighbors
            << ", peer window " << stats.peer_window_size << ", " << stats.iterations_done
            << " iterations, mean displacement " << stats.mean_displacement
            << " (bounding-box diagonal " << stats.bounding_box_diagonal << ")" << std::endl;

  if(!CGAL::IO::write_point_set(output, points))
  {
    std::cerr << "Error: cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
