// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_CANONICAL_ALIGNMENT_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_CANONICAL_ALIGNMENT_H

#include <CGAL/Nonlocal_smoothing/internal/paper/gram_matrix.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>
#include <CGAL/for_each.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>

// SSE2 (any x86-64 compiler) for the float screening of best_flip; a portable form otherwise, or
// when CGAL_NONLOCAL_SMOOTHING_NO_SIMD is defined (the tests build both). An AVX2 form, chosen at
// run time, is in flip_screening_avx2.h.
#if !defined(CGAL_NONLOCAL_SMOOTHING_NO_SIMD) && \
    (defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2))
#define CGAL_NONLOCAL_SMOOTHING_SSE
#include <emmintrin.h>
#endif

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Flip f in 0..7 negates canonical axis k iff bit k of f is set (f = 0 is the identity). A product
// by +-1 (exact, so equal to a negation bit for bit) rather than a branch per axis: the update
// applies a different flip to every similar patch, which a branch would mispredict.
inline Eigen::Vector3d apply_flip(int f, const Eigen::Vector3d& v)
{
  static const double signs[8][3] = { { 1., 1., 1. }, { -1., 1., 1. }, { 1., -1., 1. }, { -1., -1., 1. },
                                      { 1., 1., -1. }, { -1., 1., -1. }, { 1., -1., -1. }, { -1., -1., -1. } };
  const double* s = signs[f];
  return Eigen::Vector3d(s[0] * v.x(), s[1] * v.y(), s[2] * v.z());
}

// Octant q of a canonical point: bit k set iff coordinate k is negative (0 counts as positive).
inline int octant_of(const Eigen::Vector3d& v)
{
  return (v.x() < 0. ? 1 : 0) | (v.y() < 0. ? 2 : 0) | (v.z() < 0. ? 4 : 0);
}

// Everything the paper's position update needs from one patch, precomputed once per iteration so
// that comparing two patches costs 64 dot products. The fields read for every similar pair come
// first (two cache lines: the float axes of the screening test, the mask, the centre); the double
// axes are read only when the screening cannot decide (see best_flip), the query-only fields last.
struct alignas(64) Canonical_patch
{
  // `axes` rounded to float, for the screening test of best_flip.
  float axes_f[3][8] = {};
  // Bit q: octant q holds at least 3 points; octants with fewer contribute 0 to sigma.
  unsigned char valid_octants = 0;
  // The central point in canonical coordinates.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  // Largest-eigenvalue eigenvector e_q of each octant sub-patch (centred on its own mean),
  // premultiplied by the octant's sign pattern S_q, stored by coordinate (axes[d][q]) so that the
  // 64 terms of a pair are computed in vector registers. With this sign folding, the term of
  // Eq. (match_patch_by_eight) for query octant q against a candidate flipped by f is a plain dot
  // product of stored axes (see flip_offsets).
  double axes[3][8] = {};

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
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(gram_matrix(centred));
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
  const Eigen::Matrix<double, 3, Eigen::Dynamic> canonical = cp.frame.lazyProduct(centred);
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
    {
      cp.axes[d][q] = axis(d);
      cp.axes_f[d][q] = float(axis(d));
    }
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

// The flip minimising the (double) sigma of flip_offsets; ties (within `tie_tolerance`) go to the
// lowest index, identity first. This is the reference the screened best_flip() must agree with.
inline int exact_best_flip(const Canonical_patch& query, const Canonical_patch& candidate,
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

// Portable form of screening_flip_offsets (and its definition where SSE is not available).
inline float screening_flip_offsets_scalar(const Canonical_patch& query, const Canonical_patch& candidate,
                                           float sigma[8])
{
  float row[8][8];
  float widest = 0.f; // largest valid |a.b|
  for(int q = 0; q < 8; ++q)
  {
    const float a0 = query.axes_f[0][q], a1 = query.axes_f[1][q], a2 = query.axes_f[2][q];
    const bool valid_q = (query.valid_octants >> q) & 1;
    for(int r = 0; r < 8; ++r)
    {
      const float dot = a0 * candidate.axes_f[0][r] + a1 * candidate.axes_f[1][r] + a2 * candidate.axes_f[2][r];
      const float abs_dot = std::abs(dot);
      float x = 2.f - 2.f * abs_dot;
      x = x < 0.f ? 0.f : x; // a NaN stays NaN, as in the SSE form
      const bool valid = valid_q && ((candidate.valid_octants >> r) & 1);
      widest = valid && abs_dot > widest ? abs_dot : widest;
      row[q][r] = valid ? std::sqrt(x) : 0.f;
    }
  }
  for(int f = 0; f < 8; ++f)
  {
    float s = 0.f;
    for(int q = 0; q < 8; ++q)
      s += row[q][q ^ f];
    sigma[f] = s;
  }
  return 2.f - 2.f * widest;
}

// A bound E on |s_f - sigma_f| for the screening sigma s_f, from the smallest valid 2 - 2|a.b| of
// the pair (see screening_flip_offsets for the derivation), or -1 when there is no useful one.
// Two tiers of constants rather than a per-pair square root: m >= 1e-2 (axes more than ~6 degrees
// from parallel, nearly every pair) and m >= 1e-4. With delta = 16u, m - delta >= m / 2, so each
// term is off by at most delta / sqrt(m / 2) + 1.5u: 15 delta + 1.5u = 241.5u, resp.
// 142 delta + 1.5u = 2273.5u; 8 terms and the sum's 8u (8 sqrt(2) + 8 term errors) give
// E <= 2023u, resp. 18279u, rounded up to 2100u and 18400u.
inline float screening_bound(float closest)
{
  constexpr float u = 1.f / float(1 << 24);
  if(closest >= 1e-2f)
    return 2100.f * u;
  if(closest >= 1e-4f)
    return 18400.f * u;
  return -1.f;
}

#ifdef CGAL_NONLOCAL_SMOOTHING_SSE
// valid_octants as all-ones / all-zero float lanes, octants 0-3 and 4-7 (computed, not looked up:
// a table adds a load and a guard test to every pair).
inline void octant_lane_masks(unsigned char mask, __m128 lanes[2])
{
  const __m128i bits = _mm_set1_epi32(int(mask));
  const __m128i low = _mm_setr_epi32(1, 2, 4, 8), high = _mm_setr_epi32(16, 32, 64, 128);
  lanes[0] = _mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(bits, low), low));
  lanes[1] = _mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(bits, high), high));
}

