// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_EIGEN_RPCA_TRAITS_H
#define CGAL_EIGEN_RPCA_TRAITS_H

#include <CGAL/Nonlocal_smoothing/internal/paper/gram_matrix.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace CGAL {

/*!
\ingroup PkgNonlocalSmoothingRef

\brief Robust PCA of a \f$3 \times K\f$ patch by the inexact augmented Lagrange multiplier method
of Lin, Chen and Ma (2010), backed by \ref thirdpartyEigen "Eigen".

It solves Principal Component Pursuit,
\f$\min \|L\|_* + \lambda \|S\|_1\f$ subject to \f$M = L + S\f$, exactly as the authors'
`inexact_alm_rpca.m`:
\f$\mu_0 = 1.25 / \|M\|_2\f$, \f$\bar\mu = 10^7 \mu_0\f$, \f$\mu_{k+1} = \min(\rho\,\mu_k, \bar\mu)\f$,
\f$Y_0 = M / \max(\|M\|_2, \|M\|_\infty / \lambda)\f$, \f$S \leftarrow \mathcal{S}_{\lambda/\mu}(M - L + Y/\mu)\f$,
\f$L \leftarrow \mathcal{D}_{1/\mu}(M - S + Y/\mu)\f$, stopping when
\f$\|M - L - S\|_F / \|M\|_F <\f$ `tolerance` or after `maximum_iterations`.

<b>Choice of \f$\lambda\f$.</b> The default is \f$\lambda = 1/\sqrt{3}\f$, i.e. \f$1/\sqrt{m}\f$ for the
\f$m \times n = 3 \times K\f$ patch: this is the default of the authors' MATLAB code, which the paper says it
uses unchanged. The value \f$1/\sqrt{\max(m,n)} = 1/\sqrt{K}\f$ of the PCP theory puts about 95% of a patch's
energy into the sparse part, which makes descriptors nearly identical and the threshold meaningless;
it remains available through the constructor.

The singular value decompositions of the \f$3 \times K\f$ iterates are computed from their \f$3 \times 3\f$
Gram matrices, so one iteration costs \f$O(K)\f$.

Degenerate patches are handled without NaN: a zero patch gives \f$L = S = 0\f$; rank-deficient
(coincident, collinear, planar) patches give zero singular values.

\cgalModels `RpcaTraits`
*/
class Eigen_rpca_traits
{
public:
  /// Floating-point type.
  typedef double FT;
  /// Dense \f$3 \times K\f$ matrix, one centred point per column.
  typedef Eigen::Matrix<double, 3, Eigen::Dynamic> Matrix;

  /// Result of a decomposition.
  struct Result
  {
    Matrix low_rank;                    ///< \f$L\f$
    Matrix sparse;                      ///< \f$S\f$
    std::array<double, 3> singular_values = {{0., 0., 0.}}; ///< of \f$L\f$, in decreasing order
    std::size_t iterations = 0;         ///< ALM iterations performed
    bool converged = true;              ///< the tolerance was met before `maximum_iterations`
  };

  /// \f$\lambda\f$ given by `lambda`; a non-positive `lambda` means the default \f$1/\sqrt{3}\f$.
  /// \pre `rho > 1`, `tolerance > 0`, `maximum_iterations > 0`, `mu_scale > 0`
  explicit Eigen_rpca_traits(double lambda = 0.,
                             double tolerance = 1e-7,
                             std::size_t maximum_iterations = 1000,
                             double rho = 1.5,
                             double mu_scale = 1.25)
    : m_lambda(lambda > 0. ? lambda : 1. / std::sqrt(3.)),
      m_tolerance(tolerance), m_maximum_iterations(maximum_iterations),
      m_rho(rho), m_mu_scale(mu_scale)
  {
    if(!(std::isfinite(lambda)) || !(tolerance > 0.) || !(rho > 1.) || maximum_iterations == 0 || !(mu_scale > 0.))
      throw std::invalid_argument("Eigen_rpca_traits: need finite lambda, tolerance > 0, rho > 1, "
                                  "maximum_iterations > 0 and mu_scale > 0");
  }

