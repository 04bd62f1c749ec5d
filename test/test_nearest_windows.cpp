// The update's peer windows (`Nearest_windows`) and the block search under them
// (`Block_nearest_search`): every window holds the k nearest points of its point (same squared
// distances as a brute-force scan, so equidistant choices are right), its patch first, and does not
// depend on the order in which the points are visited (blocks entered in the middle, backwards,
// two objects interleaved), so sequential and parallel runs agree; the search gives the k - 1
// nearest other points with any block size. Hand case: a line of points at unequal gaps.
#include <CGAL/Nonlocal_smoothing/internal/nearest_windows.h>
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace NL = CGAL::Nonlocal_smoothing::internal;

static std::vector<Eigen::Vector3d> noisy_sphere(std::size_t n, double noise, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0., 1.);
  std::vector<Eigen::Vector3d> p(n);
  for(auto& q : p)
  {
    const Eigen::Vector3d d(g(rng), g(rng), g(rng));
    q = d.normalized() * (1. + noise * g(rng));
  }
  return p;
}

// A plane grid: many equidistant neighbours, so the k-th distance is almost always a tie.
static std::vector<Eigen::Vector3d> grid(std::size_t side)
{
  std::vector<Eigen::Vector3d> p;
  for(std::size_t x = 0; x < side; ++x)
    for(std::size_t y = 0; y < side; ++y)
      p.emplace_back(double(x), double(y), 0.);
  return p;
}

static std::vector<double> sorted_squared_distances(const std::vector<Eigen::Vector3d>& pts, NL::Index i,
                                                    const NL::Index* begin, const NL::Index* end)
{
  std::vector<double> d;
  for(const NL::Index* it = begin; it != end; ++it)
    d.push_back((pts[*it] - pts[i]).squaredNorm());
  std::sort(d.begin(), d.end());
  return d;
}

static std::vector<double> brute_force_nearest(const std::vector<Eigen::Vector3d>& pts, NL::Index i, std::size_t k)
{
  std::vector<double> d;
  for(const Eigen::Vector3d& q : pts)
    d.push_back((q - pts[i]).squaredNorm());
  std::partial_sort(d.begin(), d.begin() + std::ptrdiff_t(k), d.end());
  d.resize(k);
  return d;
}

// All windows, visiting the ranks in `ranks`' order, indexed by rank.
static std::vector<std::vector<NL::Index> > windows_in_order(const NL::Nearest_windows<>& w,
                                                             const std::vector<std::size_t>& ranks)
{
  std::vector<std::vector<NL::Index> > rows(ranks.size());
  std::vector<NL::Index> row(w.size());
  for(std::size_t r : ranks)
  {
    const NL::Index m = w.query(r, row.data());
    rows[r].assign(row.begin(), row.begin() + m);
  }
  return rows;
}

static void check_cloud(const std::vector<Eigen::Vector3d>& pts, unsigned int patch_k, unsigned int window_k,
                        std::size_t check_every)
{
  const NL::Neighbor_index index(pts);
  NL::Patches patches;
  NL::No_progress always;
  NL::compute_patches<CGAL::Sequential_tag>(index, patch_k, 0., always, patches);
  const NL::Nearest_windows windows(index, patches, window_k);
  const std::size_t n = pts.size();
  NL_CHECK(windows.size() == (std::min<std::size_t>)(window_k, n));

  std::vector<std::size_t> forward(n);
  for(std::size_t r = 0; r < n; ++r)
    forward[r] = r;
  const std::vector<std::vector<NL::Index> > rows = windows_in_order(windows, forward);
  for(std::size_t r = 0; r < n; r += check_every)
  {
    const NL::Index i = windows.point_at(r);
    const std::vector<NL::Index>& row = rows[r];
    NL_CHECK(row.size() == windows.size());
    // Distinct points, the patch first.
    std::vector<NL::Index> sorted(row);
    std::sort(sorted.begin(), sorted.end());
    NL_CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    NL_CHECK(std::equal(patches.begin(i), patches.end(i), row.begin()));
    NL_CHECK(sorted_squared_distances(pts, i, row.data(), row.data() + row.size()) ==
             brute_force_nearest(pts, i, windows.size()));
  }

  // Backwards (every block entered at its end), then a second object interleaved with a third:
  // the same rows.
  std::vector<std::size_t> backward(forward.rbegin(), forward.rend());
  NL_CHECK(windows_in_order(windows, backward) == rows);
  const NL::Nearest_windows other(index, patches, window_k);
  std::vector<NL::Index> a(windows.size()), b(windows.size());
  for(std::size_t r = 0; r < n; r += 3)
  {
    const NL::Index ma = windows.query(r, a.data());
    const NL::Index mb = other.query(n - 1 - r, b.data());
    NL_CHECK(std::vector<NL::Index>(a.begin(), a.begin() + ma) == rows[r]);
    NL_CHECK(std::vector<NL::Index>(b.begin(), b.begin() + mb) == rows[n - 1 - r]);
  }

  // The search under the windows, with blocks of 1 (every point its own leader), 7 and 200 points:
  // the k - 1 nearest other points.
  for(unsigned int block : {1u, 7u, 200u})
  {
    const NL::Block_nearest_search search(index, patches.visit_order, window_k, block);
    for(std::size_t r = 0; r < n; r += check_every)
    {
      const NL::Index i = search.point_at(r);
      const std::vector<NL::Index>& others = search.others(r);
      NL_CHECK(others.size() + 1 == search.size());
      NL_CHECK(std::find(others.begin(), others.end(), i) == others.end());
      std::vector<NL::Index> with_i(others);
      with_i.push_back(i);
      NL_CHECK(sorted_squared_distances(pts, i, with_i.data(), with_i.data() + with_i.size()) ==
               brute_force_nearest(pts, i, search.size()));
    }
  }
}

// Points on the x axis at 0, 1, 3, 6, 10, ...: point 3 (x = 6) has the nearest points x = 3 and
// x = 10 (distances 3 and 4), then x = 1 (5) and x = 15 (9).
static void line_by_hand()
{
  std::vector<Eigen::Vector3d> pts;
  for(int j = 0; j < 8; ++j)
    pts.emplace_back(double(j * (j + 1) / 2), 0., 0.);
  const NL::Neighbor_index index(pts);
  NL::Patches patches;
  NL::No_progress always;
  NL::compute_patches<CGAL::Sequential_tag>(index, 2, 0., always, patches);
  const NL::Nearest_windows windows(index, patches, 4);
  std::vector<NL::Index> row(4);
  for(std::size_t r = 0; r < pts.size(); ++r)
  {
    if(windows.point_at(r) != 3)
      continue;
    NL_CHECK(windows.query(r, row.data()) == 4);
    // The patch (3 and its nearest, 2) first, then 4 and 1 in the superset's order.
    NL_CHECK(row[0] == 3 && row[1] == 2);
    std::sort(row.begin() + 2, row.end());
    NL_CHECK(row[2] == 1 && row[3] == 4);
  }
}

int main()
{
  line_by_hand();
  check_cloud(noisy_sphere(20000, 0.01, 1), 24, 120, 37);
  check_cloud(noisy_sphere(20000, 0.05, 2), 60, 300, 53);
  check_cloud(grid(80), 16, 80, 11);
  check_cloud(noisy_sphere(50, 0.01, 3), 10, 120, 1); // fewer points than a window: all of them
  return nonlocal_test_result();
}
