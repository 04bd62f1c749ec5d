// Noise level from quadric residuals: a noisy sampled sphere gives back the noise's standard
// deviation; a noise-free one gives ~0; the lower decile reads the median of single-sheet fits
// among fits across walls and among fits that read no noise; descriptor normalisation divides by
// sigma / sqrt(count).
#include <CGAL/Nonlocal_smoothing/internal/improved/normal_noise_estimation.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/oriented_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>

#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

// Deterministic normal deviates (splitmix64 + Box-Muller), independent of the standard library.
struct Rng
{
  std::uint64_t s;
  double uniform()
  {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double(z >> 11) + 0.5) / 9007199254740992.;
  }
  double normal() { return std::sqrt(-2. * std::log(uniform())) * std::cos(2. * M_PI * uniform()); }
};

static double estimate(double sigma)
{
  Rng rng{42};
  std::vector<Eigen::Vector3d> p;
  const std::size_t n = 4000;
  const double golden = M_PI * (3. - std::sqrt(5.));
  for(std::size_t i = 0; i < n; ++i)
  {
    const double z = 1. - 2. * (double(i) + 0.5) / double(n), s = std::sqrt(1. - z * z);
    const Eigen::Vector3d q(s * std::cos(golden * double(i)), s * std::sin(golden * double(i)), z);
    p.push_back(q + sigma * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()));
  }
  const NL::Patches patches = NL::compute_patches<CGAL::Sequential_tag>(p, 40, 0.);
  const std::vector<NL::Oriented_frame> frames = NL::compute_pca_frames<CGAL::Sequential_tag>(p, patches);
  const std::vector<NL::Height_fit> fits = NL::compute_height_fits<CGAL::Sequential_tag>(p, patches, frames);
  return NL::estimate_normal_noise(fits);
}

