// Smooths a noisy sphere with the installed headers, default call and paper variant; fails if the
// result is not closer to the sphere than the input.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

typedef CGAL::Simple_cartesian<double>::Point_3 Point;

static double sphere_error(const std::vector<Point>& pts)
{
  double s = 0.;
  for(const Point& p : pts)
    s += std::abs(std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()) - 1.);
  return s / double(pts.size());
}

int main()
{
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  std::vector<Point> pts;
  for(int i = 0; i < 2000; ++i)
  {
    double x = g(rng), y = g(rng), z = g(rng);
    const double r = std::sqrt(x * x + y * y + z * z);
    pts.emplace_back(x / r + 0.02 * g(rng), y / r + 0.02 * g(rng), z / r + 0.02 * g(rng));
  }
  std::vector<Point> improved = pts, paper = pts;
  CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(improved);
  namespace NLP = CGAL::Nonlocal_smoothing::parameters;
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(paper,
    NLP::combine(NLP::variant(CGAL::Nonlocal_smoothing::Variant::PAPER), NLP::number_of_neighbors(20u)));
  std::cout << "sphere error: input " << sphere_error(pts) << ", default " << sphere_error(improved)
            << ", paper " << sphere_error(paper) << std::endl;
  return sphere_error(improved) < sphere_error(pts) && sphere_error(paper) < sphere_error(pts) ? 0 : 1;
}
