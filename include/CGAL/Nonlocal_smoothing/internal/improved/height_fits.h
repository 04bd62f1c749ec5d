// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_HEIGHT_FITS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_HEIGHT_FITS_H

#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>
#include <CGAL/Nonlocal_smoothing/internal/common/point_loop.h>
#include <CGAL/Nonlocal_smoothing/internal/common/streaming_median.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/oriented_frames.h>

#include <Eigen/Core>
#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {


// The height field of patch i over its oriented PCA plane (through the patch mean, normal n_i):
// a neighbour p_k has height h_k = (p_k - mean_i).n_i and tangential offset (u_k, v_k) from the
// central point p_i. Everything below is computed in these coordinates.
struct Height_fit
{
  double centre_height = 0.;  // c_i = (p_i - mean_i).n_i
  double rms_residual = 0.;   // sqrt(sum of squared residuals / (n - 6)): the patch's noise level
  double radius = 0.;         // largest tangential distance of a patch point from p_i
  std::array<double, 6> coefficients{{0., 0., 0., 0., 0., 0.}}; // the quadric, in (u, v) scaled by inverse_scale
  double inverse_scale = 1.;
  // The centre's leverage: the derivative of the fitted height a_i with respect to the centre's own
  // height, w_i [(A^T W A)^-1]_00 for the weighted least squares of the last round (the centre sits
  // at u = v = 0, where the quadric's row is (1, 0, ..., 0)), the weights held fixed; 0 where the
  // centre is not in its patch. It is the fit's share of the divergence in Stein's unbiased risk
  // estimate (`sure_move_fractions.h`); single precision is plenty for it.
  float leverage = 0.f;

  // a_i: the local quadric h(u,v) fitted to the whole patch, at (0,0) (its constant coefficient,
  // not stored twice: 8 bytes per point at the iteration's peak).
  double fitted_height() const { return coefficients[0]; }
};

// Least-squares quadric h = a + b u + c v + d u^2 + e uv + f v^2 over all points of the patch (the
// central one included, like `jet_smooth_point_set()` with degree 2). `scale` only conditions the
// normal equations. With fewer than 7 points the fit degenerates to the plane (a = 0).
//
// With `sheet.sigma > 0` the fit keeps to the central point's own sheet (see `Sheet_weights`): a
// wall thinner than the patch radius puts the points of its other side at about the wall's
// thickness from the centre's surface, where a plain fit would average both sides into one
// mid-surface and move both onto it.
struct Sheet_weights
{
  // Gaussian weights exp(-r^2 / (2 tau^2)), tau = tau_in_sigmas x sigma, on the residuals r to the
  // current fit (iteratively reweighted least squares, `rounds` times), starting from the plane
  // fitted to the first `core` points of the patch (the centre's nearest neighbours, closer than
  // the other side). sigma is the estimated noise; 0 gives the plain fit.
  double sigma = 0.;
  double tau_in_sigmas = 2.;
  unsigned int core = 8;
  unsigned int rounds = 2;
  // The fewest points, counted by Kish's effective number, that a reweighted quadric may rest on;
  // below, the round fits a plane (3 unknowns). 9 = the quadric's 6 unknowns + 3.
  double min_effective_points = 9.;
};

namespace height_fit_detail {

inline Eigen::Matrix<double, 6, 1> quadric_row(double u, double v)
{
  Eigen::Matrix<double, 6, 1> row;
  row << 1., u, v, u * u, u * v, v * v;
  return row;
}

// The plane h = a + b u + c v of the normal equations (ata, atb), regularised like the quadric's,
// as quadric coefficients (no curvature terms).
inline Eigen::Matrix<double, 6, 1> plane_coefficients(Eigen::Matrix3d ata, const Eigen::Vector3d& atb)
{
  ata.diagonal().array() += 1e-14 * (ata.trace() + 1.);
  Eigen::Matrix<double, 6, 1> coef = Eigen::Matrix<double, 6, 1>::Zero();
  coef.head<3>() = ata.ldlt().solve(atb);
  return coef;
}

// [(A^T W A)^-1]_00 of the plane's normal equations `ata`, regularised as plane_coefficients() does.
inline double plane_intercept_variance(Eigen::Matrix3d ata)
{
  ata.diagonal().array() += 1e-14 * (ata.trace() + 1.);
  return ata.ldlt().solve(Eigen::Vector3d::UnitX())(0);
}

} // namespace height_fit_detail

