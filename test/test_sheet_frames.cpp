// Sheet-following fits (Sheet_weights in height_fits.h, sheet_frames.h) on
// hand-computable patches: two exact parallel planes, the centre on one of them: the plain fit
// lands between them, the sheet fit on the centre's plane; a frame tilted against an exact plane
// is turned to it by tilt_frame(); patch rows sorted by distance against brute force; the
// small-patch noise estimate's median correction.
#include <CGAL/Nonlocal_smoothing/internal/improved/sheet_frames.h>

#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

static NL::Oriented_frame frame_of(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& normal)
{
  NL::Oriented_frame f;
  for(const Eigen::Vector3d& q : p) f.mean += q;
  f.mean /= double(p.size());
  f.normal = normal.normalized();
  f.tangent1 = (Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(f.normal) * f.normal).normalized();
  return f;
}

// The centre (0, 0, 0) and its plane z = 0 on a grid of spacing 1 (nearest points first), then a
// parallel plane z = gap, offset by half a spacing: a wall `gap` thick.
static std::vector<Eigen::Vector3d> two_planes(double gap)
{
  std::vector<Eigen::Vector3d> own, other;
  for(int i = -3; i <= 3; ++i)
    for(int j = -3; j <= 3; ++j)
    {
      own.push_back(Eigen::Vector3d(i, j, 0.));
      other.push_back(Eigen::Vector3d(i + 0.5, j + 0.5, gap));
    }
  const auto by_distance = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.squaredNorm() < b.squaredNorm(); };
  std::stable_sort(own.begin(), own.end(), by_distance);
  std::vector<Eigen::Vector3d> p = own;
  p.insert(p.end(), other.begin(), other.end());
  return p;
}

static void sheet_fit_keeps_to_the_centres_plane()
{
  const std::vector<Eigen::Vector3d> p = two_planes(2.);
  std::vector<NL::Index> row(p.size());
  for(std::size_t i = 0; i < p.size(); ++i) row[i] = NL::Index(i);
  const NL::Oriented_frame f = frame_of(p, Eigen::Vector3d::UnitZ());
  // Heights over the frame's plane (through the mean, z = 1): the centre at -1.
  const NL::Height_fit plain = NL::fit_height(p, row.data(), row.data() + row.size(), 0, f, 1.);
  NL_CHECK_NEAR(plain.centre_height, -1., 1e-12);
  // The plain quadric averages both planes: the centre is fitted near halfway (the two grids are
  // offset, so not exactly at the mean), far from its own plane.
  NL_CHECK_NEAR(plain.fitted_height(), 0., 0.1);
  NL_CHECK(plain.rms_residual > 0.9);
  // The sheet fit starts from the centre's 8 nearest points (its own plane) and keeps to it: with
  // sigma 0.1 the other plane is 20 sigma away, its weights are exp(-200) (zero in practice).
  NL::Sheet_weights sheet;
  sheet.sigma = 0.1;
  const NL::Height_fit fit = NL::fit_height(p, row.data(), row.data() + row.size(), 0, f, 1., sheet);
  NL_CHECK_NEAR(fit.fitted_height(), -1., 1e-9);
  NL_CHECK_NEAR(fit.rms_residual, 0., 1e-9);
  // The fitted quadric is the plane z = 0 everywhere: fitted_height_at() of any own point is -1.
  NL_CHECK_NEAR(NL::fitted_height_at(fit, p[0], f, f.tangent2(), Eigen::Vector3d(2.5, -1.5, 0.)), -1., 1e-9);
  // Without sheet weights (sigma 0) the fit is the plain one, to the bit.
  const NL::Height_fit off = NL::fit_height(p, row.data(), row.data() + row.size(), 0, f, 1., NL::Sheet_weights());
  NL_CHECK(off.fitted_height() == plain.fitted_height() && off.rms_residual == plain.rms_residual);
  // A wall as thick as the noise cannot be told from it: the weights no longer separate (the
  // fit moves off the centre's plane), as expected.
  const NL::Height_fit blurred = NL::fit_height(p, row.data(), row.data() + row.size(), 0, f, 1., [] {
    NL::Sheet_weights s; s.sigma = 1.; return s; }());
  NL_CHECK(blurred.fitted_height() > -0.9);
}

