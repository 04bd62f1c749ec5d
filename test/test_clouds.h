// Synthetic clouds shared by the whole-filter tests: their error is measurable without a mesh.
#ifndef CGAL_NONLOCAL_SMOOTHING_TEST_CLOUDS_H
#define CGAL_NONLOCAL_SMOOTHING_TEST_CLOUDS_H

#include <Eigen/Core>

#include <cstddef>
#include <random>
#include <vector>

// `n` points of the unit sphere around `centre`, each moved by isotropic Gaussian noise of standard
// deviation `sigma`, then scaled by `scale` (about the origin); the same cloud for the same seed.
template <typename Point>
std::vector<Point> noisy_sphere(std::size_t n, double sigma, unsigned seed,
                                const Eigen::Vector3d& centre = Eigen::Vector3d(3., -2., 5.), double scale = 1.)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Point> pts;
  for(std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d.normalize();
    d += sigma * Eigen::Vector3d(g(rng), g(rng), g(rng));
    const Eigen::Vector3d p = scale * (centre + d);
    pts.emplace_back(p.x(), p.y(), p.z());
  }
  return pts;
}

#endif // CGAL_NONLOCAL_SMOOTHING_TEST_CLOUDS_H
