// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_HEIGHT_RING_DESCRIPTOR_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_HEIGHT_RING_DESCRIPTOR_H

#include <CGAL/Nonlocal_smoothing/internal/compact_patches.h>
#include <CGAL/Nonlocal_smoothing/internal/freed_memory.h>
#include <CGAL/Nonlocal_smoothing/internal/oriented_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/patches.h>
#include <CGAL/Nonlocal_smoothing/internal/point_loop.h>
#include <CGAL/Nonlocal_smoothing/internal/ring_count_histogram.h>
#include <CGAL/Nonlocal_smoothing/internal/streaming_median.h>

#include <CGAL/for_each.h>

#include <Eigen/Core>
#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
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

// Ring layout of the descriptor: ring r holds the neighbours with rho / r0 in [edge_r, edge_{r+1})
// (the last ring is unbounded), rho the tangential distance from the central point and r0 a
// cloud-wide radius (the median patch radius), so that all descriptors sample the same scale.
// Per ring: the mean height and the magnitudes of the first `harmonics` angular Fourier
// coefficients of the heights (2 |mean(h e^{i q phi})|), which do not depend on the rotation of the
// tangent axes about the normal. The central point is left out: its own noise must not decide
// which patches look like it.
struct Height_ring_layout
{
  static constexpr std::size_t rings = 4;
  static constexpr std::size_t harmonics = 2;
  static constexpr std::size_t dimension = rings * (1 + harmonics);
  std::array<double, rings> edges = {{0., 0.35, 0.6, 0.8}};
};

typedef std::array<double, Height_ring_layout::dimension> Height_ring_descriptor;

// The number of points in each ring of a descriptor: what the noise normalisation of
// `normal_noise_estimation.h` needs to know about each component (a harmonic's two coefficients
// share the ring's points, so half the count is behind each).
typedef std::array<std::uint32_t, Height_ring_layout::rings> Ring_counts;

