// Stage 3: the grid search in descriptor space returns exactly the brute-force set
// {j : |v_i - v_j| < theta}, in increasing search position, and the cap keeps the nearest ones, also
// when tens of thousands of descriptors are identical (which a KD-tree over the patches could not
// split: it recursed once per copy and overflowed the stack; the grid must not recurse either). With
// NONLOCAL_SANITIZER_RUN set (the sanitizer job), 50k copies instead of 200k, on the 1 MB stack
// the search runs on. Queries in any order, with one scratch buffer shared by two searches, return
// the same positions; descriptors spread far apart, non-finite ones and the strict threshold too.
#include <CGAL/Nonlocal_smoothing/internal/paper/similar_patch_search.h>
#include "test_support.h"

#include <algorithm>
#include <cstdlib>
#include <random>
#include <functional>
#include <limits>
#include <thread>
#if defined(__unix__) || defined(__APPLE__)
#include <pthread.h>
#endif

namespace NL = CGAL::Nonlocal_smoothing::internal;
typedef NL::Similar_patch_search<3> Search;

// Every j with |v_i - v_j|^2 < theta^2, the search's strict test, by a scan of all pairs.
static std::vector<NL::Index> brute_force(const std::vector<Search::Descriptor>& v, std::size_t i, double theta)
{
  std::vector<NL::Index> out;
  for(std::size_t j = 0; j < v.size(); ++j)
  {
    const double dx = v[i][0] - v[j][0], dy = v[i][1] - v[j][1], dz = v[i][2] - v[j][2];
    if(dx * dx + dy * dy + dz * dz < theta * theta)
      out.push_back(NL::Index(j));
  }
  return out;
}

// The patches `search` finds similar to patch i, as sorted indices; their positions must increase.
static std::vector<NL::Index> similar_indices(const Search& search, std::size_t i, Search::Scratch& scratch)
{
  std::vector<NL::Index> found;
  search.find(i, 0, found, scratch);
  NL_CHECK(std::is_sorted(found.begin(), found.end()));
  std::vector<NL::Index> indices;
  for(NL::Index p : found)
    indices.push_back(search.index_of(p));
  std::sort(indices.begin(), indices.end());
  return indices;
}

// Runs `f` on a thread with a 1 MB stack, smaller than a TBB worker's (4 MB on 64-bit): a search
// whose recursion grows with the number of identical descriptors overflows it, one whose depth is
// logarithmic does not.
static void run_on_small_stack(const std::function<void()>& f)
{
#if defined(__unix__) || defined(__APPLE__)
  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  pthread_attr_setstacksize(&attributes, std::size_t(1) << 20);
  pthread_t thread;
  auto trampoline = [](void* arg) -> void* { (*static_cast<const std::function<void()>*>(arg))(); return nullptr; };
  NL_CHECK(pthread_create(&thread, &attributes, trampoline, const_cast<std::function<void()>*>(&f)) == 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attributes);
#else
  std::thread worker(f);
  worker.join();
#endif
}

