// The damping of the moves: the fraction by hand, the stage against a brute-force nearest-neighbour
// reference, moves of the noise's size untouched, fewer points than neighbours, sequential equal
// to parallel, and a stop from the progress.
#include <CGAL/Nonlocal_smoothing/internal/improved/move_damping.h>

#include "random_clouds.h"
#include "test_support.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

namespace {

// The same rule by brute force: every distance sorted, the k nearest points' squared moves averaged.
std::vector<Eigen::Vector3d> reference(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& q,
                                       double sigma, const NL::Move_damping& damping)
{
  const std::size_t n = p.size(), k = (std::min)(std::size_t(damping.neighbors), n);
  std::vector<Eigen::Vector3d> out(q);
  for(std::size_t i = 0; i < n; ++i)
  {
    std::vector<std::pair<double, std::size_t> > d;
    for(std::size_t j = 0; j < n; ++j)
      d.emplace_back((p[i] - p[j]).squaredNorm(), j);
    std::sort(d.begin(), d.end());
    double sum = 0.;
    for(std::size_t m = 0; m < k; ++m)
      sum += double(float((q[d[m].second] - p[d[m].second]).squaredNorm()));
    const double mean = sum / double(k), allowed = damping.threshold * damping.threshold * sigma * sigma;
    if(mean > allowed)
      out[i] = p[i] + (allowed / mean) * (q[i] - p[i]);
  }
  return out;
}

double largest_difference(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b)
{
  double m = 0.;
  for(std::size_t i = 0; i < a.size(); ++i)
    m = (std::max)(m, (a[i] - b[i]).norm());
  return m;
}

template <typename Tag>
std::vector<Eigen::Vector3d> damped(const std::vector<Eigen::Vector3d>& p, std::vector<Eigen::Vector3d> q,
                                    double sigma, const NL::Move_damping& damping)
{
  const NL::Neighbor_index index(p);
  NL::No_progress progress;
  NL_CHECK(NL::damp_moves<Tag>(p, index, sigma, damping, progress, q));
  return q;
}

} // namespace

int main()
{
  // The fraction by hand: threshold 1.5, sigma 2 allow a mean squared move of 9.
  const NL::Move_damping rule;
  NL_CHECK(rule.active());
  NL_CHECK_NEAR(rule.fraction(4., 2.), 1., 0.);
  NL_CHECK_NEAR(rule.fraction(9., 2.), 1., 0.);
  NL_CHECK_NEAR(rule.fraction(36., 2.), 0.25, 1e-15);
  NL::Move_damping off;
  off.threshold = 0.;
  NL_CHECK(!off.active());

  // A random cloud whose moves are large in one half (x > 0) and of the noise's size in the other.
  const double sigma = 0.01;
  const std::vector<Eigen::Vector3d> p = random_cube_points(600, 7), directions = random_cube_points(600, 8);
  std::vector<Eigen::Vector3d> q;
  for(std::size_t i = 0; i < p.size(); ++i)
    q.push_back(p[i] + (p[i].x() > 0. ? 6. * sigma : sigma) * directions[i]);
  const std::vector<Eigen::Vector3d> expected = reference(p, q, sigma, rule);
  const std::vector<Eigen::Vector3d> sequential = damped<CGAL::Sequential_tag>(p, q, sigma, rule);
  NL_CHECK(largest_difference(sequential, expected) < 1e-12);
  // Far inside the large half the moves are shortened, far inside the other they are kept.
  std::size_t shortened = 0, kept = 0, large = 0, small = 0;
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    const bool moved_less = (sequential[i] - p[i]).norm() < (q[i] - p[i]).norm() * (1. - 1e-12);
    if(p[i].x() > 0.5) { ++large; shortened += moved_less ? 1 : 0; }
    if(p[i].x() < -0.5) { ++small; kept += (sequential[i] == q[i]) ? 1 : 0; }
  }
  NL_CHECK(large > 100 && shortened == large);
  NL_CHECK(small > 100 && kept == small);
#ifdef CGAL_LINKED_WITH_TBB
  NL_CHECK(damped<CGAL::Parallel_tag>(p, q, sigma, rule) == sequential);
#endif

  // Moves all within the threshold: nothing changes, to the bit.
  std::vector<Eigen::Vector3d> quiet;
  for(const Eigen::Vector3d& x : p)
    quiet.push_back(x + Eigen::Vector3d(0., 0., 1.4 * sigma));
  NL_CHECK(damped<CGAL::Sequential_tag>(p, quiet, sigma, rule) == quiet);

  // Fewer points than neighbours: the mean runs over all of them. Moves of 3 sigma along z:
  // the fraction is (1.5 / 3)^2.
  const std::vector<Eigen::Vector3d> few(p.begin(), p.begin() + 5);
  std::vector<Eigen::Vector3d> few_moved;
  for(const Eigen::Vector3d& x : few)
    few_moved.push_back(x + Eigen::Vector3d(0., 0., 3. * sigma));
  const std::vector<Eigen::Vector3d> few_damped = damped<CGAL::Sequential_tag>(few, few_moved, sigma, rule);
  for(std::size_t i = 0; i < few.size(); ++i)
    NL_CHECK_NEAR(few_damped[i].z() - few[i].z(), 0.25 * 3. * sigma, 1e-9);

  // A progress that stops at once ends the stage with false.
  {
    const NL::Neighbor_index index(p);
    auto stop = []() { return false; };
    std::vector<Eigen::Vector3d> r = q;
    NL_CHECK(!NL::damp_moves<CGAL::Sequential_tag>(p, index, sigma, rule, stop, r));
  }
  return nonlocal_test_result();
}