// Descriptor of patch `centre`, and in `counts` the number of points of each ring.
inline Height_ring_descriptor height_ring_descriptor(const std::vector<Eigen::Vector3d>& points,
                                                     const Index* begin, const Index* end, Index centre,
                                                     const Oriented_frame& f, double r0,
                                                     const Height_ring_layout& layout,
                                                     Ring_counts& counts)
{
  constexpr std::size_t R = Height_ring_layout::rings, H = Height_ring_layout::harmonics;
  std::array<double, R> sum_h{}, cnt{};
  std::array<std::array<double, H>, R> re{}, im{};
  const Eigen::Vector3d& p = points[centre];
  const Eigen::Vector3d tangent2 = f.tangent2();
  for(const Index* it = begin; it != end; ++it)
  {
    if(*it == centre)
      continue;
    const Eigen::Vector3d d = points[*it] - p;
    const double u = d.dot(f.tangent1), v = d.dot(tangent2);
    const double h = (points[*it] - f.mean).dot(f.normal);
    const double tangential = std::sqrt(u * u + v * v);
    const double rho = tangential / r0;
    std::size_t r = 0;
    while(r + 1 < R && rho >= layout.edges[r + 1])
      ++r;
    sum_h[r] += h;
    cnt[r] += 1.;
    // e^{i q phi} as the q-th power of (u + i v) / |(u, v)|, without the angle: an atan2 and a
    // sincos per harmonic were 9% of the default call's time. A point over the centre (no
    // direction) counts as phi = 0.
    const double c1 = tangential > 0. ? u / tangential : 1., s1 = tangential > 0. ? v / tangential : 0.;
    double c = c1, s = s1;
    for(std::size_t q = 0; q < H; ++q)
    {
      re[r][q] += h * c;
      im[r][q] += h * s;
      const double next = c * c1 - s * s1;
      s = s * c1 + c * s1;
      c = next;
    }
  }
  Height_ring_descriptor d{};
  std::size_t k = 0;
  for(std::size_t r = 0; r < R; ++r)
  {
    const double c = (std::max)(cnt[r], 1.);
    counts[r] = std::uint32_t(cnt[r]);
    d[k++] = sum_h[r] / c;
    for(std::size_t q = 0; q < H; ++q)
    {
      d[k++] = 2. * std::sqrt(re[r][q] * re[r][q] + im[r][q] * im[r][q]) / c;
    }
  }
  return d;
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

// The descriptor of patch i and its ring counts, for the loops below.
template <typename PatchRows>
struct Height_ring_descriptor_task
{
  const std::vector<Eigen::Vector3d>& points;
  const PatchRows& patches;
  const std::vector<Oriented_frame>& frames;
  double r0;
  const Height_ring_layout& layout;
  Ring_count_histogram<Height_ring_layout::rings>& counts;

  Height_ring_descriptor operator()(Index i) const
  {
    static thread_local std::vector<Index> buffer;
    const Patch_row row = patches.row(i, buffer);
    Ring_counts c;
    const Height_ring_descriptor d =
      height_ring_descriptor(points, row.begin(), row.end(), i, frames[i], r0, layout, c);
    counts.add(c);
    return d;
  }
};

// The descriptor of every patch, and its ring counts added to `counts` (whose maximum count must
// be at least the patches' stride); one unit of progress per point; false if `advance` stopped it.
template <typename ConcurrencyTag, typename PatchRows, typename Advance>
bool compute_height_ring_descriptors(const std::vector<Eigen::Vector3d>& points, const PatchRows& patches,
                                     const std::vector<Oriented_frame>& frames, double r0, Advance& advance,
                                     std::vector<Height_ring_descriptor>& descriptors,
                                     Ring_count_histogram<Height_ring_layout::rings>& counts,
                                     const Height_ring_layout& layout = Height_ring_layout())
{
  descriptors.resize(points.size());
  const Height_ring_descriptor_task<PatchRows> task{points, patches, frames, r0, layout, counts};
  return for_each_point<ConcurrencyTag>(points.size(), patches.visit_order, advance,
                                        [&](Index i) { descriptors[i] = task(i); });
}

// The same, the descriptors being the last stage that reads the rows: each block of rows is freed
// once its descriptors are computed, and all rows at the end (see
// `for_each_point_releasing_rows()`), so that the descriptors and the rows never coexist in full.
// The descriptors are written by rank, in the visit order, into memory not written before, whose
// pages become resident block by block as the rows' pages are returned; they are put in index
// order once the rows are gone.
template <typename ConcurrencyTag, typename Advance>
bool compute_height_ring_descriptors_releasing_rows(const std::vector<Eigen::Vector3d>& points,
                                                    Compact_patches& patches,
                                                    const std::vector<Oriented_frame>& frames, double r0,
                                                    Advance& advance,
                                                    std::vector<Height_ring_descriptor>& descriptors,
                                                    Ring_count_histogram<Height_ring_layout::rings>& counts,
                                                    const Height_ring_layout& layout = Height_ring_layout())
{
  const std::size_t n = points.size();
  const std::vector<Index>& visit_order = patches.visit_order;
  CGAL_precondition(visit_order.size() == n);
  std::unique_ptr<Height_ring_descriptor[]> by_rank(new Height_ring_descriptor[n]); // not initialised
  const Height_ring_descriptor_task<Compact_patches> task{points, patches, frames, r0, layout, counts};
  if(!for_each_point_releasing_rows<ConcurrencyTag>(patches, advance,
                                                    [&](Index i) { by_rank[patches.rank[i]] = task(i); }))
    return false;
  descriptors.resize(n);
  for(std::size_t r = 0; r < n; ++r)
    descriptors[visit_order[r]] = by_rank[r];
  by_rank.reset();
  return_freed_memory();
  return true;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_HEIGHT_RING_DESCRIPTOR_H
