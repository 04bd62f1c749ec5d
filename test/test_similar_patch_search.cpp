// Stage 3: the KD-tree fuzzy-sphere search in descriptor space returns exactly the brute-force
// set {j : |v_i - v_j| < theta}, and the cap keeps the nearest ones.
#include <CGAL/Nonlocal_smoothing/internal/similar_patch_search.h>
#include "test_support.h"

#include <algorithm>
#include <random>

namespace NL = CGAL::Nonlocal_smoothing::internal;
typedef NL::Similar_patch_search<3> Search;

static std::vector<NL::Index> brute_force(const std::vector<Search::Descriptor>& v, std::size_t i, double theta)
{
  std::vector<NL::Index> out;
  for(std::size_t j = 0; j < v.size(); ++j)
  {
    const double d = std::sqrt((v[i][0] - v[j][0]) * (v[i][0] - v[j][0]) + (v[i][1] - v[j][1]) * (v[i][1] - v[j][1]) +
                               (v[i][2] - v[j][2]) * (v[i][2] - v[j][2]));
    if(d < theta)
      out.push_back(NL::Index(j));
  }
  return out;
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
    std::vector<NL::Index> found;
    Search::Scratch scratch;
    for(std::size_t i = 0; i < v.size(); ++i)
    {
      search.find(i, 0, found, scratch);
      std::vector<NL::Index> indices;
      for(NL::Index p : found)
        indices.push_back(search.index_of(p));
      std::sort(indices.begin(), indices.end());
      NL_CHECK(indices == brute_force(v, i, theta));
      NL_CHECK(std::count(indices.begin(), indices.end(), NL::Index(i)) == 1);
    }
    // Positions and indices are inverse permutations.
    for(std::size_t i = 0; i < v.size(); ++i)
      NL_CHECK(search.index_of(search.position_of(NL::Index(i))) == i);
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
  }
  return nonlocal_test_result();
}
