// The wide fits of the smallest and the largest patches (wide_fits.h): the rule's patch sizes and the test's
// tolerance by hand; the agreement test on hand-made fits (either orientation of the wide frame);
// the tolerance's standard deviation against the spread measured on a noisy plane; and the stage
// on a noisy plane against a brute-force decision, with its own small fits and with biased ones.
#include <CGAL/Nonlocal_smoothing/internal/improved/wide_fits.h>

#include "test_support.h"

#include <cmath>
#include <random>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

static void rule_and_tolerance_by_hand()
{
  const NL::Wide_fit_rule rule;
  NL_CHECK(rule.wide_size(12, 10000) == 48);
  NL_CHECK(rule.wide_size(16, 10000) == 64);
  NL_CHECK(rule.wide_size(17, 10000) == 0);   // between `up_to` and `large_from`: none
  NL_CHECK(rule.wide_size(44, 10000) == 0);
  NL_CHECK(rule.wide_size(45, 10000) == 90);  // from `large_from` on: 2K
  NL_CHECK(rule.wide_size(100, 10000) == 200);
  NL_CHECK(rule.wide_size(50, 80) == 79);
  NL_CHECK(rule.wide_size(50, 51) == 0);
  NL_CHECK(rule.wide_size(12, 30) == 29);     // at most n - 1 points
  NL_CHECK(rule.wide_size(12, 13) == 0);      // not wider than the patch: none
  NL_CHECK(rule.wide_size(3, 1) == 0);
  // 3 x 2 x 0.5 x sqrt(1/12 - 1/48) = 3 x sqrt(1/16) = 0.75.
  NL_CHECK_NEAR(NL::wide_fit_tolerance(0.5, 12, 48, 3.), 0.75, 1e-15);
  NL_CHECK(NL::wide_fit_tolerance(0.5, 12, 12, 3.) == 0.);
  // 3 x 2 x 0.5 x sqrt(1/50 - 1/100) = 3 x sqrt(1/100) = 0.3.
  NL_CHECK_NEAR(NL::wide_fit_tolerance(0.5, 50, 100, 3.), 0.3, 1e-15);
}

static void agreement_along_the_normal()
{
  const Eigen::Vector3d p(1., 2., 3.);
  NL::Oriented_frame f;
  f.normal = Eigen::Vector3d::UnitZ();
  NL::Height_fit small;
  small.centre_height = 0.1; // the fitted surface 0.1 below p
  NL::Height_fit wide = small;
  wide.centre_height = 0.2;  // 0.2 below p: a gap of 0.1
  NL_CHECK((NL::fitted_point(p, f, small) - Eigen::Vector3d(1., 2., 2.9)).norm() < 1e-15);
  NL_CHECK(NL::wide_fit_agrees(p, f, small, f, wide, 0.1 + 1e-12));
  NL_CHECK(!NL::wide_fit_agrees(p, f, small, f, wide, 0.09));
  // The wide frame with the opposite normal: the heights change sign, the surface point does not.
  NL::Oriented_frame g = f;
  NL::flip(g);
  NL::Height_fit flipped = wide;
  flipped.centre_height = -0.2;
  NL_CHECK(NL::wide_fit_agrees(p, f, small, g, flipped, 0.1 + 1e-12));
  NL_CHECK(!NL::wide_fit_agrees(p, f, small, g, flipped, 0.09));
  // A gap along the tangent plane does not count: only the distance along f's normal.
  NL::Oriented_frame tilted;
  tilted.normal = Eigen::Vector3d(1., 0., 1.).normalized();
  NL::Height_fit sideways;
  sideways.centre_height = 0.1 * std::sqrt(2.); // p + (-0.1, 0, -0.1): 0.1 below, 0.1 aside
  NL_CHECK_NEAR((NL::fitted_point(p, tilted, sideways) - p).dot(f.normal), -0.1, 1e-15);
  NL_CHECK(NL::wide_fit_agrees(p, f, NL::Height_fit(), tilted, sideways, 0.1 + 1e-12));
  // A fit gone non-finite never agrees.
  NL::Height_fit broken = wide;
  broken.centre_height = std::nan("");
  NL_CHECK(!NL::wide_fit_agrees(p, f, small, f, broken, 1e300));
}

