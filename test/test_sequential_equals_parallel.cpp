// Sequential_tag and Parallel_tag give bitwise identical results, both variants, every iteration
// scheme of the paper's, and the improved variant's optional stages: the wide fits of small
// (K = 12) and large (K = 50) patches, a move fraction, and the call with every setting from the data. Without TBB there is no parallel code to compare: the test reports SKIP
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
static NL::Statistics check(const std::vector<Point>& pts, const NP& np, const char* what)
{
  std::vector<Point> a = pts, b = pts;
  const NL::Statistics stats = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(a, np);
  CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_tag>(b, np);
  std::size_t differ = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    differ += a[i] == b[i] ? 0 : 1;
  std::cout << what << ": " << differ << " of " << a.size() << " points differ" << std::endl;
  NL_CHECK(differ == 0);
  return stats;
}

// The stage compared did run: some points took their wide fit.
static void check_wide_fits_ran(const NL::Statistics& stats)
{
  std::size_t adopted = 0;
  for(const NL::Iteration_statistics& it : stats.iterations)
    adopted += it.wide_fits_adopted;
  std::cout << "  wide fits of " << stats.wide_fit_size << " points, adopted " << adopted << " times" << std::endl;
  NL_CHECK(stats.wide_fit_size > 0 && adopted > 0);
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
  // The wide fits run by default only for K <= 16 and K >= 45: both sides, and sizes given.
  check_wide_fits_ran(check(pts, NLP::number_of_neighbors(12u), "improved, K = 12 (wide fits of 4K points)"));
  check_wide_fits_ran(check(pts, NLP::number_of_neighbors(50u), "improved, K = 50 (wide fits of 2K points)"));
  check_wide_fits_ran(check(pts, NLP::combine(NLP::number_of_neighbors(20u), NLP::wide_fit_size(60u)),
                            "improved, K = 20, wide fits of 60"));
  NL_CHECK(check(pts, NLP::combine(NLP::number_of_neighbors(20u), NLP::move_fraction(0.4)),
                 "improved, move fraction 0.4").move_fraction == 0.4);
  check(pts, CGAL::parameters::default_values(), "default call (settings from the data)");
  return nonlocal_test_result();
#endif
}
