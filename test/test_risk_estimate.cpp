// The risk estimate of the result (Stein's unbiased risk estimate, risk_estimate.h) and the fits'
// leverage it reads:
//  - the leverage of a plain fit is the derivative of the fitted height with respect to the
//    centre's own height, checked by a finite difference (the fit is linear in the heights);
//  - one point's estimate on hand-computable cases;
//  - unbiasedness on a shrinkage of known divergence, by Monte-Carlo;
//  - the whole filter on a noisy sphere: the noise it reads and the error it estimates, against the
//    true distances from the sphere.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/height_fits.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/risk_estimate.h>

#include "test_support.h"

#include <cmath>
#include <random>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;
typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;

static void leverage_is_the_derivative_of_the_fitted_height()
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  std::normal_distribution<double> noise(0., 0.05);
  std::vector<Eigen::Vector3d> p(1, Eigen::Vector3d(0., 0., 0.));
  while(p.size() < 30)
  {
    const double u = uniform(rng), v = uniform(rng);
    if(u * u + v * v <= 1.)
      p.push_back(Eigen::Vector3d(u, v, 0.3 * u * u - 0.2 * v * v + noise(rng)));
  }
  std::vector<NL::Index> row(p.size());
  for(std::size_t i = 0; i < p.size(); ++i)
    row[i] = NL::Index(i);
  NL::Oriented_frame f;
  f.mean = Eigen::Vector3d(0.1, -0.05, 0.02);
  f.normal = Eigen::Vector3d::UnitZ();
  f.tangent1 = Eigen::Vector3d::UnitX();
  const NL::Height_fit fit = NL::fit_height(p, row.data(), row.data() + row.size(), 0, f, 1.);
  const double eps = 1e-4;
  std::vector<Eigen::Vector3d> q = p;
  q[0].z() += eps;
  const NL::Height_fit moved = NL::fit_height(q, row.data(), row.data() + row.size(), 0, f, 1.);
  const double derivative = (moved.fitted_height() - fit.fitted_height()) / eps;
  NL_CHECK_NEAR(double(fit.leverage), derivative, 1e-5);
  // A quadric on about 30 points of a disc: the centre's leverage is about 4 / 30 (the intercept's
  // variance factor over a uniform disc is 4 / K), well inside (0, 1).
  NL_CHECK(fit.leverage > 0.05f && fit.leverage < 0.3f);
  // A centre that is not in its patch has no leverage.
  const NL::Height_fit outside = NL::fit_height(p, row.data() + 1, row.data() + row.size(), 0, f, 1.);
  NL_CHECK(outside.leverage == 0.f);
}

static void one_point()
{
  const double sigma = 0.2, h = 0.1;
  // Not moved: the error is the noise.
  NL_CHECK_NEAR(NL::point_risk(0., 1.7, h, sigma), sigma * sigma, 1e-15);
  // A move that removes exactly the noise's expected share: sigma^2 h left.
  NL_CHECK_NEAR(NL::point_risk(1., sigma * sigma * (1. - h), h, sigma), sigma * sigma * h, 1e-15);
  // Half of a move of length 0.3: 0.0225 + 0.04 - 2 * 0.5 * 0.04 * 0.9.
  NL_CHECK_NEAR(NL::point_risk(0.5, 0.09, h, sigma), 0.0225 + 0.04 - 0.036, 1e-15);
}

// y = x + noise, the "filter" keeps the fraction h of the noise (divergence h): the result's error
// is h^2 sigma^2, which the estimate must find without knowing x.
static void unbiased_on_a_known_shrinkage()
{
  std::mt19937 rng(5);
  const double sigma = 0.01, h = 0.2;
  std::normal_distribution<double> noise(0., sigma);
  const std::size_t n = 200000;
  std::vector<float> squared(n), leverage(n, float(h));
  for(std::size_t i = 0; i < n; ++i)
  {
    const double y = noise(rng);
    const double d = -(1. - h) * y;
    squared[i] = float(d * d);
  }
  const NL::Risk_estimate r = NL::estimate_risk(squared, leverage, sigma, 1.);
  NL_CHECK_NEAR(r.error_before, sigma, 1e-15);
  // The mean of n chi-square terms: a relative spread of about sqrt(2 / n) of sigma^2 (1 - h)^2 in
  // the estimate of h^2 sigma^2, i.e. 0.01 of it here; 5 of those.
  NL_CHECK_NEAR(r.error_after * r.error_after, h * h * sigma * sigma, 0.05 * h * h * sigma * sigma + 5. * std::sqrt(2. / double(n)) * sigma * sigma);
  NL_CHECK_NEAR(r.error_full_moves, r.error_after, 1e-15);
  // Half of the moves: E = (1 - (1 - h) / 2)^2 sigma^2 = 0.36 sigma^2.
  const NL::Risk_estimate half = NL::estimate_risk(squared, leverage, sigma, 0.5);
  NL_CHECK_NEAR(half.error_after * half.error_after, 0.36 * sigma * sigma, 0.02 * sigma * sigma);
}

// A unit sphere, 20k points, noise 0.3 of the spacing: the filter reads the noise, and its estimate
// of the result's RMS distance from the sphere is checked against the true one.
static void whole_filter_on_a_sphere()
{
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  const std::size_t n = 20000;
  const double spacing = std::sqrt(4. * M_PI / double(n)), sigma = 0.3 * spacing;
  std::vector<Point> pts;
  for(std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d.normalize();
    d += sigma * Eigen::Vector3d(g(rng), g(rng), g(rng));
    pts.emplace_back(d.x(), d.y(), d.z());
  }
  auto rms_distance = [](const std::vector<Point>& q) {
    double s = 0.;
    for(const Point& p : q)
    {
      const double e = std::sqrt(CGAL::squared_distance(p, Point(CGAL::ORIGIN))) - 1.;
      s += e * e;
    }
    return std::sqrt(s / double(q.size()));
  };
  const double before = rms_distance(pts);
  const CGAL::Nonlocal_smoothing::Statistics st = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(pts);
  const double after = rms_distance(pts);
  std::cout << "sphere: noise " << sigma << " read " << st.noise_sigma << "; RMS distance before " << before
            << " estimated " << st.estimated_error_before << ", after " << after << " estimated "
            << st.estimated_error_after << std::endl;
  // The noise reading: within 10% (the lower-decile reading of the fits is within a few percent
  // on a smooth single sheet).
  NL_CHECK_NEAR(st.noise_sigma, sigma, 0.1 * sigma);
  NL_CHECK_NEAR(st.estimated_error_before, st.noise_sigma, 1e-15);
  // The estimate of the result's error: a difference of terms of size sigma^2, off by about twice
  // the noise reading's relative error times sigma^2 (risk_estimate.h); 2 x 10% of sigma^2.
  NL_CHECK(after < 0.5 * before);
  NL_CHECK_NEAR(st.estimated_error_after * st.estimated_error_after, after * after, 0.2 * sigma * sigma);
}

int main()
{
  leverage_is_the_derivative_of_the_fitted_height();
  one_point();
  unbiased_on_a_known_shrinkage();
  whole_filter_on_a_sphere();
  return nonlocal_test_result();
}