// `n` points uniform in [-1, 1]^2 on the surface z = height(x), with Gaussian noise `sigma` along z.
template <typename Height>
static std::vector<Eigen::Vector3d> noisy_surface(std::size_t n, const Height& height, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::normal_distribution<double> g(0., sigma);
  std::vector<Eigen::Vector3d> p(n);
  for(Eigen::Vector3d& q : p)
  {
    const double x = u(rng), y = u(rng);
    q = Eigen::Vector3d(x, y, height(x) + g(rng));
  }
  return p;
}

// The small patches' frames (normals up) and sheet fits of `p`, as the pipeline computes them.
static void small_fits(const std::vector<Eigen::Vector3d>& p, unsigned int k, const NL::Sheet_weights& sheet,
                       std::vector<NL::Oriented_frame>& frames, std::vector<NL::Height_fit>& fits)
{
  NL::Patches patches = NL::compute_patches<CGAL::Sequential_tag>(p, k, 0.);
  NL::sort_patches_by_distance<CGAL::Sequential_tag>(p, patches);
  frames = NL::compute_pca_frames<CGAL::Sequential_tag>(p, patches);
  for(NL::Oriented_frame& f : frames)
    if(f.normal.z() < 0.)
      NL::flip(f);
  fits = NL::compute_sheet_fits<CGAL::Sequential_tag>(p, patches, frames, sheet, 1);
}

// On a noisy plane, with plain fits (no bias, no reweighting), the difference of the wide and the
// small fitted heights has the standard deviation that the tolerance assumes,
// 2 sigma sqrt(1/K - 1/K_wide), to within the sampling's departure from a uniform disc.
static void tolerance_matches_the_spread_on_a_plane()
{
  const double sigma = 0.01;
  const unsigned int k = 12, wide_k = 48;
  const std::vector<Eigen::Vector3d> p = noisy_surface(6000, [](double) { return 0.; }, sigma, 7);
  std::vector<NL::Oriented_frame> frames;
  std::vector<NL::Height_fit> fits;
  small_fits(p, k, NL::Sheet_weights(), frames, fits);
  const NL::Neighbor_index index(p);
  const std::vector<NL::Index> order = index.spatial_order(); // the search keeps a reference
  const NL::Block_nearest_search search(index, order, wide_k);
  double sum2 = 0.;
  std::size_t count = 0;
  for(std::size_t rank = 0; rank < p.size(); ++rank)
  {
    const NL::Index i = search.point_at(rank);
    if(std::abs(p[i].x()) > 0.8 || std::abs(p[i].y()) > 0.8)
      continue; // the border's patches are one-sided
    std::vector<NL::Index> row;
    const NL::Block_nearest_search::Neighbors others = search.others(rank);
    NL::patch_row_with_sorted_prefix(i, others.points, others.squared_distances, row);
    NL_CHECK(row.size() == wide_k && row.front() == i);
    NL::Oriented_frame g;
    NL::Height_fit wide;
    NL::wide_sheet_fit(p, row, frames[i], 0.05, NL::Sheet_weights(), 1, g, wide);
    NL_CHECK(g.normal.dot(frames[i].normal) > 0.); // oriented like the small frame
    const double gap = (NL::fitted_point(p[i], g, wide) - NL::fitted_point(p[i], frames[i], fits[i])).dot(frames[i].normal);
    sum2 += gap * gap;
    ++count;
  }
  const double measured = std::sqrt(sum2 / double(count));
  const double assumed = NL::wide_fit_tolerance(sigma, k, wide_k, 1.);
  std::cout << "  plane: spread of the gap " << measured / sigma << " sigma, assumed " << assumed / sigma
            << " sigma, " << count << " points" << std::endl;
  NL_CHECK(measured > 0.75 * assumed && measured < 1.35 * assumed);
}

