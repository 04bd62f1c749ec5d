// Random test clouds shared by the tests of the neighbourhood stages.
#ifndef NONLOCAL_TEST_RANDOM_CLOUDS_H
#define NONLOCAL_TEST_RANDOM_CLOUDS_H

#include <Eigen/Core>

#include <random>
#include <vector>

// n points uniform in the cube [-1, 1]^3, the same for the same seed.
inline std::vector<Eigen::Vector3d> random_cube_points(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Eigen::Vector3d> p(n);
  for(auto& q : p)
    q = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return p;
}

#endif // NONLOCAL_TEST_RANDOM_CLOUDS_H