int main()
{
  NL_CHECK(estimate(0.) < 1e-4);
  const double s = estimate(0.01);
  std::cout << "sigma 0.01 estimated as " << s << std::endl;
  NL_CHECK(std::abs(s - 0.01) < 0.001);
  const double t = estimate(0.03);
  std::cout << "sigma 0.03 estimated as " << t << std::endl;
  NL_CHECK(std::abs(t - 0.03) < 0.003);

  // residual spread: 1.4826 x median |c - a|
  {
    std::vector<NL::Height_fit> fits(3);
    fits[0].centre_height = 1.; fits[0].coefficients[0] = 0.;   // 1
    fits[1].centre_height = -2.; fits[1].coefficients[0] = 0.;  // 2
    fits[2].centre_height = 0.5; fits[2].coefficients[0] = 0.;  // 0.5
    NL_CHECK_NEAR(NL::residual_spread(fits), 1.4826, 1e-12);
    fits[0].rms_residual = 3.; fits[1].rms_residual = 1.; fits[2].rms_residual = 2.;
    NL_CHECK_NEAR(NL::estimate_normal_noise(fits), 2., 0.);
  }

  // single-sheet median noise: the lower decile, scaled by the median-to-decile ratio of
  // sqrt(chi^2_d / d) (Wilson-Hilferty)
  {
    auto wilson_hilferty = [](double d, double z) { return std::pow(1. - 2. / (9. * d) + z * std::sqrt(2. / (9. * d)), 1.5); };
    const double z10 = -1.2815515655446004;
    // 100 ... 109, shuffled; rank 1 is 101 (ten fits: none is below the floor, 0.83 of the median)
    std::vector<NL::Height_fit> fits(10);
    for(std::size_t i = 0; i < 10; ++i)
      fits[(i * 7) % 10].rms_residual = double(100 + i);
    NL_CHECK_NEAR(NL::estimate_single_sheet_median_noise(fits, 26),
                  101. * wilson_hilferty(20., 0.) / wilson_hilferty(20., z10), 1e-12);
    NL_CHECK_NEAR(NL::estimate_single_sheet_median_noise(fits, 6), NL::estimate_normal_noise(fits), 0.);
    NL_CHECK(NL::estimate_single_sheet_median_noise(std::vector<NL::Height_fit>(), 26) == 0.);

    // Residuals of Gaussian noise with d = 20 degrees of freedom: the decile reads their median. With
    // 30% of the fits across a wall (residuals three times larger, all above the decile) the decile
    // of the mixture is the clean residuals' quantile 0.1 / 0.7, about 4% above their median once
    // scaled, where the median reads the clean quantile 0.5 / 0.7, 9% above.
    Rng rng{7};
    const std::size_t n = 20000, d = 20;
    std::vector<NL::Height_fit> clean(n);
    for(NL::Height_fit& f : clean)
    {
      double chi2 = 0.;
      for(std::size_t j = 0; j < d; ++j)
      {
        const double x = rng.normal();
        chi2 += x * x;
      }
      f.rms_residual = 0.01 * std::sqrt(chi2 / double(d));
    }
    const double median = NL::estimate_normal_noise(clean);
    const double single = NL::estimate_single_sheet_median_noise(clean, d + 6);
    std::cout << "clean residuals: median " << median << ", from the lower decile " << single << std::endl;
    NL_CHECK(std::abs(single / median - 1.) < 0.02);
    std::vector<NL::Height_fit> mixed = clean;
    for(std::size_t i = 0; i < n; i += 10)
      for(std::size_t j = i; j < i + 3; ++j)
        mixed[j].rms_residual *= 3.;
    std::vector<double> kept; // the clean residuals left in the mixture
    for(std::size_t i = 0; i < n; ++i)
      if(i % 10 >= 3)
        kept.push_back(clean[i].rms_residual);
    std::sort(kept.begin(), kept.end());
    const double expected = kept[std::size_t(0.1 * double(n))] * wilson_hilferty(20., 0.) / wilson_hilferty(20., z10);
    const double mixed_single = NL::estimate_single_sheet_median_noise(mixed, d + 6);
    std::cout << "30% across walls: median " << NL::estimate_normal_noise(mixed) << ", from the lower decile "
              << mixed_single << " (expected " << expected << ")" << std::endl;
    NL_CHECK_NEAR(mixed_single, expected, 1e-15);
    NL_CHECK(std::abs(mixed_single / median - 1.) < 0.06);
    NL_CHECK(NL::estimate_normal_noise(mixed) / median - 1. > 0.07);

    // Fits that read no noise (a patch of one scan line lies in the plane of its rays): with 20% of
    // the fits at 1e-9 of the noise the plain decile would read them; the floor leaves them out and
    // the decile is that of the others, rank 0.1 x 16,000 among them.
    std::vector<NL::Height_fit> lines = clean;
    for(std::size_t i = 0; i < n; i += 5)
      lines[i].rms_residual = 1e-11 * double(1 + i % 7);
    std::vector<double> noisy; // the fits that read the noise
    for(std::size_t i = 0; i < n; ++i)
      if(i % 5 != 0)
        noisy.push_back(clean[i].rms_residual);
    std::sort(noisy.begin(), noisy.end());
    const double expected_lines =
      noisy[std::size_t(0.1 * double(noisy.size()))] * wilson_hilferty(20., 0.) / wilson_hilferty(20., z10);
    const double lines_single = NL::estimate_single_sheet_median_noise(lines, d + 6);
    std::cout << "20% reading no noise: median " << NL::estimate_normal_noise(lines) << ", from the lower decile "
              << lines_single << " (expected " << expected_lines << ")" << std::endl;
    NL_CHECK_NEAR(lines_single, expected_lines, 1e-15);
    NL_CHECK(std::abs(lines_single / median - 1.) < 0.02);
    // Without the floor (the smoothed cloud's fits) the decile is read on every fit.
    NL_CHECK(NL::estimate_single_sheet_median_noise(lines, d + 6, false) < 1e-9);
    NL_CHECK_NEAR(NL::estimate_single_sheet_median_noise(mixed, d + 6, false), mixed_single, 1e-15);
  }

  // normalisation: component k scaled by sqrt(median count behind k) / sigma, the ring's count for
  // a ring mean and half of it for a harmonic
  {
    std::vector<NL::Height_ring_descriptor> d(3);
    NL::Ring_count_histogram<NL::Height_ring_layout::rings> c(20);
    for(std::size_t i = 0; i < 3; ++i)
    {
      for(std::size_t k = 0; k < d[i].size(); ++k)
        d[i][k] = double(i + 1);
      NL::Ring_counts counts;
      for(std::size_t r = 0; r < NL::Height_ring_layout::rings; ++r)
        counts[r] = r == 0 ? std::uint32_t(4 * (i + 1)) : 18u; // median count: 8 for ring 0, 18 otherwise
      c.add(counts);
    }
    NL::normalize_descriptors(d, c, 0.5);
    NL_CHECK_NEAR(d[1][0], 2. * std::sqrt(8.) / 0.5, 1e-12);  // ring 0's mean
    NL_CHECK_NEAR(d[1][1], 2. * std::sqrt(4.) / 0.5, 1e-12);  // ring 0's first harmonic: 8 / 2 points
    NL_CHECK_NEAR(d[2][3], 3. * std::sqrt(18.) / 0.5, 1e-12); // ring 1's mean
    NL_CHECK_NEAR(d[2][5], 3. * 3. / 0.5, 1e-12);             // ring 1's second harmonic: 9 points
  }
  return nonlocal_test_result();
}
