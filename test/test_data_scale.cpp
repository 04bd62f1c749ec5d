// The data-driven scale of the improved variant (data_scale.h): on a noisy planar grid of known
// spacing and noise the pilot measures both up to noise half the spacing, and an increasing ratio
// beyond; the ratio does not change under translation, scaling and rotation of the cloud; the
// noise balls measure it up to 3 spacings, and tell a cloud made mostly of a thin part from a single
// sheet, at high noise (the sheet fits kept) and at low noise (the moves shortened); the rule for K
// is monotone in the ratio and clamped; the fraction of the moves follows its formula.
#include <CGAL/Nonlocal_smoothing/internal/improved/data_scale.h>

#include "test_support.h"

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

// A jittered grid of spacing h in the plane z = 0, Gaussian noise sigma along z.
static std::vector<Eigen::Vector3d> noisy_grid(int side, double h, double sigma, unsigned seed);

// A noisy sheet of 100 x 100 points of spacing 0.01, and the same with a second noisy sheet 3 sigma
// above it over 70% of its area (a plate thinner than a noise ball there).
struct Sheet_and_plate
{
  std::vector<Eigen::Vector3d> single, plate;
};

static Sheet_and_plate sheet_and_plate(double sigma, unsigned seed)
{
  Sheet_and_plate c;
  c.single = noisy_grid(100, 0.01, sigma, seed);
  c.plate = c.single;
  for(const Eigen::Vector3d& x : noisy_grid(100, 0.01, sigma, seed + 1))
    if(x.y() < 0.7)
      c.plate.push_back(x + Eigen::Vector3d(0., 0., 3. * sigma));
  return c;
}

static std::vector<Eigen::Vector3d> noisy_grid(int side, double h, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<Eigen::Vector3d> p;
  for(int i = 0; i < side; ++i)
    for(int j = 0; j < side; ++j)
      p.push_back(Eigen::Vector3d(h * (i + jitter(rng)), h * (j + jitter(rng)), sigma * g(rng)));
  return p;
}