static void tilt_turns_the_frame_to_the_plane()
{
  // Points on the plane z = 0.3 x - 0.2 y; a frame with the normal (0, 0, 1): the fit's slope is
  // (0.3, -0.2) in the frame's tangent axes, and the turned frame's normal is the plane's.
  std::vector<Eigen::Vector3d> p;
  p.push_back(Eigen::Vector3d(0., 0., 0.));
  for(int i = -3; i <= 3; ++i)
    for(int j = -3; j <= 3; ++j)
      if(i != 0 || j != 0)
        p.push_back(Eigen::Vector3d(i, j, 0.3 * i - 0.2 * j));
  std::vector<NL::Index> row(p.size());
  for(std::size_t i = 0; i < p.size(); ++i) row[i] = NL::Index(i);
  const NL::Oriented_frame f = frame_of(p, Eigen::Vector3d::UnitZ());
  NL::Sheet_weights sheet;
  sheet.sigma = 0.05;
  const NL::Height_fit fit = NL::fit_height(p, row.data(), row.data() + row.size(), 0, f, 2., sheet);
  const NL::Oriented_frame g = NL::tilt_frame(f, fit);
  const Eigen::Vector3d expected = Eigen::Vector3d(-0.3, 0.2, 1.).normalized();
  NL_CHECK_NEAR((g.normal - expected).norm(), 0., 1e-9);
  NL_CHECK_NEAR(g.tangent1.dot(g.normal), 0., 1e-12);
  NL_CHECK_NEAR(g.tangent2().dot(g.normal), 0., 1e-12);
  NL_CHECK_NEAR(g.tangent1.cross(g.tangent2()).dot(g.normal), 1., 1e-12); // right-handed
  NL_CHECK(g.mean == f.mean);
  // In the turned frame every height is the same: the refit is flat and exact.
  const NL::Height_fit again = NL::fit_height(p, row.data(), row.data() + row.size(), 0, g, 2., sheet);
  NL_CHECK_NEAR(again.coefficients[1], 0., 1e-9);
  NL_CHECK_NEAR(again.coefficients[2], 0., 1e-9);
  NL_CHECK_NEAR(again.fitted_height(), again.centre_height, 1e-9);
  // A flipped normal stays flipped: the orientation from the MST is kept.
  NL::Oriented_frame flipped = f;
  NL::flip(flipped);
  const NL::Height_fit fit_flipped = NL::fit_height(p, row.data(), row.data() + row.size(), 0, flipped, 2., sheet);
  NL_CHECK_NEAR((NL::tilt_frame(flipped, fit_flipped).normal + expected).norm(), 0., 1e-9);
}

static void rows_sorted_by_distance()
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Eigen::Vector3d> p(300);
  for(Eigen::Vector3d& q : p) q = Eigen::Vector3d(u(rng), u(rng), u(rng));
  NL::Patches patches = NL::compute_patches<CGAL::Sequential_tag>(p, 20, 0.3);
  NL::sort_patches_by_distance<CGAL::Sequential_tag>(p, patches);
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    NL_CHECK(patches.begin(i)[0] == NL::Index(i));
    std::vector<NL::Index> brute(patches.begin(i) + 1, patches.end(i));
    std::sort(brute.begin(), brute.end(), [&](NL::Index a, NL::Index b)
    {
      const double da = (p[a] - p[i]).squaredNorm(), db = (p[b] - p[i]).squaredNorm();
      return da < db || (da == db && a < b);
    });
    NL_CHECK(std::equal(brute.begin(), brute.end(), patches.begin(i) + 1));
  }
}