  double lambda() const { return m_lambda; }
  double tolerance() const { return m_tolerance; }
  std::size_t maximum_iterations() const { return m_maximum_iterations; }
  double rho() const { return m_rho; }
  double mu_scale() const { return m_mu_scale; }

  /// Decomposes `m` (\f$3 \times K\f$) into low-rank and sparse parts.
  Result decompose(const Matrix& m) const
  {
    Result r;
    const Eigen::Index n = m.cols();
    r.low_rank = Matrix::Zero(3, n);
    r.sparse = Matrix::Zero(3, n);
    const double m_norm = m.norm();
    if(!(m_norm > 0.) || !std::isfinite(m_norm))
      return r; // nothing to decompose; non-finite input is rejected by the caller

    Matrix& a = r.low_rank;
    Matrix& e = r.sparse;
    const double norm_two = largest_singular_value(m);
    double mu = m_mu_scale / norm_two;
    const double mu_bar = mu * 1e7;
    Matrix y = m / (std::max)(norm_two, m.cwiseAbs().maxCoeff() / m_lambda);
    Matrix t(3, n), z(3, n);

    for(;;)
    {
      ++r.iterations;
      const double inv_mu = 1. / mu;
      t = m - a + inv_mu * y;
      soft_threshold(t, m_lambda * inv_mu, e);
      t = m - e + inv_mu * y;
      singular_value_threshold(t, inv_mu, a);
      z = m - a - e;
      y += mu * z;
      mu = (std::min)(mu * m_rho, mu_bar);
      if(z.norm() / m_norm < m_tolerance)
        break;
      if(r.iterations >= m_maximum_iterations)
      {
        r.converged = false;
        break;
      }
    }
    r.singular_values = singular_values(a);
    return r;
  }

  /// Singular values of `x` (\f$3 \times K\f$) in decreasing order.
  static std::array<double, 3> singular_values(const Matrix& x)
  {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(gram(x), Eigen::EigenvaluesOnly);
    const Eigen::Vector3d ev = es.eigenvalues(); // increasing
    return {{ std::sqrt((std::max)(ev(2), 0.)), std::sqrt((std::max)(ev(1), 0.)),
              std::sqrt((std::max)(ev(0), 0.)) }};
  }

private:
  static Eigen::Matrix3d gram(const Matrix& x)
  {
    return Nonlocal_smoothing::internal::gram_matrix(x);
  }

  static double largest_singular_value(const Matrix& x)
  {
    return singular_values(x)[0];
  }

  static void soft_threshold(const Matrix& t, double tau, Matrix& out)
  {
    out = (t.array() - tau).max(0.) + (t.array() + tau).min(0.);
  }

  // D_tau(X) = U diag(max(s - tau, 0)) V^T = U diag(max(1 - tau/s, 0)) U^T X, as V = X^T U diag(1/s).
  static void singular_value_threshold(const Matrix& x, double tau, Matrix& out)
  {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(gram(x));
    const Eigen::Vector3d ev = es.eigenvalues();
    Eigen::Vector3d shrink;
    for(int k = 0; k < 3; ++k)
    {
      const double s = std::sqrt((std::max)(ev(k), 0.));
      shrink(k) = (s > tau) ? (s - tau) / s : 0.;
    }
    const Eigen::Matrix3d& u = es.eigenvectors();
    const Eigen::Matrix3d p = u * shrink.asDiagonal() * u.transpose();
    out.noalias() = p.lazyProduct(x); // a 3 x 3 factor: the coefficient-based product is the cheaper one
  }

  double m_lambda;
  double m_tolerance;
  std::size_t m_maximum_iterations;
  double m_rho;
  double m_mu_scale;
};

} // namespace CGAL

#endif // CGAL_EIGEN_RPCA_TRAITS_H