int main()
{
  double last_ratio = 0.;
  for(double ratio : {0.2, 0.5, 1.0, 1.5})
  {
    const double h = 0.01;
    const std::vector<Eigen::Vector3d> p = noisy_grid(100, h, ratio * h, 11);
    const NL::Data_scale s = NL::estimate_data_scale<CGAL::Sequential_tag>(p);
    std::cout << "noise / spacing " << ratio << ": sigma " << s.sigma << " (" << ratio * h << "), spacing "
              << s.spacing << " (" << h << "), ratio " << s.noise_to_spacing() << std::endl;
    // Up to noise half the spacing both are measured (spacing within 10%, noise within 5%). From
    // noise about the spacing on, the 3D nearest neighbours are chosen partly by their height (the
    // points closest to the centre in the noise direction), so the pilot reads too little noise and
    // too large a spacing: measured ratios 0.70 at 1 and 0.77 at 1.5. The reading stays
    // increasing, and the rule for K is calibrated on it (doc/design_notes.md).
    if(ratio < 0.6)
    {
      NL_CHECK_CLOSE(s.spacing, h, 0.1);
      NL_CHECK_CLOSE(s.sigma, ratio * h, 0.05);
    }
    else
      NL_CHECK(s.noise_to_spacing() > 0.6 && s.noise_to_spacing() < ratio);
    NL_CHECK(s.noise_to_spacing() > last_ratio); // still increasing with the true ratio
    last_ratio = s.noise_to_spacing();

    // Translated, scaled and rotated: the same ratio, to rounding.
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1., 2., 3.).normalized()).toRotationMatrix();
    std::vector<Eigen::Vector3d> q = p;
    for(Eigen::Vector3d& x : q) x = 37. * (rotation * x) + Eigen::Vector3d(5., -3., 2.);
    const NL::Data_scale t = NL::estimate_data_scale<CGAL::Sequential_tag>(q);
    NL_CHECK_CLOSE(t.noise_to_spacing(), s.noise_to_spacing(), 1e-6);
  }

  // On noise balls the ratio is measured where the 8-point pilot saturates: within 10% of the
  // truth from 0.5 to 3 spacings (read 0.47 / 0.94 / 1.89 / 2.81), invariant under a similarity;
  // with a ball cap of 100 points (twice the table's K of a 10k cloud) the rule keeps the sheet
  // fits at 0.5 and 1 and drops them at 3.
  for(double ratio : {0.5, 1.0, 2.0, 3.0})
  {
    const double h = 0.01;
    const std::vector<Eigen::Vector3d> p = noisy_grid(100, h, ratio * h, 13);
    const NL::Neighbor_index index(p);
    NL::Noise_ball wide;
    wide.k_cap = 600;
    const NL::Data_scale s = NL::estimate_data_scale_on_noise_balls(p, index, wide);
    std::cout << "noise balls, noise / spacing " << ratio << ": sigma " << s.sigma << ", spacing " << s.spacing
              << ", ratio " << s.noise_to_spacing() << std::endl;
    NL_CHECK_CLOSE(s.noise_to_spacing(), ratio, 0.1);
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(-1.1, Eigen::Vector3d(3., 1., -2.).normalized()).toRotationMatrix();
    std::vector<Eigen::Vector3d> q = p;
    for(Eigen::Vector3d& x : q) x = 0.2 * (rotation * x) + Eigen::Vector3d(-4., 1., 9.);
    const NL::Neighbor_index qindex(q);
    NL_CHECK_CLOSE(NL::estimate_data_scale_on_noise_balls(q, qindex, wide).noise_to_spacing(), s.noise_to_spacing(), 1e-6);
    const bool pay = NL::sheet_fits_pay(NL::read_noise_balls(p, index, 50));
    NL::Noise_ball capped;
    capped.k_cap = 100;
    std::cout << "  ball cap 100: ratio " << NL::estimate_data_scale_on_noise_balls(p, index, capped).noise_to_spacing()
              << ", sheet fits pay " << pay << std::endl;
    if(ratio != 2.0) // 2 is close to the rule's 1.8 (read 1.89 here)
      NL_CHECK(pay == (ratio < NL::Sheet_rule().high_noise_ratio));
  }
  { // too few points to measure: the default
    const std::vector<Eigen::Vector3d> tiny = noisy_grid(4, 1., 0.1, 1);
    const NL::Neighbor_index tiny_index(tiny);
    NL_CHECK(NL::sheet_fits_pay(NL::read_noise_balls(tiny, tiny_index, 50)));
  }

  // A cloud made mostly of a part thinner than a noise ball: a second sheet 3 sigma above the first
  // over 70% of its area, noise 3 spacings, noise balls of at most 200 points (the cap of a 50k
  // cloud). The balls over the overlap take in both sheets and those beyond it one, so the median
  // ball holds more than the noise read on the lower decile (1.088 here) and the sheet fits are kept
  // although the noise is above the rule's 2 spacings; the single sheet reads a median excess of
  // about 1 (1.022) and gets plain fits.
  {
    const Sheet_and_plate c = sheet_and_plate(0.03, 31);
    const std::vector<Eigen::Vector3d>& single = c.single;
    const std::vector<Eigen::Vector3d>& plate = c.plate;
    const NL::Neighbor_index single_index(single), plate_index(plate);
    NL::Noise_ball capped;
    capped.k_cap = 200;
    const NL::Noise_ball_scale one = NL::estimate_data_scale_on_noise_balls(single, single_index, capped);
    const NL::Noise_ball_scale two = NL::estimate_data_scale_on_noise_balls(plate, plate_index, capped);
    std::cout << "one sheet: ratio " << one.noise_to_spacing() << ", median excess " << one.median_excess
              << "; a thin plate over 70% of it: ratio " << two.noise_to_spacing() << ", median excess "
              << two.median_excess << std::endl;
    const NL::Sheet_rule rule;
    NL_CHECK(one.noise_to_spacing() > rule.high_noise_ratio && two.noise_to_spacing() > rule.high_noise_ratio);
    NL_CHECK(one.median_excess > 0.95 && one.median_excess < 1.04);
    NL_CHECK(two.median_excess > rule.thin_parts_excess);
    NL_CHECK(!NL::sheet_fits_pay(NL::read_noise_balls(single, single_index, 100)));
    NL_CHECK(NL::sheet_fits_pay(NL::read_noise_balls(plate, plate_index, 100)));
    // Above the spacing the moves keep their length, whatever the excess.
    NL_CHECK(NL::Move_fraction_rule().fraction(two) == 1.);
  }

  // The same at low noise, 0.3 spacing, the second sheet 3 sigma (0.9 spacing) above the first: the
  // noise balls are their smallest, 24 points, about 9 sigma wide, and those over the overlap hold
  // both sheets, so the median ball holds far more than the noise and every move is shortened; the
  // single sheet keeps its moves.
  {
    const Sheet_and_plate c = sheet_and_plate(0.003, 41);
    const NL::Neighbor_index single_index(c.single), plate_index(c.plate);
    const NL::Noise_ball_scale one = NL::read_noise_balls(c.single, single_index, 50);
    const NL::Noise_ball_scale two = NL::read_noise_balls(c.plate, plate_index, 50);
    const NL::Move_fraction_rule rule;
    std::cout << "low noise, one sheet: ratio " << one.noise_to_spacing() << ", median excess " << one.median_excess
              << ", move fraction " << rule.fraction(one) << "; a thin plate over 70% of it: ratio "
              << two.noise_to_spacing() << ", median excess " << two.median_excess << ", move fraction "
              << rule.fraction(two) << std::endl;
    NL_CHECK(one.median_excess > 0.95 && one.median_excess < 1.04);
    NL_CHECK(rule.ball_excess(one) < rule.excess_limit && rule.fraction(one) == 1.);
    NL_CHECK(two.noise_to_spacing() < rule.low_noise_ratio);
    NL_CHECK(rule.ball_excess(two) > rule.excess_limit && rule.fraction(two) < 1.);
    // The balls are their smallest, 24 points, wider than 4 sigma.
    NL_CHECK(two.ball_radius > rule.ball_in_sigmas * two.sigma);
  }

  // The fraction's formula. The excess x = (e^2 - 1) (4 sigma / R)^2: a ball of radius 4 sigma whose
  // residual is e = sqrt(1.6) times the noise holds x = 0.6; twice as wide, 0.15. The fraction is 1 up
  // to the limit and from the noise limit on, then (limit / x)^power, so 1/2 at x = limit 2^(1/power).
  {
    const NL::Move_fraction_rule rule;
    NL::Noise_ball_scale r;
    r.sigma = 0.5;
    r.spacing = 1.;
    r.ball_radius = 2.;
    r.median_excess = std::sqrt(1.6);
    NL_CHECK_CLOSE(rule.ball_excess(r), 0.6, 1e-12);
    r.ball_radius = 4.;
    NL_CHECK_CLOSE(rule.ball_excess(r), 0.15, 1e-12);
    r.ball_radius = 2.;
    r.median_excess = 1.;
    NL_CHECK(rule.ball_excess(r) == 0. && rule.fraction(r) == 1.);
    r.median_excess = std::sqrt(1. + 0.999 * rule.excess_limit);
    NL_CHECK(rule.fraction(r) == 1.);
    r.median_excess = std::sqrt(1. + rule.excess_limit * std::pow(2., 1. / rule.power));
    NL_CHECK_CLOSE(rule.fraction(r), 0.5, 1e-12);
    r.sigma = rule.low_noise_ratio * r.spacing; // the same excess at 0.8 spacing of noise
    NL_CHECK(rule.fraction(r) == 1.);
    NL_CHECK(rule.fraction(NL::Noise_ball_scale()) == 1.); // nothing read: full moves
  }

  // The choice as given, or measured; the default K read for the whole cloud's size when the points
  // are one tile of it: a 10,000-point tile of a 1M-point cloud with plain fits gets the 1M table's
  // 120, not the 50 of 10,000 points; with sheet fits the rule, capped by that table.
  {
    using CGAL::Nonlocal_smoothing::Sheet_following;
    using CGAL::Nonlocal_smoothing::Variant;
    const std::vector<Eigen::Vector3d> low = noisy_grid(100, 0.01, 0.005, 21), high = noisy_grid(100, 0.01, 0.03, 22);
    const NL::Neighbor_index low_index(low), high_index(high);
    const NL::Noise_ball_scale low_reading = NL::read_noise_balls(low, low_index, 50),
                               high_reading = NL::read_noise_balls(high, high_index, 50);
    NL_CHECK(NL::sheet_fits_chosen(Sheet_following::ALWAYS, high_reading));
    NL_CHECK(!NL::sheet_fits_chosen(Sheet_following::NEVER, low_reading));
    NL_CHECK(NL::sheet_fits_chosen(Sheet_following::FROM_DATA, low_reading) == NL::sheet_fits_pay(low_reading));
    NL_CHECK(NL::sheet_fits_chosen(Sheet_following::FROM_DATA, low_reading));
    NL_CHECK(!NL::sheet_fits_chosen(Sheet_following::FROM_DATA, high_reading));
    NL_CHECK(NL::default_patch_size<CGAL::Sequential_tag>(Variant::IMPROVED, false, low, &low_index) == 50);
    NL_CHECK(NL::default_patch_size<CGAL::Sequential_tag>(Variant::IMPROVED, false, low, &low_index, 1000000) == 120);
    NL_CHECK(NL::default_patch_size<CGAL::Sequential_tag>(Variant::PAPER, true, low, &low_index, 50000) == 100);
    const unsigned int ruled = NL::Scale_rule().patch_size(
      NL::estimate_data_scale<CGAL::Sequential_tag>(low, low_index).noise_to_spacing());
    NL_CHECK(NL::default_patch_size<CGAL::Sequential_tag>(Variant::IMPROVED, true, low, &low_index, 1000000) ==
             (std::min)(ruled, 120u));
    NL_CHECK(NL::default_patch_size<CGAL::Sequential_tag>(Variant::IMPROVED, true, low, &low_index) ==
             (std::min)(ruled, 50u));
  }

  // The rule: K = k_slope rho^2, clamped, non-decreasing.
  const NL::Scale_rule rule;
  NL_CHECK(rule.patch_size(0.) == rule.k_min);
  NL_CHECK(rule.patch_size(100.) == rule.k_max);
  NL_CHECK(rule.patch_size(std::nan("")) == rule.k_min);
  unsigned int last = 0;
  for(double rho = 0.; rho < 3.; rho += 0.01)
  {
    const unsigned int k = rule.patch_size(rho);
    NL_CHECK(k >= last && k >= rule.k_min && k <= rule.k_max);
    last = k;
  }
  const double rho = 1.;
  NL_CHECK(rule.patch_size(rho) == (unsigned int)(std::lround((std::min)(double(rule.k_max),
                                                    (std::max)(double(rule.k_min), rule.k_slope * rho * rho)))));
  // Too few points for a pilot: no measurement (the caller keeps its table).
  const NL::Data_scale none = NL::estimate_data_scale<CGAL::Sequential_tag>(noisy_grid(2, 1., 0.1, 1));
  NL_CHECK(none.sigma == 0. && none.noise_to_spacing() == 0.);
  return nonlocal_test_result();
}
