// `streaming_select()` returns the value `std::nth_element` puts at every tested rank, on values of
// both signs, on many ties, on values that share their high bits (near 1, differing in the last
// bits), with zeros, subnormals and infinities, on one and two values; `streaming_median()` is
// `median_of()`. Hand case.
#include <CGAL/Nonlocal_smoothing/internal/improved/normal_noise_estimation.h>
#include <CGAL/Nonlocal_smoothing/internal/common/streaming_median.h>
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

// Number of ranks (all of them for short inputs, some for long ones) where the selection differs
// from nth_element's.
static std::size_t wrong_ranks(const std::vector<double>& v)
{
  std::size_t wrong = 0;
  const std::size_t step = v.size() > 200 ? v.size() / 97 : 1;
  for(std::size_t nth = 0; nth < v.size(); nth += step)
  {
    std::vector<double> sorted = v;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(nth), sorted.end());
    const double got = NL::streaming_select(v.size(), nth, [&](std::size_t i) { return v[i]; });
    wrong += got == sorted[nth] ? 0 : 1;
  }
  const double median = NL::streaming_median(v.size(), [&](std::size_t i) { return v[i]; });
  wrong += median == NL::median_of(v) ? 0 : 1;
  return wrong;
}

int main()
{
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss(0., 3.);
  std::vector<double> mixed(20001);
  for(double& x : mixed) x = gauss(rng);
  NL_CHECK(wrong_ranks(mixed) == 0);

  std::vector<double> ties(5000);
  for(double& x : ties) x = double(rng() % 7) * 0.25;
  NL_CHECK(wrong_ranks(ties) == 0);

  // Equal in their first 48 bits: only the last pass tells them apart.
  std::vector<double> close(3000);
  for(double& x : close) x = 1. + double(rng() % 50000) * std::numeric_limits<double>::epsilon();
  NL_CHECK(wrong_ranks(close) == 0);

  std::vector<double> special = {0., 1e-310, -1e-310, std::numeric_limits<double>::infinity(), 5., -5.,
                                 -std::numeric_limits<double>::infinity(), 1e-310, 3., 0.};
  NL_CHECK(wrong_ranks(special) == 0);
  NL_CHECK(wrong_ranks(std::vector<double>(7, 2.5)) == 0);
  NL_CHECK(wrong_ranks({4.}) == 0);
  NL_CHECK(wrong_ranks({4., -1.}) == 0);

  // Hand case: the median of 3, 1, 2, 5, 4 is 3; of nothing, 0.
  const std::vector<double> hand = {3., 1., 2., 5., 4.};
  NL_CHECK(NL::streaming_median(hand.size(), [&](std::size_t i) { return hand[i]; }) == 3.);
  NL_CHECK(NL::streaming_select(hand.size(), 0, [&](std::size_t i) { return hand[i]; }) == 1.);
  NL_CHECK(NL::streaming_select(hand.size(), 4, [&](std::size_t i) { return hand[i]; }) == 5.);
  NL_CHECK(NL::streaming_median(0, [&](std::size_t) { return 1.; }) == 0.);
  return nonlocal_test_result();
}
