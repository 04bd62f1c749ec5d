// The point loop of every stage: each index visited once, in the given visit order or by index,
// and a stop that ends the stage at the point whose advance() refused (sequential) or at the next
// point of every parallel block.
#include <CGAL/Nonlocal_smoothing/internal/common/point_loop.h>
#include "test_support.h"

#include <algorithm>
#include <atomic>
#include <numeric>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

template <typename Tag>
static void every_point_once(std::size_t n, const std::vector<NL::Index>& order)
{
  std::vector<std::atomic<int> > seen(n);
  NL::No_progress always;
  NL_CHECK(NL::for_each_point<Tag>(n, order, always, [&](NL::Index i) { ++seen[i]; }));
  NL_CHECK(std::all_of(seen.begin(), seen.end(), [](const std::atomic<int>& s) { return s == 1; }));
}

int main()
{
  const std::size_t n = 10000;
  std::vector<NL::Index> order(n);
  std::iota(order.begin(), order.end(), NL::Index(0));
  std::reverse(order.begin(), order.end());
  every_point_once<CGAL::Sequential_tag>(n, {});
  every_point_once<CGAL::Sequential_tag>(n, order);
  every_point_once<CGAL::Parallel_if_available_tag>(n, {});
  every_point_once<CGAL::Parallel_if_available_tag>(n, order);

  // Sequential: the visit order is followed, and the 101st advance() stops the stage before its point.
  {
    std::vector<NL::Index> visited;
    std::size_t calls = 0;
    auto stop_after_100 = [&calls]() { return ++calls <= 100; };
    NL_CHECK(!NL::for_each_point<CGAL::Sequential_tag>(n, order, stop_after_100, [&](NL::Index i) { visited.push_back(i); }));
    NL_CHECK(calls == 101 && visited.size() == 100 && std::equal(visited.begin(), visited.end(), order.begin()));
  }
  // Parallel: once advance() refuses, every later call refuses too (as Progress does); only the
  // points whose advance() accepted are visited.
  {
    std::atomic<std::size_t> calls(0), accepted(0), visited(0);
    std::atomic<bool> refused(false);
    auto stop_after_100 = [&]() {
      if(++calls > 100)
        refused = true;
      if(refused)
        return false;
      ++accepted;
      return true; };
    NL_CHECK(!NL::for_each_point<CGAL::Parallel_if_available_tag>(n, stop_after_100, [&](NL::Index) { ++visited; }));
    NL_CHECK(visited == accepted && visited <= 100);
  }
  return nonlocal_test_result();
}
