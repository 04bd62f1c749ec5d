// Sequential_tag and Parallel_tag give bitwise identical results, both variants, every iteration
// scheme of the paper's. Without TBB there is no parallel code to compare: the test reports SKIP
// (exit code 77, declared to CTest) instead of comparing the sequential code with itself.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>
#include "test_support.h"

#include <iostream>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
namespace NL = CGAL::Nonlocal_smoothing;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

#ifdef CGAL_LINKED_WITH_TBB
static std::vector<Point> noisy_sphere(std::size_t n, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Point> pts;
  for(std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d.normalize();
    d += sigma * Eigen::Vector3d(g(rng), g(rng), g(rng));
    pts.emplace_back(3. + d.x(), -2. + d.y(), 5. + d.z());
  }
  return pts;
}

template <typename NP>
static void check(const std::vector<Point>& pts, const NP& np, const char* what)
{
  std::vector<Point> a = pts, b = pts;
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(a, np);
  CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_tag>(b, np);
  std::size_t differ = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    differ += a[i] == b[i] ? 0 : 1;
  std::cout << what << ": " << differ << " of " << a.size() << " points differ" << std::endl;
  NL_CHECK(differ == 0);
}
#endif

int main()
{
#ifndef CGAL_LINKED_WITH_TBB
  std::cout << "SKIP: built without TBB, CGAL::Parallel_tag has no parallel code to compare" << std::endl;
  return 77;
#else
  const std::vector<Point> pts = noisy_sphere(2500, 0.02, 2);
  const auto paper = NLP::combine(NLP::variant(NL::Variant::PAPER), NLP::number_of_neighbors(20u),
                                  NLP::similarity_threshold(0.02), CGAL::parameters::number_of_iterations(2u));
  check(pts, NLP::combine(paper, NLP::iteration_scheme(NL::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES)),
        "paper, scheme 1");
  check(pts, NLP::combine(paper, NLP::iteration_scheme(NL::Iteration_scheme::REUSE_FIRST_SEARCH)),
        "paper, scheme 2");
  check(pts, NLP::combine(NLP::number_of_neighbors(20u), CGAL::parameters::number_of_iterations(2u)), "improved");
  return nonlocal_test_result();
#endif
}
