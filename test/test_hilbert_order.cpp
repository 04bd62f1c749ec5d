// The Hilbert order of the improved variant's points: a walk along the cube's edges on its eight
// corners, a short path through a random cloud, and the stored order with the input map following it.
#include <CGAL/Nonlocal_smoothing/internal/common/hilbert_order.h>
#include "random_clouds.h"
#include "test_support.h"

#include <algorithm>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;
using V = Eigen::Vector3d;
typedef CGAL::Simple_cartesian<double>::Point_3 Point;

std::vector<NL::Index> order_of(const std::vector<V>& p)
{
  return NL::hilbert_order(p.size(), [&p](NL::Index i) { return Point(p[i].x(), p[i].y(), p[i].z()); });
}

bool is_permutation_of_indices(std::vector<NL::Index> order)
{
  std::sort(order.begin(), order.end());
  for(std::size_t i = 0; i < order.size(); ++i)
    if(order[i] != i)
      return false;
  return true;
}

double path_length(const std::vector<V>& p, const std::vector<NL::Index>& order)
{
  double s = 0.;
  for(std::size_t r = 1; r < order.size(); ++r)
    s += (p[order[r]] - p[order[r - 1]]).norm();
  return s;
}

int main()
{
  // The eight corners of a cube, scrambled: a Hilbert curve visits them along edges, so that
  // consecutive corners differ in exactly one coordinate.
  const std::vector<V> corners = { V(1, 1, 0), V(0, 0, 0), V(1, 0, 1), V(0, 1, 1),
                                   V(1, 0, 0), V(0, 1, 0), V(1, 1, 1), V(0, 0, 1) };
  const std::vector<NL::Index> walk = order_of(corners);
  NL_CHECK(walk.size() == 8 && is_permutation_of_indices(walk));
  for(std::size_t r = 1; r < walk.size(); ++r)
    NL_CHECK_NEAR((corners[walk[r]] - corners[walk[r - 1]]).squaredNorm(), 1., 0.);

  // A random cloud: the path through it in Hilbert order is a fraction of the path in random
  // order (about n^(2/3) steps of the spacing against n steps of the cube's size).
  const std::vector<V> cloud = random_cube_points(4000, 7);
  const std::vector<NL::Index> order = order_of(cloud);
  NL_CHECK(is_permutation_of_indices(order));
  NL_CHECK(path_length(cloud, order) < 0.2 * path_length(cloud, NL::iota_indices(cloud.size())));

  // Stored in that order, without repeats: every input point finds its position.
  NL::Distinct_positions plain = NL::distinct_positions(cloud);
  NL::sort_along_hilbert_curve(plain);
  NL_CHECK(plain.points.size() == cloud.size() && plain.representative.size() == cloud.size());
  for(std::size_t r = 0; r < order.size(); ++r)
    NL_CHECK(plain.points[r] == cloud[order[r]]);
  bool found = true;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    found = found && plain.points[plain[i]] == cloud[i];
  NL_CHECK(found);

  // With repeats: each distinct position once, in Hilbert order, and every copy mapped to it.
  std::vector<V> repeated = cloud;
  for(std::size_t c = 0; c < 500; ++c)
    repeated.push_back(cloud[(c * 37) % cloud.size()]);
  NL::Distinct_positions merged = NL::distinct_positions(repeated);
  NL::sort_along_hilbert_curve(merged);
  NL_CHECK(merged.points.size() == cloud.size());
  bool mapped = true;
  for(std::size_t i = 0; i < repeated.size(); ++i)
    mapped = mapped && merged.points[merged[i]] == repeated[i];
  NL_CHECK(mapped);
  NL_CHECK(path_length(merged.points, NL::iota_indices(cloud.size())) == path_length(cloud, order));

  // Nothing to sort.
  NL::Distinct_positions none = NL::distinct_positions(std::vector<V>());
  NL::sort_along_hilbert_curve(none);
  NL_CHECK(none.points.empty() && none.representative.empty());
  return nonlocal_test_result();
}
