// The update's peers (`Nearest_windows`) and the block search under them (`Block_nearest_search`):
// the peers are the k nearest points of their point (same squared distances as a brute-force scan,
// so equidistant choices are right) without its own patch, recognised by the patch's reach or by
// its members (the same peers where no distances tie), and do not depend on the order in which the
// points are visited (blocks entered in the middle, backwards, two objects interleaved), so
// sequential and parallel runs agree; the search gives the k - 1 nearest other points with any
// block size, and their squared distances. Hand case: a line of points at unequal gaps.
#include <CGAL/Nonlocal_smoothing/internal/improved/compact_patches.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/nearest_windows.h>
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

// The squared distance as the search computes it.
static double search_distance(const Eigen::Vector3d& q, const Eigen::Vector3d& p)
{
  const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
  return dx * dx + dy * dy + dz * dz;
}

// All peer rows, visiting the ranks in `ranks`' order, indexed by rank.
template <typename Windows>
static std::vector<std::vector<NL::Index> > windows_in_order(const Windows& w, const std::vector<std::size_t>& ranks)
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

static bool distinct(std::vector<NL::Index> row)
{
  std::sort(row.begin(), row.end());
  return std::adjacent_find(row.begin(), row.end()) == row.end();
}

// `ties`: the cloud has equidistant points, so that a patch's border may split a tie.
static void check_cloud(const std::vector<Eigen::Vector3d>& pts, unsigned int patch_k, unsigned int window_k,
                        std::size_t check_every, bool ties)
{
  const NL::Neighbor_index index(pts);
  NL::Patches patches;     // a KD-tree query per point
  NL::Compact_patches compact; // the block search, with the reach of every row
  NL::No_progress always;
  NL::compute_patches<CGAL::Sequential_tag>(index, patch_k, 0., always, patches);
  NL::compute_compact_patches<CGAL::Sequential_tag>(pts, index, patch_k, 0., always, compact);
  NL_CHECK(compact.visit_order == patches.visit_order);
  typedef NL::Nearest_windows<NL::Patch_within_reach> By_reach;
  typedef NL::Nearest_windows<NL::Patch_members<NL::Patches> > By_members;
  const By_reach windows(index, compact.visit_order, window_k, NL::Patch_within_reach(compact.reach));
  const By_members by_members(index, patches.visit_order, window_k, NL::Patch_members<NL::Patches>(patches));
  const std::size_t n = pts.size();
  NL_CHECK(windows.size() == (std::min<std::size_t>)(window_k, n));

  std::vector<std::size_t> forward(n);
  for(std::size_t r = 0; r < n; ++r)
    forward[r] = r;
  const std::vector<std::vector<NL::Index> > rows = windows_in_order(windows, forward);
  const std::vector<std::vector<NL::Index> > member_rows = windows_in_order(by_members, forward);
  for(std::size_t r = 0; r < n; r += check_every)
  {
    const NL::Index i = windows.point_at(r);
    const std::vector<NL::Index>& row = rows[r];
    // The patch's reach is the distance of its farthest member.
    double reach = 0.;
    for(const NL::Index* it = patches.begin(i); it != patches.end(i); ++it)
      reach = (std::max)(reach, search_distance(pts[*it], pts[i]));
    NL_CHECK(compact.reach[i] == reach);
    // By reach: the window's points farther than the patch's reach, which are distinct.
    NL_CHECK(distinct(row));
    std::vector<double> expected;
    for(double d : brute_force_nearest(pts, i, windows.size()))
      if(d > reach)
        expected.push_back(d);
    NL_CHECK(sorted_squared_distances(pts, i, row.data(), row.data() + row.size()) == expected);
    for(NL::Index q : row)
      NL_CHECK(search_distance(pts[q], pts[i]) > reach);
    // By members: the window without the patch, whose members are the window's nearest.
    const std::vector<NL::Index>& other = member_rows[r];
    std::vector<NL::Index> with_patch(patches.begin(i), patches.end(i));
    for(NL::Index q : other)
      NL_CHECK(std::find(patches.begin(i), patches.end(i), q) == patches.end(i));
    with_patch.insert(with_patch.end(), other.begin(), other.end());
    NL_CHECK(distinct(with_patch));
    NL_CHECK(sorted_squared_distances(pts, i, with_patch.data(), with_patch.data() + with_patch.size()) ==
             brute_force_nearest(pts, i, windows.size()));
    // Without ties the two ways find the same peers in the same order.
    if(!ties)
      NL_CHECK(other == row);
  }

  // Backwards (every block entered at its end), then a second object interleaved with a third:
  // the same rows.
  std::vector<std::size_t> backward(forward.rbegin(), forward.rend());
  NL_CHECK(windows_in_order(windows, backward) == rows);
  NL_CHECK(windows_in_order(by_members, backward) == member_rows);
  const By_reach other(index, compact.visit_order, window_k, NL::Patch_within_reach(compact.reach));
  std::vector<NL::Index> a(windows.size()), b(windows.size()), c(windows.size());
  for(std::size_t r = 0; r < n; r += 3)
  {
    const NL::Index ma = windows.query(r, a.data());
    const NL::Index mb = other.query(n - 1 - r, b.data());
    const NL::Index mc = by_members.query(r, c.data());
    NL_CHECK(std::vector<NL::Index>(a.begin(), a.begin() + ma) == rows[r]);
    NL_CHECK(std::vector<NL::Index>(b.begin(), b.begin() + mb) == rows[n - 1 - r]);
    NL_CHECK(std::vector<NL::Index>(c.begin(), c.begin() + mc) == member_rows[r]);
  }

  // The search under the windows, with blocks of 1 (every point its own leader), 7 and 200 points:
  // the k - 1 nearest other points, each with its squared distance.
  for(unsigned int block : {1u, 7u, 200u})
  {
    const NL::Block_nearest_search search(index, patches.visit_order, window_k, block);
    for(std::size_t r = 0; r < n; r += check_every)
    {
      const NL::Index i = search.point_at(r);
      const NL::Block_nearest_search::Neighbors others = search.others(r);
      NL_CHECK(others.points.size() + 1 == search.size());
      NL_CHECK(others.squared_distances.size() == others.points.size());
      NL_CHECK(std::find(others.points.begin(), others.points.end(), i) == others.points.end());
      for(std::size_t k = 0; k < others.points.size(); ++k)
        NL_CHECK(others.squared_distances[k] == search_distance(pts[others.points[k]], pts[i]));
      std::vector<NL::Index> with_i(others.points);
      with_i.push_back(i);
      NL_CHECK(sorted_squared_distances(pts, i, with_i.data(), with_i.data() + with_i.size()) ==
               brute_force_nearest(pts, i, search.size()));
    }
  }
}