inline Height_fit fit_height(const std::vector<Eigen::Vector3d>& points, const Index* begin, const Index* end,
                             Index centre, const Oriented_frame& f, double scale,
                             const Sheet_weights& sheet = Sheet_weights())
{
  using height_fit_detail::plane_coefficients;
  using height_fit_detail::quadric_row;
  Height_fit fit;
  const Eigen::Vector3d& p = points[centre];
  fit.centre_height = (p - f.mean).dot(f.normal);
  const std::size_t n = std::size_t(end - begin);
  const double inv = scale > 0. ? 1. / scale : 1.;
  const Eigen::Vector3d tangent2 = f.tangent2();
  // Patch coordinates (u, v, h) once.
  static thread_local std::vector<Eigen::Vector3d> uvh;
  uvh.resize(n);
  double hh = 0.;
  for(std::size_t k = 0; k < n; ++k)
  {
    const Eigen::Vector3d d = points[begin[k]] - p;
    const double u = d.dot(f.tangent1) * inv, v = d.dot(tangent2) * inv;
    const double h = (points[begin[k]] - f.mean).dot(f.normal);
    uvh[k] = Eigen::Vector3d(u, v, h);
    fit.radius = (std::max)(fit.radius, std::sqrt(u * u + v * v) * scale);
    hh += h * h;
  }
  if(n < 7)
  {
    fit.rms_residual = n > 3 ? std::sqrt(hh / double(n - 3)) : 0.;
    return fit;
  }
  Eigen::Matrix<double, 6, 1> coef = Eigen::Matrix<double, 6, 1>::Zero();
  const bool robust = sheet.sigma > 0.;
  const double tau = sheet.tau_in_sigmas * sheet.sigma;
  const std::size_t core = (std::min)(n, std::size_t((std::max)(sheet.core, 4u)));
  if(robust)
  {
    // The core's plane h = a + b u + c v: where the reweighting starts.
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atb = Eigen::Vector3d::Zero();
    for(std::size_t k = 0; k < core; ++k)
    {
      const Eigen::Vector3d row(1., uvh[k].x(), uvh[k].y());
      ata.noalias() += row * row.transpose();
      atb += uvh[k].z() * row;
    }
    coef = plane_coefficients(ata, atb);
  }
  const double inv_tau2 = robust ? 1. / (2. * tau * tau) : 0.;
  const unsigned int rounds = robust ? (std::max)(sheet.rounds, 1u) : 1u;
  double ssr = 0., sw = 0.;
  // The centre's place in the patch, for its leverage (its weight in the last round).
  const std::size_t centre_k = std::size_t(std::find(begin, end, centre) - begin);
  double centre_weight = 0.;
  for(unsigned int round = 0; round < rounds; ++round)
  {
    Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
    double sum_w = 0., sum_w2 = 0.;
    for(std::size_t k = 0; k < n; ++k)
    {
      const Eigen::Matrix<double, 6, 1> row = quadric_row(uvh[k].x(), uvh[k].y());
      double w = 1.;
      if(robust)
      {
        const double r = uvh[k].z() - coef.dot(row);
        w = std::exp(-r * r * inv_tau2);
      }
      ata.noalias() += w * row * row.transpose();
      atb += (w * uvh[k].z()) * row;
      sum_w += w;
      sum_w2 += w * w;
      if(k == centre_k)
        centre_weight = w;
    }
    // The reweighting can leave too few points with weight to determine a quadric (most of the
    // patch far from the current fit): six unknowns fitted to about six points interpolate them and
    // put an arbitrary height at the centre (a point was thrown ten radii away). Below
    // `min_effective_points` (Kish's count (sum w)^2 / sum w^2) the round fits a plane instead,
    // whose normal equations are the leading 3 x 3 block of the quadric's.
    if(robust && sum_w * sum_w < sheet.min_effective_points * sum_w2)
    {
      coef = plane_coefficients(ata.topLeftCorner<3, 3>(), atb.head<3>());
      if(round + 1 == rounds)
        fit.leverage = float(centre_weight * height_fit_detail::plane_intercept_variance(ata.topLeftCorner<3, 3>()));
      continue;
    }
    ata.diagonal().array() += 1e-14 * (ata.trace() + 1.);
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6> > ldlt(ata);
    coef = ldlt.solve(atb);
    if(round + 1 == rounds)
      fit.leverage = float(centre_weight * ldlt.solve(Eigen::Matrix<double, 6, 1>::Unit(0))(0));
  }
  // Residuals summed explicitly: h.h - coef.(A^T h) would cancel catastrophically on exact data.
  for(std::size_t k = 0; k < n; ++k)
  {
    const Eigen::Matrix<double, 6, 1> row = quadric_row(uvh[k].x(), uvh[k].y());
    const double r = uvh[k].z() - coef.dot(row);
    const double w = robust ? std::exp(-r * r * inv_tau2) : 1.;
    ssr += w * r * r;
    sw += w;
  }
  // Gaussian weights of width tau shrink the weighted variance of Gaussian noise sigma by
  // tau^2 / (sigma^2 + tau^2); tau is a fixed multiple of sigma, so the factor is known.
  const double correction = robust ? std::sqrt(1. + 1. / (sheet.tau_in_sigmas * sheet.tau_in_sigmas)) : 1.;
  fit.rms_residual = sw > 6. ? correction * std::sqrt(ssr / (sw - 6.)) : std::sqrt(ssr / double(n - 6));
  for(int c = 0; c < 6; ++c)
    fit.coefficients[c] = coef[c];
  fit.inverse_scale = inv;
  return fit;
}

