// Stage 1: k-nearest-neighbour patches through CGAL's KD-tree equal a brute-force scan; the central
// point comes first, also with duplicate points; the unordered patches of the block search (the
// paper's variant) hold the same points; the radius variant keeps to its ball; the leading
// points of a wider patch are the narrower patch. Distinct but degenerate clouds of 200k points
// (a grid, a line, a line through every binade) keep the KD-tree shallow enough for a small stack.
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>
#include "random_clouds.h"
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <thread>
#if defined(__unix__) || defined(__APPLE__)
#include <pthread.h>
#endif

namespace NL = CGAL::Nonlocal_smoothing::internal;

// Runs `f` on a thread with a 1 MB stack, a quarter of a TBB worker's on 64-bit.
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

// The patch of point i as a sorted set.
static std::vector<NL::Index> sorted_patch(const NL::Patches& patches, std::size_t i)
{
  std::vector<NL::Index> row(patches.begin(i), patches.end(i));
  std::sort(row.begin(), row.end());
  return row;
}

// The squared distances from point i to its patch, sorted, equal those to its k nearest by brute
// force (distances, not indices: equidistant neighbours make either choice right).
static bool patch_is_nearest(const std::vector<Eigen::Vector3d>& pts, const NL::Patches& patches, std::size_t i)
{
  const std::size_t k = patches.sizes[i];
  std::vector<double> all, mine;
  for(const Eigen::Vector3d& q : pts)
    all.push_back((q - pts[i]).squaredNorm());
  std::partial_sort(all.begin(), all.begin() + std::ptrdiff_t(k), all.end());
  all.resize(k);
  for(const NL::Index* j = patches.begin(i); j != patches.end(i); ++j)
    mine.push_back((pts[*j] - pts[i]).squaredNorm());
  std::sort(mine.begin(), mine.end());
  return mine == all && patches.begin(i)[0] == i;
}

// Degenerate distinct clouds of 200k points. Sliding-midpoint trees stay shallow on grids and
// evenly spaced lines (depth ~16) and grow with the number of binades the points span (~1250 levels
// over all 2098 of the doubles); none may overflow a small stack.
static void degenerate_clouds()
{
  bool done = false;
  run_on_small_stack([&]()
  {
    // A 448 x 448 planar grid, K = 5: the point and its 4 neighbours at distance 1 (the next are at
    // sqrt(2)); border points have fewer at distance 1, so only interior ones are checked by hand.
    const int side = 448;
    std::vector<Eigen::Vector3d> grid;
    for(int i = 0; i < side; ++i)
      for(int j = 0; j < side; ++j)
        grid.emplace_back(i, j, 0.);
    const NL::Patches gp = NL::compute_patches<CGAL::Sequential_tag>(grid, 5, 0.);
    std::size_t wrong = 0;
    for(int i = 1; i + 1 < side; i += 7)
      for(int j = 1; j + 1 < side; j += 5)
      {
        const NL::Index c = NL::Index(i * side + j);
        std::vector<NL::Index> expected = { NL::Index(c - side), NL::Index(c - 1), c, NL::Index(c + 1), NL::Index(c + side) };
        wrong += (sorted_patch(gp, c) == expected && gp.begin(c)[0] == c) ? 0 : 1;
      }
    NL_CHECK(wrong == 0);

    // 200k evenly spaced points on a line, K = 3: the point and its two neighbours.
    std::vector<Eigen::Vector3d> line;
    for(int i = 0; i < 200000; ++i)
      line.emplace_back(1e-3 * i, 2e-3 * i, 0.);
    const NL::Patches lp = NL::compute_patches<CGAL::Sequential_tag>(line, 3, 0.);
    wrong = 0;
    for(NL::Index i = 1; i + 1 < line.size(); i += 997)
      wrong += sorted_patch(lp, i) == std::vector<NL::Index>{ i - 1, i, i + 1 } ? 0 : 1;
    NL_CHECK(wrong == 0);

    // Points in 500 binades, 2^-b (1 + m 10^-3), against brute force (below 2^-511 squared
    // distances underflow and every pair would be a tie).
    std::vector<Eigen::Vector3d> binades;
    for(int i = 0; i < 200000; ++i)
      binades.emplace_back(std::ldexp(1. + 1e-3 * (i / 500), -(i % 500)), 0., 0.);
    const NL::Patches bp = NL::compute_patches<CGAL::Sequential_tag>(binades, 4, 0.);
    wrong = 0;
    for(std::size_t i = 0; i < binades.size(); i += 9973)
      wrong += patch_is_nearest(binades, bp, i) ? 0 : 1;
    NL_CHECK(wrong == 0);
    done = true;
  });
  NL_CHECK(done);
}

