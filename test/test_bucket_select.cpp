// The selection under the block search (`bucket_select`): the value of every rank equals the one
// std::nth_element finds, on even and clustered values, with many ties, all values equal, values on
// the range's ends, small inputs (ranked directly) and an empty range (lo == hi). Hand case.
#include <CGAL/Nonlocal_smoothing/internal/common/bucket_select.h>
#include "test_support.h"

#include <algorithm>
#include <random>

namespace NL = CGAL::Nonlocal_smoothing::internal;

static void check_every_rank(const std::vector<double>& values, double lo, double hi)
{
  std::vector<double> sorted(values);
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> counts;
  std::vector<double> scratch;
  const std::vector<double> before(values);
  for(std::size_t nth = 0; nth < values.size(); ++nth)
    NL_CHECK(NL::bucket_select(values.data(), values.size(), nth, lo, hi, counts, scratch) == sorted[nth]);
  NL_CHECK(values == before);
}

int main()
{
  // Hand case, 40 values 39, 38, ..., 0 in [0, 39]: rank r is r; ten buckets of four values.
  std::vector<double> line;
  for(int v = 39; v >= 0; --v)
    line.push_back(double(v));
  std::vector<std::uint32_t> counts;
  std::vector<double> scratch;
  NL_CHECK(NL::bucket_select(line.data(), line.size(), 0, 0., 39., counts, scratch) == 0.);
  NL_CHECK(NL::bucket_select(line.data(), line.size(), 17, 0., 39., counts, scratch) == 17.);
  NL_CHECK(NL::bucket_select(line.data(), line.size(), 39, 0., 39., counts, scratch) == 39.);
  NL_CHECK(counts.size() == 10);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> even(2., 5.);
  std::vector<double> v(500);
  for(double& x : v)
    x = even(rng);
  check_every_rank(v, 2., 5.);
  // Clustered near the top of a wider range, with the range's ends among the values.
  std::exponential_distribution<double> cluster(40.);
  for(double& x : v)
    x = (std::max)(0., 1. - cluster(rng));
  v[0] = 0.;
  v[1] = 1.;
  check_every_rank(v, 0., 1.);
  // Ties: a grid's squared distances, few distinct values.
  for(std::size_t j = 0; j < v.size(); ++j)
    v[j] = double((j * 7) % 13);
  check_every_rank(v, 0., 12.);
  // All equal; lo == hi; fewer values than a bucket count needs.
  check_every_rank(std::vector<double>(100, 3.), 3., 3.);
  check_every_rank(std::vector<double>(100, 3.), 0., 10.);
  check_every_rank(std::vector<double>{4., 1., 3.}, 0., 10.);
  return nonlocal_test_result();
}