// Points on the x axis at 0, 1, 3, 6, 10, ...: point 3 (x = 6) has the nearest points x = 3 and
// x = 10 (distances 3 and 4), then x = 1 (5) and x = 15 (9). With patches of 2 points and windows of
// 4, its patch is {3, 2} and its peers are 4 and 1.
static void line_by_hand()
{
  std::vector<Eigen::Vector3d> pts;
  for(int j = 0; j < 8; ++j)
    pts.emplace_back(double(j * (j + 1) / 2), 0., 0.);
  const NL::Neighbor_index index(pts);
  NL::Patches patches;
  NL::Compact_patches compact;
  NL::No_progress always;
  NL::compute_patches<CGAL::Sequential_tag>(index, 2, 0., always, patches);
  NL::compute_compact_patches<CGAL::Sequential_tag>(pts, index, 2, 0., always, compact);
  NL_CHECK(compact.reach[3] == 9.);
  const NL::Nearest_windows<NL::Patch_within_reach> windows(index, compact.visit_order, 4,
                                                            NL::Patch_within_reach(compact.reach));
  const NL::Nearest_windows<NL::Patch_members<NL::Patches> > by_members(index, patches.visit_order, 4,
                                                                        NL::Patch_members<NL::Patches>(patches));
  std::vector<NL::Index> row(4);
  for(std::size_t r = 0; r < pts.size(); ++r)
  {
    if(windows.point_at(r) != 3)
      continue;
    NL_CHECK(windows.query(r, row.data()) == 2);
    std::sort(row.begin(), row.begin() + 2);
    NL_CHECK(row[0] == 1 && row[1] == 4);
    NL_CHECK(by_members.query(r, row.data()) == 2);
    std::sort(row.begin(), row.begin() + 2);
    NL_CHECK(row[0] == 1 && row[1] == 4);
  }
}

int main()
{
  line_by_hand();
  check_cloud(noisy_sphere(20000, 0.01, 1), 24, 120, 37, false);
  check_cloud(noisy_sphere(20000, 0.05, 2), 60, 300, 53, false);
  check_cloud(grid(80), 16, 80, 11, true);
  check_cloud(noisy_sphere(50, 0.01, 3), 10, 120, 1, false); // fewer points than a window: all of them
  return nonlocal_test_result();
}