#endif

// The query side of the screening, prepared once for all the candidates of a query: with SSE its
// axes broadcast to packets, which each pair then reads from memory instead of shuffling them again.
struct Screening_query
{
  explicit Screening_query(const Canonical_patch& p) : patch(&p)
  {
#ifdef CGAL_NONLOCAL_SMOOTHING_SSE
    for(int q = 0; q < 8; ++q)
      for(int d = 0; d < 3; ++d)
        a[q][d] = _mm_set1_ps(p.axes_f[d][q]);
#endif
  }
  const Canonical_patch* patch;
#ifdef CGAL_NONLOCAL_SMOOTHING_SSE
  __m128 a[8][3];
#endif
};

#ifdef CGAL_NONLOCAL_SMOOTHING_SSE
// Lane j of the result is lane j XOR k of v.
template <int k>
inline __m128 xor_lanes(__m128 v)
{
  if(k == 0)
    return v;
  return _mm_shuffle_ps(v, v, k == 1 ? _MM_SHUFFLE(2, 3, 0, 1) : k == 2 ? _MM_SHUFFLE(1, 0, 3, 2) : _MM_SHUFFLE(0, 1, 2, 3));
}

// Query octant q against the 8 candidate octants (two packets of 4), added to sigma_f, f = q XOR r:
// lane f of the low packet takes candidate octant (q & 4) | ((q ^ f) & 3), hence the half swap for
// bit 2 of q and the lane shuffle for bits 0 and 1. Same operations, in the same order, as the
// scalar form.
template <int q>
EIGEN_ALWAYS_INLINE void screen_octant(const Screening_query& query, const __m128 b[3][2], const __m128 valid[2],
                                       __m128 sigma[2], __m128& widest)
{
  if(!((query.patch->valid_octants >> q) & 1))
    return;
  const __m128 sign = _mm_set1_ps(-0.f), two = _mm_set1_ps(2.f);
  const __m128 a0 = query.a[q][0], a1 = query.a[q][1], a2 = query.a[q][2];
  __m128 term[2];
  for(int h = 0; h < 2; ++h)
  {
    const __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, b[0][h]), _mm_mul_ps(a1, b[1][h])), _mm_mul_ps(a2, b[2][h]));
    const __m128 abs_dot = _mm_andnot_ps(sign, dot);
    // max returns its second operand when one is NaN: a NaN x stays NaN (see screened_flips).
    const __m128 x = _mm_max_ps(_mm_setzero_ps(), _mm_sub_ps(two, _mm_mul_ps(two, abs_dot)));
    widest = _mm_max_ps(widest, _mm_and_ps(valid[h], abs_dot));
    term[h] = _mm_and_ps(valid[h], _mm_sqrt_ps(x));
  }
  sigma[0] = _mm_add_ps(sigma[0], xor_lanes<(q & 3)>(term[(q >> 2) & 1]));
  sigma[1] = _mm_add_ps(sigma[1], xor_lanes<(q & 3)>(term[1 - ((q >> 2) & 1)]));
}

