// Smooths a CGAL::Point_set_3 read from a PLY file, keeping its other properties, and writes it.
//   nonlocal_smooth_point_set_3_ply [input.ply [output.ply]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>

#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3> Point_set;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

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

  // K = 30 suits a few thousand points (the paper: K in [50, 150] for 20k-100k points);
  // theta is measured where the cloud's bounding box has unit diagonal.
  const CGAL::Nonlocal_smoothing::Statistics stats =
    CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(points,
      NLP::combine(NLP::number_of_neighbors(30u), NLP::similarity_threshold(0.01),
                   CGAL::parameters::number_of_iterations(1)));

  std::cout << stats.number_of_points << " points, " << stats.mean_similar_patches()
            << " similar patches per point on average, mean displacement " << stats.mean_displacement << std::endl;

  if(!CGAL::IO::write_point_set(output, points))
  {
    std::cerr << "Error: cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