// Height of the fitted quadric of `fit` (a patch of centre `centre`, frame `f`, whose
// `f.tangent2()` is `tangent2`: asked for many points, it is computed once) under point q: the
// residual of q against the centre's sheet is the height of q over f's plane minus this.
inline double fitted_height_at(const Height_fit& fit, const Eigen::Vector3d& centre, const Oriented_frame& f,
                               const Eigen::Vector3d& tangent2, const Eigen::Vector3d& q)
{
  const Eigen::Vector3d d = q - centre;
  const double u = d.dot(f.tangent1) * fit.inverse_scale, v = d.dot(tangent2) * fit.inverse_scale;
  double s = 0.;
  const double row[6] = {1., u, v, u * u, u * v, v * v};
  for(int c = 0; c < 6; ++c)
    s += fit.coefficients[c] * row[c];
  return s;
}

// Median of the patch radii: the ring scale r0 shared by all descriptors.
inline double median_radius(const std::vector<Height_fit>& fits)
{
  return streaming_median(fits.size(), [&](std::size_t i) { return fits[i].radius; });
}

// The height fit of every patch (`fit_height()`), written into `fits` (sized to the points), one
// unit of progress per point; false if `advance` stopped it. Rows are read up to `row_limit`
// points (the patch's nearest points when its rows are sorted by distance).
template <typename ConcurrencyTag, typename PatchRows, typename Advance>
bool compute_height_fits(const std::vector<Eigen::Vector3d>& points, const PatchRows& patches,
                         const std::vector<Oriented_frame>& frames, const Sheet_weights& sheet,
                         Advance& advance, std::vector<Height_fit>& fits,
                         std::size_t row_limit = std::size_t(-1))
{
  const std::size_t n = points.size();
  fits.resize(n);
  // Row i up to `row_limit` points (only those decoded).
  auto leading = [&](std::size_t i, std::vector<Index>& buffer) { return patches.leading(i, row_limit, buffer); };
  // The conditioning scale first (the median patch radius): it only changes rounding. Counted
  // with the fits, as one unit of progress per point.
  No_progress always;
  for_each_point<ConcurrencyTag>(n, patches.visit_order, always, [&](Index i)
  {
    static thread_local std::vector<Index> buffer;
    double r = 0.;
    for(Index j : leading(i, buffer))
      r = (std::max)(r, (points[j] - points[i]).norm());
    fits[i].radius = r;
  });
  const double scale = median_radius(fits);
  return for_each_point<ConcurrencyTag>(n, patches.visit_order, advance, [&](Index i)
  {
    static thread_local std::vector<Index> buffer;
    const Patch_row row = leading(i, buffer);
    fits[i] = fit_height(points, row.begin(), row.end(), i, frames[i], scale, sheet);
  });
}

template <typename ConcurrencyTag, typename PatchRows>
std::vector<Height_fit> compute_height_fits(const std::vector<Eigen::Vector3d>& points, const PatchRows& patches,
                                            const std::vector<Oriented_frame>& frames,
                                            const Sheet_weights& sheet = Sheet_weights())
{
  std::vector<Height_fit> fits;
  No_progress always;
  compute_height_fits<ConcurrencyTag>(points, patches, frames, sheet, always, fits);
  return fits;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_HEIGHT_FITS_H