// The screening sigma of a pair in two packets (flips 0-3, 4-7); returns the smallest valid x.
// Rounding is monotone, so the smallest x is 2 - 2 (the largest valid |a.b|), which costs fewer
// operations per octant than a masked minimum of x.
EIGEN_ALWAYS_INLINE float screen_pair(const Screening_query& query, const Canonical_patch& candidate,
                                      __m128 acc[2])
{
  __m128 valid[2];
  octant_lane_masks(candidate.valid_octants, valid);
  __m128 b[3][2];
  for(int d = 0; d < 3; ++d)
  {
    b[d][0] = _mm_load_ps(candidate.axes_f[d]);
    b[d][1] = _mm_load_ps(candidate.axes_f[d] + 4);
  }
  acc[0] = acc[1] = _mm_setzero_ps();
  __m128 closest = _mm_setzero_ps(); // the largest valid |a.b| until the end
  screen_octant<0>(query, b, valid, acc, closest);
  screen_octant<1>(query, b, valid, acc, closest);
  screen_octant<2>(query, b, valid, acc, closest);
  screen_octant<3>(query, b, valid, acc, closest);
  screen_octant<4>(query, b, valid, acc, closest);
  screen_octant<5>(query, b, valid, acc, closest);
  screen_octant<6>(query, b, valid, acc, closest);
  screen_octant<7>(query, b, valid, acc, closest);
  closest = _mm_max_ps(closest, _mm_shuffle_ps(closest, closest, _MM_SHUFFLE(1, 0, 3, 2)));
  closest = _mm_max_ps(closest, _mm_shuffle_ps(closest, closest, _MM_SHUFFLE(2, 3, 0, 1)));
  return 2.f - 2.f * _mm_cvtss_f32(closest);
}
#endif

// Float approximations s_f of the sigma_f of flip_offsets; returns the smallest 2 - 2|a.b| among the
// valid pairs of axes (2 if none), from which screening_bound() gives E with |s_f - sigma_f| <= E
// for every f (sigma_f as flip_offsets computes it in double).
//
// The bound, with u = 2^-24 the float unit roundoff and unit axes: rounding the axes to float and
// the 3-term dot product cost at most 5.01u on a.b, so x = 2 - 2|a.b| is off by at most
// 10.02u + 2u (the subtraction) < 16u = delta. If every valid x is >= m > 2 delta,
// |sqrt(x~) - sqrt(x)| <= delta / sqrt(m - delta), plus u sqrt(2) for the rounding of the square root.
// The sum of 8 terms (each <= sqrt(2) + their error) adds at most 7u times its value. The double
// sigma is itself within 1e-14 of the exact value, covered by rounding the constants up. Nearly parallel axes
// (m < 1e-4), where sqrt(2 - 2|a.b|) is too sensitive to its argument, get no bound.
inline float screening_flip_offsets(const Canonical_patch& query, const Canonical_patch& candidate,
                                    float sigma[8])
{
#ifdef CGAL_NONLOCAL_SMOOTHING_SSE
  __m128 acc[2];
  const float closest = screen_pair(Screening_query(query), candidate, acc);
  _mm_storeu_ps(sigma, acc[0]);
  _mm_storeu_ps(sigma + 4, acc[1]);
  return closest;
#else
  return screening_flip_offsets_scalar(query, candidate, sigma);
#endif
}