// The stage on a noisy plane (noise 0.3 spacing, K = 12, wide 48), against the brute-force
// decision: each point's wide fit computed on its own (`wide_sheet_fit()` on its 48 nearest points)
// and compared with its small fit. With the small fits as the pipeline computes them nearly every
// point takes the wide fit, and the fitted surface gets closer to the plane (its error about
// sqrt(12 / 48) times the small fits'); with every third small fit moved by twice the tolerance
// (a biased small fit, as a detail would make it), exactly the points whose wide fit is within the
// tolerance take it, the moved ones not.
static void plane_takes_the_wide_fits_that_agree()
{
  const std::size_t n = 8000;
  const double spacing = std::sqrt(4. / double(n));
  const double sigma = 0.3 * spacing;
  const unsigned int k = 12, wide_k = 48;
  const std::vector<Eigen::Vector3d> p = noisy_surface(n, [](double) { return 0.; }, sigma, 11);
  NL::Sheet_weights sheet;
  sheet.sigma = sigma;
  std::vector<NL::Oriented_frame> small_frames;
  std::vector<NL::Height_fit> small;
  small_fits(p, k, sheet, small_frames, small);
  const NL::Neighbor_index index(p);
  const std::vector<NL::Index> order = index.spatial_order();
  const double tolerance = NL::wide_fit_tolerance(sigma, k, wide_k, NL::Wide_fit_rule().agreement_in_sds);
  const double scale = NL::median_radius(small);
  NL::No_progress always;
  for(const bool biased : {false, true})
  {
    std::vector<NL::Oriented_frame> frames = small_frames;
    std::vector<NL::Height_fit> fits = small;
    if(biased)
      for(std::size_t i = 0; i < n; i += 3)
        fits[i].coefficients[0] += 2. * tolerance;
    const std::vector<NL::Height_fit> given = fits;
    std::size_t adopted = 0;
    NL_CHECK(NL::adopt_agreeing_wide_fits<CGAL::Sequential_tag>(p, index, order, wide_k, sheet, 1, tolerance, always,
                                                                 frames, fits, adopted));
    // The brute-force decision, point by point.
    const NL::Block_nearest_search search(index, order, wide_k);
    std::size_t expected = 0, mismatches = 0, moved_taken = 0, inner = 0;
    double small2 = 0., chosen2 = 0.;
    for(std::size_t rank = 0; rank < n; ++rank)
    {
      const NL::Index i = search.point_at(rank);
      std::vector<NL::Index> row;
      const NL::Block_nearest_search::Neighbors others = search.others(rank);
      NL::patch_row_with_sorted_prefix(i, others.points, others.squared_distances, row);
      NL::Oriented_frame g;
      NL::Height_fit wide;
      NL::wide_sheet_fit(p, row, small_frames[i], scale, sheet, 1, g, wide);
      const double gap = (NL::fitted_point(p[i], g, wide) - NL::fitted_point(p[i], small_frames[i], given[i])).dot(small_frames[i].normal);
      const bool agrees = std::abs(gap) <= tolerance;
      expected += agrees ? 1 : 0;
      const bool taken = agrees ? fits[i].coefficients == wide.coefficients && frames[i].normal == g.normal
                                : fits[i].coefficients == given[i].coefficients && frames[i].normal == small_frames[i].normal;
      mismatches += taken ? 0 : 1;
      moved_taken += biased && i % 3 == 0 && agrees ? 1 : 0;
      if(std::abs(p[i].x()) < 0.8 && std::abs(p[i].y()) < 0.8) // the border's patches are one-sided
      {
        ++inner;
        small2 += std::pow(NL::fitted_point(p[i], small_frames[i], small[i]).z(), 2);
        chosen2 += std::pow(NL::fitted_point(p[i], frames[i], fits[i]).z(), 2);
      }
    }
    const double fraction = double(adopted) / double(n);
    std::cout << "  plane" << (biased ? ", a third of the small fits moved" : "") << ": wide fits taken by "
              << fraction << " of the points; rms error " << std::sqrt(small2 / double(inner)) / sigma << " -> "
              << std::sqrt(chosen2 / double(inner)) / sigma << " sigma" << std::endl;
    NL_CHECK(adopted == expected);
    NL_CHECK(mismatches == 0);
    if(!biased)
    {
      NL_CHECK(fraction > 0.95);
      NL_CHECK(chosen2 < 0.5 * small2);
    }
    else
    {
      NL_CHECK(moved_taken < n / 300); // a moved fit is 2 tolerances off: about 1 in 300 is still taken
      NL_CHECK(fraction > 0.6 && fraction < 0.68);
    }
  }
}

int main()
{
  rule_and_tolerance_by_hand();
  agreement_along_the_normal();
  tolerance_matches_the_spread_on_a_plane();
  plane_takes_the_wide_fits_that_agree();
  return nonlocal_test_result();
}
