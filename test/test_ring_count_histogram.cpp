// The descriptors' ring counts as a histogram (`Ring_count_histogram`): every ring's median is the
// count `median_of()` finds among the counts themselves, for odd and even numbers of patches, with
// counts at 0 and at the maximum, added from two threads at once; no patch: 0. Hand case.
#include <CGAL/Nonlocal_smoothing/internal/improved/normal_noise_estimation.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/ring_count_histogram.h>
#include "test_support.h"

#include <random>
#include <thread>

namespace NL = CGAL::Nonlocal_smoothing::internal;
typedef NL::Ring_count_histogram<2> Histogram;
typedef std::array<std::uint32_t, 2> Counts;

static void check_against_median_of(const std::vector<Counts>& counts, std::size_t max_count)
{
  Histogram h(max_count);
  // Two threads, each adding every other patch.
  auto add = [&](std::size_t first) { for(std::size_t i = first; i < counts.size(); i += 2) h.add(counts[i]); };
  std::thread a(add, 0), b(add, 1);
  a.join();
  b.join();
  for(std::size_t r = 0; r < 2; ++r)
  {
    std::vector<double> ring;
    for(const Counts& c : counts)
      ring.push_back(double(c[r]));
    NL_CHECK(h.median(r) == NL::median_of(ring));
  }
}

int main()
{
  // Hand case: ring 0 counts 5, 1, 3 (median 3); ring 1 counts 0, 7, 7 (median 7).
  Histogram h(7);
  NL_CHECK(h.median(0) == 0. && h.median(1) == 0.);
  h.add(Counts{{5, 0}});
  h.add(Counts{{1, 7}});
  h.add(Counts{{3, 7}});
  NL_CHECK(h.median(0) == 3.);
  NL_CHECK(h.median(1) == 7.);

  std::mt19937 rng(3);
  std::uniform_int_distribution<std::uint32_t> count(0, 120);
  for(std::size_t n : {1u, 2u, 1001u, 20000u})
  {
    std::vector<Counts> counts(n);
    for(Counts& c : counts)
      c = Counts{{count(rng), count(rng) / 10}};
    check_against_median_of(counts, 120);
  }
  return nonlocal_test_result();
}
