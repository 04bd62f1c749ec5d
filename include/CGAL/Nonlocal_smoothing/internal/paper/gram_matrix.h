// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_GRAM_MATRIX_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_GRAM_MATRIX_H

#include <Eigen/Core>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// X X^T of a 3 x K matrix, summed column by column. Eigen sends a product with a dynamic inner
// size to its general matrix product, whose packing costs more than the 6 K products of a patch;
// this is also symmetric by construction.
inline Eigen::Matrix3d gram_matrix(const Eigen::Matrix<double, 3, Eigen::Dynamic>& x)
{
  double xx = 0., xy = 0., xz = 0., yy = 0., yz = 0., zz = 0.;
  for(Eigen::Index c = 0; c < x.cols(); ++c)
  {
    const double a = x(0, c), b = x(1, c), d = x(2, c);
    xx += a * a;
    xy += a * b;
    xz += a * d;
    yy += b * b;
    yz += b * d;
    zz += d * d;
  }
  Eigen::Matrix3d g;
  g << xx, xy, xz,
       xy, yy, yz,
       xz, yz, zz;
  return g;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_GRAM_MATRIX_H
