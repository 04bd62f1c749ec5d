// Progress reporting: counts, the stop flag, a callback that outlives the pack it came from, and an
// exception that unwinds while the progress thread of Parallel_tag runs.
#include <CGAL/Nonlocal_smoothing/internal/common/progress.h>
#include "test_support.h"

#include <array>
#include <functional>
#include <stdexcept>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

// A callback whose captured state is too large for std::function's small buffer, created as a
// temporary: the progress object must keep its own copy.
static std::function<bool(double)> recorder(std::vector<double>& seen, double stop_at)
{
  std::array<double, 6> pad{{0, 0, 0, 0, 0, 0}};
  return [&seen, stop_at, pad](double x) { seen.push_back(x + pad[5]); return x < stop_at; };
}

int main()
{
  {
    std::vector<double> seen;
    NL::Progress<CGAL::Sequential_tag> progress(recorder(seen, 2.), 10);
    for(int i = 0; i < 10; ++i)
      NL_CHECK(progress.advance());
    progress.finish();
    // The sequential wrapper calls back before every unit: 0, 0.1, ..., 0.9.
    NL_CHECK(seen.size() == 10 && seen.front() == 0. && std::abs(seen.back() - 0.9) < 1e-12);
    NL_CHECK(!progress.stopped());
  }
  {
    // Stops at 0.5: the sixth call returns false, and every later advance() is refused without
    // calling back again.
    std::vector<double> seen;
    NL::Progress<CGAL::Sequential_tag> progress(recorder(seen, 0.5), 10);
    int accepted = 0;
    for(int i = 0; i < 10; ++i)
      accepted += progress.advance() ? 1 : 0;
    NL_CHECK(accepted == 5 && progress.stopped() && seen.size() == 6);
    progress.skip(3);
    progress.finish();
  }
  {
    // A callback that throws stops the run like `false`; finish() rethrows its exception.
    NL::Progress<CGAL::Sequential_tag> progress([](double x) -> bool {
      if(x >= 0.3) throw std::runtime_error("from the callback");
      return true; }, 10);
    int accepted = 0;
    for(int i = 0; i < 10; ++i)
      accepted += progress.advance() ? 1 : 0;
    NL_CHECK(accepted == 3 && progress.stopped());
    bool rethrown = false;
    try { progress.finish(); } catch(const std::runtime_error&) { rethrown = true; }
    NL_CHECK(rethrown);
  }
#ifdef CGAL_LINKED_WITH_TBB
  {
    // The same on the progress thread of Parallel_tag, where an escaping exception would terminate.
    NL::Progress<CGAL::Parallel_tag> progress([](double) -> bool { throw std::runtime_error("thread"); }, 1000);
    while(progress.advance()) {}
    bool rethrown = false;
    try { progress.finish(); } catch(const std::runtime_error&) { rethrown = true; }
    NL_CHECK(rethrown && progress.stopped());
  }
  {
    // The progress thread reports 1 at the end.
    std::vector<double> seen;
    {
      NL::Progress<CGAL::Parallel_tag> progress(recorder(seen, 2.), 1000);
      for(int i = 0; i < 1000; ++i)
        progress.advance();
      progress.finish();
    }
    NL_CHECK(!seen.empty() && seen.back() == 1.);
  }
  {
    // An exception while the progress thread runs: the destructor stops and joins the thread
    // (destroying a joinable std::thread would call std::terminate).
    std::vector<double> seen;
    bool caught = false;
    try
    {
      NL::Progress<CGAL::Parallel_tag> progress(recorder(seen, 2.), 1000);
      progress.advance();
      throw std::bad_alloc();
    }
    catch(const std::bad_alloc&) { caught = true; }
    NL_CHECK(caught);
  }
#endif
  return nonlocal_test_result();
}
