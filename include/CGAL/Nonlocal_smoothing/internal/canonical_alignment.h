// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_CANONICAL_ALIGNMENT_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_CANONICAL_ALIGNMENT_H

#include <CGAL/Nonlocal_smoothing/internal/patches.h>
#include <CGAL/for_each.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Flip f in 0..7 negates canonical axis k iff bit k of f is set (f = 0 is the identity).
inline Eigen::Vector3d apply_flip(int f, const Eigen::Vector3d& v)
{
  return Eigen::Vector3d((f & 1) ? -v.x() : v.x(), (f & 2) ? -v.y() : v.y(), (f & 4) ? -v.z() : v.z());
}

// Octant q of a canonical point: bit k set iff coordinate k is negative (0 counts as positive).
inline int octant_of(const Eigen::Vector3d& v)
{
  return (v.x() < 0. ? 1 : 0) | (v.y() < 0. ? 2 : 0) | (v.z() < 0. ? 4 : 0);
}

// Everything the paper's position update needs from one patch, precomputed once per iteration so
// that comparing two patches costs 64 dot products. The fields read for every similar pair come
// first (they span 4 cache lines); the query-only ones after.
struct alignas(64) Canonical_patch
{
  // Largest-eigenvalue eigenvector e_q of each octant sub-patch (centred on its own mean),
  // premultiplied by the octant's sign pattern S_q, stored by coordinate (axes[d][q]) so that the
  // 64 terms of a pair are computed in vector registers. With this sign folding, the term of
  // Eq. (match_patch_by_eight) for query octant q against a candidate flipped by f is a plain dot
  // product of stored axes (see flip_offsets).
  double axes[3][8] = {};
  // The central point in canonical coordinates.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  // Bit q: octant q holds at least 3 points; octants with fewer contribute 0 to sigma.
  unsigned char valid_octants = 0;

  // Rows: eigenvectors of the patch covariance M M^T, eigenvalue decreasing, signed as explained at
  // signed_eigenframe(). This is the paper's map F: canonical = frame * (p - mean).
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
};

// valid_octants as 0/1 weights, one row per mask value.
inline const double* octant_weights(unsigned char mask)
{
  struct Table
  {
    double w[256][8];
    Table()
    {
      for(int m = 0; m < 256; ++m)
        for(int q = 0; q < 8; ++q)
          w[m][q] = ((m >> q) & 1) ? 1. : 0.;
    }
  };
  static const Table table;
  return table.w[mask];
}

// Rows: the eigenvectors of the covariance of `centred` (one point per column), eigenvalue
// decreasing. The paper leaves their signs free; the octant test is indifferent to them except in
// ties (e.g. when the octants valid in two patches never face each other, all 8 flips score 0),
// where the first flip wins. Signing each axis by the patch's own third moment along it (positive
// skew) makes those choices intrinsic to the patch, hence rotation-equivariant; an axis without a
// clear skew falls back to "largest component positive", which is at least deterministic.
inline Eigen::Matrix3d signed_eigenframe(const Eigen::Matrix<double, 3, Eigen::Dynamic>& centred)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(centred * centred.transpose());
  Eigen::Matrix3d frame;
  for(int r = 0; r < 3; ++r)
  {
    Eigen::Vector3d v = es.eigenvectors().col(2 - r);
    const Eigen::Array<double, 1, Eigen::Dynamic> t = v.transpose() * centred;
    const double skew = t.cube().sum();
    const double scale = t.abs().cube().sum();
    bool negate;
    if(std::abs(skew) > 1e-6 * scale)
      negate = skew < 0.;
    else
    {
      Eigen::Index k;
      v.cwiseAbs().maxCoeff(&k);
      negate = v(k) < 0.;
    }
    frame.row(r) = (negate ? -v : v).transpose();
  }
  return frame;
}

inline Canonical_patch make_canonical_patch(const Eigen::Vector3d& mean,
                                            const Eigen::Matrix<double, 3, Eigen::Dynamic>& centred)
{
  Canonical_patch cp;
  cp.mean = mean;
  cp.frame = signed_eigenframe(centred);
  const Eigen::Matrix<double, 3, Eigen::Dynamic> canonical = cp.frame * centred;
  cp.centre = canonical.col(0);

  int count[8] = {};
  Eigen::Vector3d sum[8];
  for(int q = 0; q < 8; ++q)
    sum[q].setZero();
  std::vector<int> octant(canonical.cols());
  for(Eigen::Index c = 0; c < canonical.cols(); ++c)
  {
    const int q = octant_of(canonical.col(c));
    octant[c] = q;
    ++count[q];
    sum[q] += canonical.col(c);
  }
  Eigen::Matrix3d covariance[8];
  for(int q = 0; q < 8; ++q)
    covariance[q].setZero();
  for(Eigen::Index c = 0; c < canonical.cols(); ++c)
  {
    const int q = octant[c];
    const Eigen::Vector3d d = canonical.col(c) - sum[q] / double(count[q]);
    covariance[q] += d * d.transpose();
  }
  for(int q = 0; q < 8; ++q)
  {
    if(count[q] < 3)
      continue;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(covariance[q]);
    const Eigen::Vector3d axis = apply_flip(q, es.eigenvectors().col(2));
    for(int d = 0; d < 3; ++d)
      cp.axes[d][q] = axis(d);
    cp.valid_octants |= (unsigned char)(1u << q);
  }
  return cp;
}

