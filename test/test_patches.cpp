// Stage 1: k-nearest-neighbour patches through CGAL's KD-tree equal a brute-force scan; the central
// point comes first, also with duplicate points; the radius variant keeps to its ball; the leading
// points of a wider patch are the narrower patch.
#include <CGAL/Nonlocal_smoothing/internal/patches.h>
#include "test_support.h"

#include <algorithm>
#include <random>

namespace NL = CGAL::Nonlocal_smoothing::internal;

static std::vector<Eigen::Vector3d> random_points(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Eigen::Vector3d> p(n);
  for(auto& q : p)
    q = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return p;
}

int main()
{
  const std::vector<Eigen::Vector3d> pts = random_points(400, 1);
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

  // Duplicates: every point of a 5-fold duplicated cloud still heads its own patch.
  std::vector<Eigen::Vector3d> dup;
  for(const auto& p : random_points(50, 2))
    for(int c = 0; c < 5; ++c)
      dup.push_back(p);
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
  return nonlocal_test_result();
}