// Bit f set iff the screening sigma s_f is within `margin` of the smallest s_f.
inline unsigned screening_near_flips(const float sigma[8], float margin)
{
  float smallest = sigma[0];
  for(int f = 1; f < 8; ++f)
    smallest = (std::min)(smallest, sigma[f]);
  const float limit = smallest + margin;
  unsigned near = 0;
  for(int f = 0; f < 8; ++f)
    near |= (sigma[f] <= limit ? 1u : 0u) << f;
  return near;
}

#ifdef CGAL_NONLOCAL_SMOOTHING_SSE
// screened_flips() from the screening sigmas (flips 0-3 in sigma[0], 4-7 in sigma[1]) and the
// screening bound; shared by the SSE and AVX2 screenings, so that both give the same mask.
inline unsigned screened_flip_mask(const __m128 sigma[2], float bound, double tie_tolerance)
{
  // A NaN sigma (impossible with finite axes) would drop out of the comparisons unnoticed.
  if(bound < 0.f || _mm_movemask_ps(_mm_cmpunord_ps(sigma[0], sigma[1])) != 0)
    return 0xffu;
  __m128 smallest = _mm_min_ps(sigma[0], sigma[1]);
  smallest = _mm_min_ps(smallest, _mm_shuffle_ps(smallest, smallest, _MM_SHUFFLE(1, 0, 3, 2)));
  smallest = _mm_min_ps(smallest, _mm_shuffle_ps(smallest, smallest, _MM_SHUFFLE(2, 3, 0, 1)));
  const __m128 limit = _mm_add_ps(smallest, _mm_set1_ps(2.f * bound + float(tie_tolerance) + 1e-6f));
  return unsigned(_mm_movemask_ps(_mm_cmple_ps(sigma[0], limit))) |
         (unsigned(_mm_movemask_ps(_mm_cmple_ps(sigma[1], limit))) << 4);
}
#endif

// Bit f set iff flip f may be the best flip of the pair according to the screening: the flips whose
// screening sigma is within 2E + tie_tolerance of the smallest (1e-6 more covers the float rounding
// of that limit, sigma <= 8 sqrt(2), and of the tolerance); all 8 without a bound.
inline unsigned screened_flips(const Screening_query& query, const Canonical_patch& candidate, double tie_tolerance)
{
#ifdef CGAL_NONLOCAL_SMOOTHING_SSE
  __m128 acc[2];
  const float bound = screening_bound(screen_pair(query, candidate, acc));
  return screened_flip_mask(acc, bound, tie_tolerance);
#else
  float sigma[8];
  const float bound = screening_bound(screening_flip_offsets_scalar(*query.patch, candidate, sigma));
  bool finite = true;
  for(int f = 0; f < 8; ++f)
    finite = finite && !std::isnan(sigma[f]);
  if(bound < 0.f || !finite)
    return 0xffu;
  return screening_near_flips(sigma, 2.f * bound + float(tie_tolerance) + 1e-6f);
#endif
}

// The flip of a screened mask when it holds exactly one flip; -1 when the double test must decide.
inline int single_screened_flip(unsigned near)
{
  if(near == 0 || (near & (near - 1)) != 0)
    return -1;
  return ((near & 0xf0u) ? 4 : 0) | ((near & 0xccu) ? 2 : 0) | ((near & 0xaau) ? 1 : 0);
}

// The flip minimising sigma; ties (within `tie_tolerance`) go to the lowest index, identity first.
// Equal to exact_best_flip(): the float screening decides only when its best flip g beats every
// other by more than twice its error bound E plus the tolerance (then sigma_f >= s_f - E >
// s_g + E + tol >= sigma_g + tol for every f != g: g is the double test's answer); otherwise (near
// ties, nearly parallel axes) the double test decides. On the speed protocol the screening decides
// nearly every pair, at a fraction of the cost of the double test.
inline int best_flip(const Screening_query& query, const Canonical_patch& candidate,
                     double tie_tolerance = 1e-9)
{
  const int flip = single_screened_flip(screened_flips(query, candidate, tie_tolerance));
  return flip >= 0 ? flip : exact_best_flip(*query.patch, candidate, tie_tolerance);
}

inline int best_flip(const Canonical_patch& query, const Canonical_patch& candidate,
                     double tie_tolerance = 1e-9)
{
  return best_flip(Screening_query(query), candidate, tie_tolerance);
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_CANONICAL_ALIGNMENT_H