// A 5-fold duplicated cloud of 50 points.
static std::vector<Eigen::Vector3d> dup_cloud()
{
  std::vector<Eigen::Vector3d> dup;
  for(const auto& p : random_cube_points(50, 2))
    for(int c = 0; c < 5; ++c)
      dup.push_back(p);
  return dup;
}

int main()
{
  const std::vector<Eigen::Vector3d> pts = random_cube_points(400, 1);
  const unsigned k = 12;
  const NL::Patches patches = NL::compute_patches<CGAL::Sequential_tag>(pts, k, 0.);
  NL_CHECK(patches.size() == pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    NL_CHECK(patches.sizes[i] == k);
    NL_CHECK(patches.begin(i)[0] == i);
    std::vector<std::pair<double, NL::Index> > all;
    for(std::size_t j = 0; j < pts.size(); ++j)
      all.emplace_back((pts[j] - pts[i]).squaredNorm(), NL::Index(j));
    std::sort(all.begin(), all.end());
    std::vector<NL::Index> expected, got(patches.begin(i), patches.end(i));
    for(unsigned c = 0; c < k; ++c)
      expected.push_back(all[c].second);
    std::sort(expected.begin(), expected.end());
    std::sort(got.begin(), got.end());
    NL_CHECK(expected == got);
  }

  // Parallel and sequential construction agree.
  const NL::Patches par = NL::compute_patches<CGAL::Parallel_if_available_tag>(pts, k, 0.);
  NL_CHECK(par.indices == patches.indices && par.sizes == patches.sizes);

  // The unordered patches of the block search: the point first, then the same members (random
  // points have no ties at the k-th distance), bitwise equal sequentially and in parallel; on a
  // cloud of 3000 points, so that it has many blocks and some points are served on their own.
  {
    const std::vector<Eigen::Vector3d> cloud = random_cube_points(3000, 5);
    const NL::Patches nearest = NL::compute_patches<CGAL::Sequential_tag>(cloud, 20, 0.);
    const NL::Patches unordered = NL::compute_unordered_nearest_patches<CGAL::Sequential_tag>(cloud, 20);
    const NL::Patches unordered_par = NL::compute_unordered_nearest_patches<CGAL::Parallel_if_available_tag>(cloud, 20);
    NL_CHECK(unordered_par.indices == unordered.indices && unordered_par.sizes == unordered.sizes);
    for(std::size_t i = 0; i < cloud.size(); ++i)
    {
      NL_CHECK(unordered.sizes[i] == 20 && unordered.begin(i)[0] == i);
      NL_CHECK(sorted_patch(unordered, i) == sorted_patch(nearest, i));
    }
    // Fewer points than K: every point in every patch.
    const std::vector<Eigen::Vector3d> few(cloud.begin(), cloud.begin() + 7);
    const NL::Patches small = NL::compute_unordered_nearest_patches<CGAL::Sequential_tag>(few, 20);
    for(std::size_t i = 0; i < few.size(); ++i)
      NL_CHECK(small.sizes[i] == 7 && small.begin(i)[0] == i && sorted_patch(small, i).size() == 7);
    // Duplicates: every point heads its own patch, once.
    const NL::Patches dup_unordered = NL::compute_unordered_nearest_patches<CGAL::Sequential_tag>(dup_cloud(), 8);
    for(std::size_t i = 0; i < dup_unordered.size(); ++i)
    {
      NL_CHECK(dup_unordered.begin(i)[0] == i);
      NL_CHECK(std::count(dup_unordered.begin(i), dup_unordered.end(i), NL::Index(i)) == 1);
    }
  }

  // Duplicates: every point of a 5-fold duplicated cloud still heads its own patch.
  const std::vector<Eigen::Vector3d> dup = dup_cloud();
  const NL::Patches dp = NL::compute_patches<CGAL::Sequential_tag>(dup, 8, 0.);
  for(std::size_t i = 0; i < dup.size(); ++i)
  {
    NL_CHECK(dp.begin(i)[0] == i);
    NL_CHECK(std::count(dp.begin(i), dp.end(i), NL::Index(i)) == 1);
  }

  // Radius: all patch points within the radius (but the fallback), at most k of them.
  const double radius = 0.25;
  const NL::Patches rp = NL::compute_patches<CGAL::Sequential_tag>(pts, k, radius);
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    NL_CHECK(rp.sizes[i] >= 3 && rp.sizes[i] <= k);
    NL_CHECK(rp.begin(i)[0] == i);
    std::size_t inside = 0;
    for(std::size_t j = 0; j < pts.size(); ++j)
      inside += ((pts[j] - pts[i]).norm() <= radius);
    if(inside >= 3)
      for(const NL::Index* j = rp.begin(i); j != rp.end(i); ++j)
        NL_CHECK((pts[*j] - pts[i]).norm() <= radius);
  }

  // The leading k points of a wider patch are the k-nearest patch, in the same order (the improved
  // variant takes its patches from its peer window this way); also on the duplicated cloud, where
  // the order among twins must not change which points a patch holds.
  const NL::Patches wide = NL::compute_patches<CGAL::Sequential_tag>(pts, 5 * k, 0.);
  const NL::Patches lead = NL::leading_patches(wide, k);
  NL_CHECK(lead.stride == k && lead.indices == patches.indices && lead.sizes == patches.sizes);
  const NL::Patches dup_lead = NL::leading_patches(NL::compute_patches<CGAL::Sequential_tag>(dup, 40, 0.), 8);
  for(std::size_t i = 0; i < dup.size(); ++i)
  {
    NL_CHECK(dup_lead.sizes[i] == 8 && dup_lead.begin(i)[0] == i);
    std::vector<NL::Index> a(dup_lead.begin(i), dup_lead.end(i)), b(dp.begin(i), dp.end(i));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    // The 5 twins of i are its nearest points; the other 3 are one of the nearest other groups.
    NL_CHECK(std::count_if(a.begin(), a.end(), [&](NL::Index j) { return dup[j] == dup[i]; }) == 5);
    NL_CHECK(std::count_if(b.begin(), b.end(), [&](NL::Index j) { return dup[j] == dup[i]; }) == 5);
  }

  // Centred patch: mean of the patch, columns centred, central point first.
  Eigen::Matrix<double, 3, Eigen::Dynamic> centred;
  const Eigen::Vector3d mean = NL::centred_patch(pts, patches, 7, centred);
  Eigen::Vector3d expected_mean = Eigen::Vector3d::Zero();
  for(const NL::Index* j = patches.begin(7); j != patches.end(7); ++j)
    expected_mean += pts[*j];
  expected_mean /= double(k);
  NL_CHECK((mean - expected_mean).norm() < 1e-15);
  NL_CHECK((centred.col(0) - (pts[7] - mean)).norm() < 1e-15);
  NL_CHECK(centred.rowwise().sum().norm() < 1e-13);

  degenerate_clouds();
  return nonlocal_test_result();
}