static void small_patch_noise_correction()
{
  // Fits whose rms residuals are all 1: the median is 1, corrected by (1 - 2 / (9 d))^(-3/2).
  std::vector<NL::Height_fit> fits(11);
  for(NL::Height_fit& f : fits) f.rms_residual = 1.;
  NL_CHECK_NEAR(NL::estimate_normal_noise_small_patches(fits, 10), std::pow(1. - 2. / 36., -1.5), 1e-15);
  NL_CHECK_NEAR(NL::estimate_normal_noise_small_patches(fits, 6), 1., 0.); // no dof: the plain median
  // Against the distribution it corrects: the median of sqrt(chi^2_d / d) over many draws.
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for(unsigned int k : {8u, 10u, 16u})
  {
    std::vector<NL::Height_fit> draws(20001);
    for(NL::Height_fit& f : draws)
    {
      double s = 0.;
      for(unsigned int j = 0; j + 6 < k; ++j) { const double x = g(rng); s += x * x; }
      f.rms_residual = std::sqrt(s / double(k - 6));
    }
    NL_CHECK_NEAR(NL::estimate_normal_noise_small_patches(draws, k), 1., 0.03);
  }
}

// A reweighting that leaves about six points with weight must not interpolate them: the centre and
// its 7 nearest points alternate at +-8 sigma, 20 points lie on another sheet 20 sigma away, and
// only a cluster of 6 points far from the centre (where the reweighting starts) lies within the
// weights' width, on a curved cap. A 6-unknown fit through them extrapolates the cap to the
// centre (-7.1 sigma here); the guard (`Sheet_weights::min_effective_points`) fits a plane instead,
// whose height at the centre stays within 2.5 sigmas (-1.7 sigma here).
static void reweighting_never_rests_a_quadric_on_six_points()
{
  const double s = 0.1;
  std::vector<Eigen::Vector3d> p;
  p.push_back(Eigen::Vector3d(0., 0., 8. * s));
  for(int a = 0; a < 7; ++a)
  {
    const double phi = 2. * M_PI * double(a) / 7.;
    p.push_back(Eigen::Vector3d(0.3 * std::cos(phi), 0.3 * std::sin(phi), (a % 2 ? 8. : -8.) * s));
  }
  for(int a = 0; a < 6; ++a)
  {
    const double phi = 2. * M_PI * double(a) / 6. + 0.2 * double(a % 2);
    const double r = a % 2 ? 0.3 : 0.15;
    const double u = 2.2 + r * std::cos(phi), v = 2.2 + r * std::sin(phi);
    const double g = (u - 2.2) * (u - 2.2) + (v - 2.2) * (v - 2.2) - 0.1;
    p.push_back(Eigen::Vector3d(u, v, 5. * s * g));
  }
  for(int a = 0; a < 20; ++a)
  {
    const double phi = 2. * M_PI * double(a) / 20.;
    p.push_back(Eigen::Vector3d(1.5 * std::cos(phi), 1.5 * std::sin(phi), 20. * s));
  }
  NL::Oriented_frame f;
  f.mean = Eigen::Vector3d::Zero();
  f.normal = Eigen::Vector3d::UnitZ();
  f.tangent1 = Eigen::Vector3d::UnitX();
  // The reweighting starts from the plane of the patch's first `core` rows: here the cluster.
  std::vector<NL::Index> rows;
  for(std::size_t i = 8; i < 14; ++i)
    rows.push_back(NL::Index(i));
  for(std::size_t i = 0; i < p.size(); ++i)
    if(i < 8 || i >= 14)
      rows.push_back(NL::Index(i));
  NL::Sheet_weights sheet;
  sheet.sigma = s;
  sheet.core = 6;
  const NL::Height_fit fit = NL::fit_height(p, rows.data(), rows.data() + rows.size(), 0, f, 1., sheet);
  NL_CHECK(std::isfinite(fit.fitted_height()));
  NL_CHECK(std::abs(fit.fitted_height()) < 2.5 * s);
  // Without the guard (a minimum of 0 effective points) the same patch gets the quadric through
  // the cluster: this is the failure the guard exists for.
  sheet.min_effective_points = 0.;
  const NL::Height_fit unguarded = NL::fit_height(p, rows.data(), rows.data() + rows.size(), 0, f, 1., sheet);
  NL_CHECK(std::abs(unguarded.fitted_height()) > 5. * s);
}

int main()
{
  sheet_fit_keeps_to_the_centres_plane();
  tilt_turns_the_frame_to_the_plane();
  reweighting_never_rests_a_quadric_on_six_points();
  rows_sorted_by_distance();
  small_patch_noise_correction();
  return nonlocal_test_result();
}