// Many identical descriptors among distinct ones, built and searched on a small stack: range and
// capped queries against brute force.
static void check_identical_descriptors()
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0., 1.);
  const std::size_t copies = std::getenv("NONLOCAL_SANITIZER_RUN") != nullptr ? 50000 : 200000;
  const Search::Descriptor repeated = {{ 0.25, 0.125, 0.0625 }};
  std::vector<Search::Descriptor> v;
  for(std::size_t i = 0; i < 2000; ++i)
    v.push_back({{ u(rng), 0.5 * u(rng), 0.1 * u(rng) }});
  // Copies interleaved with distinct descriptors, and a second, smaller group: group members are
  // not contiguous in the input.
  for(std::size_t i = 0; i < copies; ++i)
    v.insert(v.begin() + std::ptrdiff_t((i * 7919) % v.size()), repeated);
  const Search::Descriptor second = {{ repeated[0] + 0.01, repeated[1], repeated[2] }};
  for(std::size_t i = 0; i < 300; ++i)
    v.insert(v.begin() + std::ptrdiff_t((i * 104729) % v.size()), second);

  std::size_t first_copy = 0;
  while(v[first_copy] != repeated)
    ++first_copy;
  std::size_t last_copy = v.size() - 1;
  while(v[last_copy] != repeated)
    --last_copy;
  std::size_t a_second = 0;
  while(v[a_second] != second)
    ++a_second;
  std::vector<std::size_t> queries = { first_copy, last_copy, a_second };
  for(std::size_t i = 0; i < v.size(); i += v.size() / 40)
    queries.push_back(i);

  bool done = false;
  run_on_small_stack([&]()
  {
    const double theta = 0.05;
    const Search search(v, theta);
    NL_CHECK(search.size() == v.size());
    for(std::size_t i = 0; i < v.size(); ++i)
      NL_CHECK(search.index_of(search.position_of(NL::Index(i))) == i);

    std::vector<NL::Index> found;
    Search::Scratch scratch;
    for(std::size_t i : queries)
    {
      const std::vector<NL::Index> expected = brute_force(v, i, theta);
      search.find(i, 0, found, scratch);
      NL_CHECK(std::is_sorted(found.begin(), found.end())); // intervals are scanned in increasing order
      std::vector<NL::Index> indices;
      for(NL::Index p : found)
        indices.push_back(search.index_of(p));
      std::sort(indices.begin(), indices.end());
      NL_CHECK(indices == expected);

      // Capped: as many as the cap allows, none farther than one left out, the query included.
      for(std::size_t cap : { std::size_t(1), std::size_t(40), std::size_t(5000), copies + 1000 })
      {
        search.find(i, cap, found, scratch);
        std::vector<double> all;
        for(NL::Index j : expected)
          all.push_back(NL::squared_descriptor_distance(v[i], v[j]));
        std::sort(all.begin(), all.end());
        NL_CHECK(found.size() == (std::min)(cap, all.size()));
        NL_CHECK(std::is_sorted(found.begin(), found.end()));
        NL_CHECK(std::adjacent_find(found.begin(), found.end()) == found.end());
        NL_CHECK(std::count(found.begin(), found.end(), search.position_of(NL::Index(i))) == 1);
        double farthest = 0.;
        for(NL::Index p : found)
        {
          const double d2 = NL::squared_descriptor_distance(v[i], v[search.index_of(p)]);
          NL_CHECK(d2 < theta * theta);
          farthest = (std::max)(farthest, d2);
        }
        if(all.size() > cap)
          NL_CHECK(farthest <= all[cap]);
      }
    }
    done = true;
  });
  NL_CHECK(done);

  // Only identical descriptors.
  done = false;
  run_on_small_stack([&]()
  {
    const std::vector<Search::Descriptor> same(copies, repeated);
    const Search all_same(same, 0.01);
    std::vector<NL::Index> found;
    Search::Scratch scratch;
    all_same.find(123, 0, found, scratch);
    NL_CHECK(found.size() == same.size());
    all_same.find(copies - 1, 10, found, scratch);
    NL_CHECK(found.size() == 10);
    NL_CHECK(std::count(found.begin(), found.end(), all_same.position_of(NL::Index(copies - 1))) == 1);
    done = true;
  });
  NL_CHECK(done);
}

