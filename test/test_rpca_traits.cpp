// Eigen_rpca_traits: a known low-rank + sparse split is recovered, the ALM invariants hold, and
// degenerate patches give finite results.
#include <CGAL/Eigen_rpca_traits.h>
#include "test_support.h"

#include <random>

typedef CGAL::Eigen_rpca_traits::Matrix Matrix;

static void known_split()
{
  // Hand-checkable optimality (Candes et al. 2011, Lemma 2.4 without noise): for a rank-1 M = u v^T
  // whose entries of U V^T are all below lambda, (L, S) = (M, 0) is optimal; for M = a e_1 e_j^T,
  // lambda < 1 makes (0, M) optimal (certificate Y = lambda e_1 e_j^T, spectral norm lambda).
  const int k = 200;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  const Eigen::Vector3d dir = Eigen::Vector3d(1., 2., -0.5).normalized();
  Matrix low(3, k);
  for(int c = 0; c < k; ++c)
    low.col(c) = u(rng) * dir;
  const CGAL::Eigen_rpca_traits rpca; // lambda = 1/sqrt(3) > max |U V^T| here
  const auto r = rpca.decompose(low);
  NL_CHECK(r.converged);
  NL_CHECK((r.low_rank - low).norm() / low.norm() < 1e-6);
  NL_CHECK(r.sparse.norm() / low.norm() < 1e-6);
  NL_CHECK_NEAR(r.singular_values[0], low.jacobiSvd().singularValues()(0), 1e-6);

  Matrix spike = Matrix::Zero(3, k);
  spike(0, 17) = 5.;
  const auto rs = rpca.decompose(spike);
  NL_CHECK(rs.low_rank.norm() < 1e-6);
  NL_CHECK((rs.sparse - spike).norm() < 1e-6);

  // The line plus four gross errors, decomposed by the independent Python reference
  // (shared/reference/ref_nonlocal.py rpca_single, same matrix): singular values of L and
  // iteration counts for lambda = 1/sqrt(K) and 1/sqrt(3).
  Matrix noisy = low;
  noisy(0, 10) += 4.; noisy(1, 50) -= 3.; noisy(2, 120) += 5.; noisy(0, 170) -= 4.;
  const auto a = CGAL::Eigen_rpca_traits(1. / std::sqrt(double(k))).decompose(noisy);
  NL_CHECK_NEAR(a.singular_values[0], 4.61315060, 1e-6); // ALM stops at 1e-7 relative residual
  NL_CHECK_NEAR(a.singular_values[1], 3.28806415e-05, 1e-8);
  NL_CHECK(a.iterations == 32);
  const auto b = rpca.decompose(noisy);
  NL_CHECK_NEAR(b.singular_values[0], 8.12391437, 1e-6);
  NL_CHECK_NEAR(b.singular_values[1], 1.81587702, 1e-6);
  NL_CHECK_NEAR(b.singular_values[2], 0.28201728, 1e-6);
  NL_CHECK(b.iterations == 19);
}

static void constraint_and_order()
{
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  Matrix m(3, 60);
  for(int c = 0; c < 60; ++c)
    m.col(c) = Eigen::Vector3d(3. * g(rng), g(rng), 0.1 * g(rng));
  const CGAL::Eigen_rpca_traits rpca; // default lambda = 1/sqrt(3)
  NL_CHECK_NEAR(rpca.lambda(), 1. / std::sqrt(3.), 1e-15);
  const auto r = rpca.decompose(m);
  NL_CHECK(r.converged);
  NL_CHECK((m - r.low_rank - r.sparse).norm() / m.norm() < 1e-7);
  NL_CHECK(r.singular_values[0] >= r.singular_values[1] && r.singular_values[1] >= r.singular_values[2]);
  // The singular values returned are those of L.
  const Eigen::Vector3d sv = r.low_rank.jacobiSvd().singularValues();
  for(int d = 0; d < 3; ++d)
    NL_CHECK_NEAR(r.singular_values[d], sv(d), 1e-9 * sv(0));
  // Scale equivariance of the decomposition (both norms are 1-homogeneous).
  const auto r2 = rpca.decompose(8. * m);
  for(int d = 0; d < 3; ++d)
    NL_CHECK_NEAR(r2.singular_values[d], 8. * r.singular_values[d], 1e-6 * r.singular_values[0]);
}

static void degenerate_patches()
{
  const CGAL::Eigen_rpca_traits rpca;
  const auto zero = rpca.decompose(Matrix::Zero(3, 20)); // coincident points, centred
  NL_CHECK(zero.low_rank.allFinite() && zero.sparse.allFinite());
  NL_CHECK(zero.singular_values[0] == 0. && zero.singular_values[2] == 0.);

  Matrix line(3, 20), plane(3, 20);
  for(int c = 0; c < 20; ++c)
  {
    line.col(c) = (c - 9.5) * Eigen::Vector3d(1., 1., 1.);
    plane.col(c) = Eigen::Vector3d(c % 5 - 2., c / 5 - 1.5, 0.);
  }
  for(const Matrix* m : { &line, &plane })
  {
    const auto r = rpca.decompose(*m);
    NL_CHECK(r.low_rank.allFinite() && r.sparse.allFinite());
    NL_CHECK(std::isfinite(r.singular_values[0]) && r.singular_values[0] > 0.);
    NL_CHECK(r.singular_values[2] < 1e-6 * r.singular_values[0]);
  }
  const auto rl = rpca.decompose(line);
  NL_CHECK(rl.singular_values[1] < 1e-6 * rl.singular_values[0]);
}

static void bad_parameters()
{
  NL_CHECK_THROWS(CGAL::Eigen_rpca_traits(0.5, 0.));
  NL_CHECK_THROWS(CGAL::Eigen_rpca_traits(0.5, 1e-7, 0));
  NL_CHECK_THROWS(CGAL::Eigen_rpca_traits(0.5, 1e-7, 100, 1.));
  NL_CHECK_THROWS(CGAL::Eigen_rpca_traits(std::nan("")));
  // A tiny iteration cap is honoured and reported.
  Matrix m = Matrix::Random(3, 30);
  const auto r = CGAL::Eigen_rpca_traits(0., 1e-12, 2).decompose(m);
  NL_CHECK(r.iterations == 2 && !r.converged);
}

int main()
{
  known_split();
  constraint_and_order();
  degenerate_patches();
  bad_parameters();
  return nonlocal_test_result();
}
