// Repeated positions: hand-checked groups, first-occurrence order, and the identity without repeats.
#include <CGAL/Nonlocal_smoothing/internal/common/distinct_positions.h>
#include "test_support.h"

#include <random>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;
using V = Eigen::Vector3d;

int main()
{
  // a b a c b a, and -0 equal to +0.
  const std::vector<V> in = { V(1, 2, 3), V(0, 0, 1), V(1, 2, 3), V(-1, 5, 5), V(-0., 0, 1), V(1, 2, 3) };
  const NL::Distinct_positions d = NL::distinct_positions(in);
  NL_CHECK(d.points.size() == 3);
  NL_CHECK(d.points[0] == V(1, 2, 3) && d.points[1] == V(0, 0, 1) && d.points[2] == V(-1, 5, 5));
  const std::size_t expected[] = { 0, 1, 0, 2, 1, 0 };
  for(std::size_t i = 0; i < in.size(); ++i)
    NL_CHECK(d[i] == expected[i]);

  // Without repeats: the same positions in the same order, and the identity map.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<V> random;
  for(int i = 0; i < 1000; ++i)
    random.emplace_back(u(rng), u(rng), u(rng));
  const NL::Distinct_positions r = NL::distinct_positions(random);
  NL_CHECK(r.representative.empty() && r.points == random);
  NL_CHECK(r[0] == 0 && r[999] == 999);

  // Many copies of one position among others, against a brute-force grouping.
  std::vector<V> many = random;
  for(int c = 0; c < 20000; ++c)
    many.insert(many.begin() + (c * 7919) % many.size(), random[c % 3]);
  const NL::Distinct_positions m = NL::distinct_positions(many);
  NL_CHECK(m.points.size() == random.size());
  bool right = true;
  for(std::size_t i = 0; i < many.size(); ++i)
    right = right && m.points[m[i]] == many[i];
  NL_CHECK(right);
  // First-occurrence order: the first index mapped to each distinct position increases.
  std::vector<std::size_t> first(m.points.size(), many.size());
  for(std::size_t i = 0; i < many.size(); ++i)
    first[m[i]] = std::min(first[m[i]], i);
  bool ordered = true;
  for(std::size_t j = 1; j < first.size(); ++j)
    ordered = ordered && first[j - 1] < first[j];
  NL_CHECK(ordered);

  NL_CHECK(NL::distinct_positions(std::vector<V>()).points.empty());
  return nonlocal_test_result();
}