int main()
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0., 1.);
  std::vector<Search::Descriptor> v(1500);
  for(auto& d : v)
    d = {{ u(rng), 0.5 * u(rng), 0.1 * u(rng) }};
  // Exact ties and duplicates must not confuse the search.
  v[10] = v[11];
  v[12] = {{ v[13][0] + 0.05, v[13][1], v[13][2] }};

  for(double theta : { 0.02, 0.05, 0.2 })
  {
    const Search search(v, theta);
    Search::Scratch scratch;
    for(std::size_t i = 0; i < v.size(); ++i)
    {
      const std::vector<NL::Index> indices = similar_indices(search, i, scratch);
      NL_CHECK(indices == brute_force(v, i, theta));
      NL_CHECK(std::count(indices.begin(), indices.end(), NL::Index(i)) == 1);
    }
    // Positions and indices are inverse permutations.
    for(std::size_t i = 0; i < v.size(); ++i)
      NL_CHECK(search.index_of(search.position_of(NL::Index(i))) == i);
  }

  // Queries in any order: the same positions, in increasing order, also with two searches sharing
  // one scratch buffer (stale intervals must not be read) and descriptors spread over 60 times
  // theta, with one far outlier that stretches the grid's extent.
  {
    std::vector<Search::Descriptor> spread = v;
    for(std::size_t i = 0; i < spread.size(); i += 5)
      spread[i] = {{ 3. * u(rng), 3. * u(rng), 3. * u(rng) }};
    spread[7] = {{ 1e6, -1e6, 0.5 }};
    for(double theta : { 0.05, 0.2 })
    {
      const Search search(spread, theta), other(v, theta);
      std::vector<std::vector<NL::Index> > expected(spread.size());
      Search::Scratch scratch;
      for(std::size_t i = 0; i < spread.size(); ++i)
      {
        search.find(i, 0, expected[i], scratch);
        std::vector<NL::Index> indices;
        for(NL::Index p : expected[i])
          indices.push_back(search.index_of(p));
        std::sort(indices.begin(), indices.end());
        NL_CHECK(indices == brute_force(spread, i, theta));
        NL_CHECK(std::is_sorted(expected[i].begin(), expected[i].end()));
      }
      std::vector<NL::Index> found, unused;
      for(std::size_t step = 0; step < spread.size(); ++step)
      {
        const std::size_t i = (step * 613) % spread.size(); // 613 is prime to the size: a permutation
        search.find(i, 0, found, scratch);
        NL_CHECK(found == expected[i]);
        other.find(i, 0, unused, scratch);
      }
    }
  }

  // A theta so small against the extent that the grid needs more than 2^21 cells per axis: the
  // cells grow, the sets stay exact.
  {
    std::vector<Search::Descriptor> wide = v;
    wide[0] = {{ 1e3, 0., 0. }};
    const double theta = 1e-4;
    const Search search(wide, theta);
    Search::Scratch scratch;
    for(std::size_t i = 0; i < wide.size(); i += 7)
      NL_CHECK(similar_indices(search, i, scratch) == brute_force(wide, i, theta));
  }

  // A lattice of spacing theta / 2: distances of exactly theta (excluded) and just below it, and
  // descriptors on (or a hair off) the cell boundaries, where a trimmed column must still be scanned.
  {
    std::vector<Search::Descriptor> lattice;
    const double theta = 0.2;
    for(int a = 0; a < 9; ++a)
      for(int b = 0; b < 9; ++b)
        for(int c = 0; c < 9; ++c)
        {
          lattice.push_back({{ 0.1 * a, 0.1 * b, 0.1 * c }});
          lattice.push_back({{ 0.1 * a * (1. + 1e-12), 0.1 * b - 1e-13, std::nextafter(0.1 * c, 1.) }});
        }
    const Search search(lattice, theta);
    Search::Scratch scratch;
    for(std::size_t i = 0; i < lattice.size(); ++i)
      NL_CHECK(similar_indices(search, i, scratch) == brute_force(lattice, i, theta));
  }

  // Non-finite descriptors are similar to nothing, not even to themselves, and hide no other patch.
  {
    std::vector<Search::Descriptor> odd = v;
    odd[3][1] = std::numeric_limits<double>::quiet_NaN();
    odd[4][0] = std::numeric_limits<double>::infinity();
    const Search search(odd, 0.2);
    std::vector<NL::Index> found;
    Search::Scratch scratch;
    search.find(3, 0, found, scratch);
    NL_CHECK(found.empty());
    search.find(4, 0, found, scratch);
    NL_CHECK(found.empty());
    for(std::size_t i = 5; i < odd.size(); i += 11)
      NL_CHECK(similar_indices(search, i, scratch) == brute_force(odd, i, 0.2));
  }

  // Strictness: a descriptor at distance exactly theta is not similar.
  std::vector<Search::Descriptor> w = {{{ 0., 0., 0. }}, {{ 0.5, 0., 0. }}, {{ 0.25, 0., 0. }}};
  const Search strict(w, 0.5);
  std::vector<NL::Index> found;
  Search::Scratch scratch;
  strict.find(0, 0, found, scratch);
  NL_CHECK(found.size() == 2);

  // Cap: the `cap` nearest in descriptor space, returned in increasing position.
  const double theta = 0.2;
  const Search search(v, theta);
  for(std::size_t i = 0; i < v.size(); i += 37)
  {
    const std::size_t cap = 25;
    search.find(i, cap, found, scratch);
    std::vector<std::pair<double, NL::Index> > all;
    for(NL::Index j : brute_force(v, i, theta))
      all.emplace_back(NL::squared_descriptor_distance(v[i], v[j]), j);
    std::sort(all.begin(), all.end());
    NL_CHECK(found.size() == (std::min)(cap, all.size()));
    NL_CHECK(std::is_sorted(found.begin(), found.end()));
    double farthest = 0.;
    for(NL::Index p : found)
      farthest = (std::max)(farthest, NL::squared_descriptor_distance(v[i], v[search.index_of(p)]));
    if(all.size() > cap)
      NL_CHECK(farthest <= all[cap].first); // nothing closer was left out
    // Exactly the brute-force choice: by distance, the query first among equals, then by position.
    std::vector<std::pair<std::pair<double, int>, NL::Index> > ranked;
    for(NL::Index j : brute_force(v, i, theta))
      ranked.push_back({ { NL::squared_descriptor_distance(v[i], v[j]), j == i ? 0 : 1 }, search.position_of(j) });
    std::sort(ranked.begin(), ranked.end());
    std::vector<NL::Index> chosen;
    for(std::size_t c = 0; c < (std::min)(cap, ranked.size()); ++c)
      chosen.push_back(ranked[c].second);
    std::sort(chosen.begin(), chosen.end());
    NL_CHECK(found == chosen);
  }

  // Ties at the cap (v[10] and v[11] are identical): the query itself is kept first.
  {
    std::vector<Search::Descriptor> ties(30, v[10]);
    const Search tied(ties, 0.2);
    for(std::size_t i : { std::size_t(0), std::size_t(17), std::size_t(29) })
    {
      tied.find(i, 3, found, scratch);
      NL_CHECK(found.size() == 3);
      NL_CHECK(std::count(found.begin(), found.end(), tied.position_of(NL::Index(i))) == 1);
    }
  }

  check_identical_descriptors();
  return nonlocal_test_result();
}