// The canonical patch of point order[p] is stored at p (`order` lists the points in the layout
// the caller reads them in, e.g. Similar_patch_search::order()).
template <typename ConcurrencyTag, typename OnDone>
std::vector<Canonical_patch> compute_canonical_patches(const std::vector<Eigen::Vector3d>& points,
                                                       const Patches& patches,
                                                       const std::vector<Index>& order,
                                                       const OnDone& on_done)
{
  std::vector<Canonical_patch> result(order.size());
  std::vector<Index> positions(order.size());
  for(std::size_t p = 0; p < positions.size(); ++p)
    positions[p] = Index(p);
  CGAL::for_each<ConcurrencyTag>(positions, [&](Index p) -> bool
  {
    if(!on_done())
      return false;
    Eigen::Matrix<double, 3, Eigen::Dynamic> centred;
    const Eigen::Vector3d mean = centred_patch(points, patches, order[p], centred);
    result[p] = make_canonical_patch(mean, centred);
    return true;
  });
  return result;
}

// min(|a - b|, |a + b|) for unit vectors a, b: sqrt(2 - 2|a.b|). Near (anti)parallel axes that form
// loses digits; there the cancellation-free |a x b| sqrt(2 / (1 + |a.b|)) is used.
inline double precise_axis_distance(const double a[3], const double b[3])
{
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double cx = a[1] * b[2] - a[2] * b[1];
  const double cy = a[2] * b[0] - a[0] * b[2];
  const double cz = a[0] * b[1] - a[1] * b[0];
  return std::sqrt(cx * cx + cy * cy + cz * cz) * std::sqrt(2. / (1. + std::abs(dot)));
}

// The paper's offsets sigma_f (Eq. match_patch_by_eight) of the candidate patch flipped by f against
// the query, f = 0..7. Flipping the candidate by S_f moves its octant r to r XOR f and its octant
// axis e_r to S_f e_r, so the term for query octant q pairs e_q with S_f e_{q^f}; as
// S_f = S_q S_{q^f}, e_q . S_f e_{q^f} = (S_q e_q) . (S_{q^f} e_{q^f}): a product of stored axes.
// All 64 (q, r) terms are computed at once (branch-free, vectorisable), then summed per flip.
inline void flip_offsets(const Canonical_patch& query, const Canonical_patch& candidate, double sigma[8])
{
  constexpr double near_parallel = 1e-5;
  typedef Eigen::Array<double, 8, 1> Row;
  const Eigen::Map<const Row> bx(candidate.axes[0]), by(candidate.axes[1]), bz(candidate.axes[2]);
  const Eigen::Map<const Row> vr(octant_weights(candidate.valid_octants));
  const double* vq = octant_weights(query.valid_octants);
  double term[8][8];
  double closest = 2.; // smallest 2 - 2|a.b| among valid pairs
  for(int q = 0; q < 8; ++q)
  {
    const Row x = (2. - 2. * (query.axes[0][q] * bx + query.axes[1][q] * by + query.axes[2][q] * bz).abs())
                  .max(0.);
    const Row w = vq[q] * vr;
    closest = (std::min)(closest, (x + 2. * (1. - w)).minCoeff());
    Eigen::Map<Row> out(term[q]);
    out = x.sqrt() * w;
  }
  const bool needs_fix = closest < near_parallel;
  if(needs_fix)
    for(int q = 0; q < 8; ++q)
      for(int r = 0; r < 8; ++r)
      {
        if(!((query.valid_octants >> q) & 1) || !((candidate.valid_octants >> r) & 1))
          continue;
        const double a[3] = { query.axes[0][q], query.axes[1][q], query.axes[2][q] };
        const double b[3] = { candidate.axes[0][r], candidate.axes[1][r], candidate.axes[2][r] };
        const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        if(2. - 2. * std::abs(dot) < near_parallel)
          term[q][r] = precise_axis_distance(a, b);
      }
  for(int f = 0; f < 8; ++f)
  {
    double s = 0.;
    for(int q = 0; q < 8; ++q)
      s += term[q][q ^ f];
    sigma[f] = s;
  }
}

// The flip minimising sigma; ties (within `tie_tolerance`) go to the lowest index, identity first.
inline int best_flip(const Canonical_patch& query, const Canonical_patch& candidate,
                     double tie_tolerance = 1e-9)
{
  double sigma[8];
  flip_offsets(query, candidate, sigma);
  double smallest = sigma[0];
  for(int f = 1; f < 8; ++f)
    smallest = (std::min)(smallest, sigma[f]);
  for(int f = 0; f < 8; ++f)
    if(sigma[f] <= smallest + tie_tolerance)
      return f;
  return 0;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_CANONICAL_ALIGNMENT_H
