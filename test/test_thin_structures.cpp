// Thin structures under the default call: a wall thinner than the patch radius must stay two
// walls. A patch (or its peer window) that takes points from both sides of a wall fits one
// mid-surface and moves both sheets onto it; these tests measure that collapse directly.
//  - thin plate: two parallel noisy sheets 2 spacings apart (noise 0.3 spacing); after smoothing
//    the sheets must stay farther apart than the clean gap minus one noise sigma, and each must be
//    flatter than before;
//  - closed thin shell: a hollow ball whose wall is 2 spacings thick (outer and inner spheres, the
//    solid between them); the mean of each sheet must not move into the wall by more than sigma.
// Both run with the default call and with K = 12 given, where the wide fits of 48 points run too.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>
#include "test_support.h"

#include <Eigen/Core>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;

// Two noisy square grids z = 0 and z = gap (spacing 1, jittered in the plane so that no two
// sheets' points lie exactly above each other), points of sheet 0 first.
static std::vector<Point> noisy_plate(int side, double gap, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  std::vector<Point> pts;
  for(int sheet = 0; sheet < 2; ++sheet)
    for(int i = 0; i < side; ++i)
      for(int j = 0; j < side; ++j)
        pts.emplace_back(i + jitter(rng) + 0.5 * sheet, j + jitter(rng) + 0.5 * sheet,
                         sheet * gap + sigma * g(rng));
  return pts;
}

struct Sheet_stats
{
  double mean = 0.;
  double rms = 0.; // spread about the sheet's own mean height: flatness
};

// Height statistics of the sheet's interior points (a margin away from the plate's border, where
// the two sheets end and the patches are one-sided).
static Sheet_stats sheet_stats(const std::vector<Point>& pts, std::size_t begin, std::size_t end, double lo, double hi)
{
  double s = 0., s2 = 0., n = 0.;
  for(std::size_t i = begin; i < end; ++i)
  {
    const Point& p = pts[i];
    if(p.x() < lo || p.x() > hi || p.y() < lo || p.y() > hi)
      continue;
    s += p.z(); s2 += p.z() * p.z(); n += 1.;
  }
  Sheet_stats st;
  st.mean = s / n;
  st.rms = std::sqrt((std::max)(s2 / n - st.mean * st.mean, 0.));
  return st;
}

// The default call (k = 0), or the call with K = k.
static CGAL::Nonlocal_smoothing::Statistics smooth(std::vector<Point>& pts, unsigned int k)
{
  if(k == 0)
    return CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(pts);
  return CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(
    pts, CGAL::Nonlocal_smoothing::parameters::number_of_neighbors(k));
}

static void test_thin_plate(unsigned int k)
{
  const int side = 50;
  const double gap = 2., sigma = 0.3;
  const std::size_t half = std::size_t(side) * side;
  for(unsigned seed : {1u, 2u})
  {
    std::vector<Point> pts = noisy_plate(side, gap, sigma, seed);
    const double lo = 8., hi = side - 9.;
    const Sheet_stats b0 = sheet_stats(pts, 0, half, lo, hi), b1 = sheet_stats(pts, half, 2 * half, lo, hi);
    const CGAL::Nonlocal_smoothing::Statistics stats = smooth(pts, k);
    const Sheet_stats a0 = sheet_stats(pts, 0, half, lo, hi), a1 = sheet_stats(pts, half, 2 * half, lo, hi);
    std::cout << "thin plate, seed " << seed << ", K = " << stats.number_of_neighbors << ", wide fits "
              << stats.wide_fit_size << ": gap "
              << b1.mean - b0.mean << " -> " << a1.mean - a0.mean << " (clean " << gap << "), rms "
              << b0.rms << " / " << b1.rms << " -> " << a0.rms << " / " << a1.rms << std::endl;
    NL_CHECK(a1.mean - a0.mean > gap - sigma);
    NL_CHECK(a0.rms < b0.rms);
    NL_CHECK(a1.rms < b1.rms);
  }
}

// Points on the sphere of radius r about the origin, noisy along every axis.
static void add_noisy_sphere(std::vector<Point>& pts, std::size_t n, double r, double sigma, std::mt19937& rng)
{
  std::normal_distribution<double> g;
  for(std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d = r * d.normalized() + sigma * Eigen::Vector3d(g(rng), g(rng), g(rng));
    pts.emplace_back(d.x(), d.y(), d.z());
  }
}

static double mean_radius(const std::vector<Point>& pts, std::size_t begin, std::size_t end)
{
  double s = 0.;
  for(std::size_t i = begin; i < end; ++i)
    s += std::sqrt(CGAL::squared_distance(pts[i], Point(0., 0., 0.)));
  return s / double(end - begin);
}

static void test_closed_thin_shell(unsigned int k)
{
  // Outer sphere of radius 1 with 5000 points: spacing s = sqrt(4 pi / 5000) ~ 0.050; the inner
  // sphere lies 2 s deeper, sampled at the same density. Noise 0.3 s.
  const std::size_t n_outer = 5000;
  const double s = std::sqrt(4. * M_PI / double(n_outer));
  const double r_outer = 1., r_inner = 1. - 2. * s, sigma = 0.3 * s;
  const std::size_t n_inner = std::size_t(double(n_outer) * r_inner * r_inner);
  std::mt19937 rng(7);
  std::vector<Point> pts;
  add_noisy_sphere(pts, n_outer, r_outer, sigma, rng);
  add_noisy_sphere(pts, n_inner, r_inner, sigma, rng);
  const double before_outer = mean_radius(pts, 0, n_outer), before_inner = mean_radius(pts, n_outer, pts.size());
  const CGAL::Nonlocal_smoothing::Statistics stats = smooth(pts, k);
  const double after_outer = mean_radius(pts, 0, n_outer), after_inner = mean_radius(pts, n_outer, pts.size());
  std::cout << "closed thin shell, K = " << stats.number_of_neighbors << ", wide fits " << stats.wide_fit_size
            << ": outer mean radius " << before_outer
            << " -> " << after_outer << " (clean " << r_outer << "), inner " << before_inner << " -> "
            << after_inner << " (clean " << r_inner << "), sigma " << sigma << std::endl;
  // Inward for the solid wall: the outer sheet towards the centre, the inner sheet away from it.
  NL_CHECK(after_outer > r_outer - sigma);
  NL_CHECK(after_inner < r_inner + sigma);
  NL_CHECK(after_outer - after_inner > (r_outer - r_inner) - sigma);
}

int main()
{
  // The default call, K = 12 given, where the wide fits of 48 points run as well, and K = 50 given
  // (the paper's K at 10k points), where those of 100 points do.
  for(unsigned int k : {0u, 12u, 50u})
  {
    test_thin_plate(k);
    test_closed_thin_shell(k);
  }
  return nonlocal_test_result();
}
