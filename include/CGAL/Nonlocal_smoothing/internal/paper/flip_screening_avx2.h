// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_FLIP_SCREENING_AVX2_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_FLIP_SCREENING_AVX2_H

#include <CGAL/Nonlocal_smoothing/internal/paper/canonical_alignment.h>

#include <algorithm>

// The float screening of best_flip in 8-lane AVX2 registers: one register holds the 8 candidate
// octants, so a pair takes half the instructions of the SSE form, which was 40% of the paper
// variant's time. Compiled as functions with the GCC / Clang `target("avx2")` attribute, whatever
// the compiler flags, and used only when the processor has AVX2 (avx2_screening_available()), so
// that one binary runs everywhere. Defining CGAL_NONLOCAL_SMOOTHING_NO_SIMD or
// CGAL_NONLOCAL_SMOOTHING_NO_AVX2 leaves it out.
#if defined(CGAL_NONLOCAL_SMOOTHING_SSE) && !defined(CGAL_NONLOCAL_SMOOTHING_NO_AVX2) && \
    (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define CGAL_NONLOCAL_SMOOTHING_AVX2
#include <immintrin.h>
#endif

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

#ifdef CGAL_NONLOCAL_SMOOTHING_AVX2

// Whether the processor (and the operating system, which must save the AVX registers) has AVX2.
inline bool avx2_screening_available()
{
  static const bool available = []()
  {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return available;
}

// The screening sigmas of `query` against N candidates, lane f = flip f, and the largest valid |a.b|
// of each pair. Lane f adds the term of candidate octant q XOR f for each query octant q, in
// increasing q: per lane the same operations in the same order as the SSE and portable forms (no
// fused multiply-add), hence the same sigma to the last bit, and the bound of screening_bound()
// holds unchanged. With N = 2 each query octant is broadcast once for both candidates, and the two
// independent chains of additions keep the processor busy while one waits (the paper variant's
// update took a median 3.7% less time on the speed protocol, faster in 16 of 16 alternating runs).
template <int N>
__attribute__((target("avx2"))) inline void screening_sigmas_avx2(const Canonical_patch& query,
                                                                  const Canonical_patch* const candidates[N],
                                                                  __m256 sigma[N], float widest_dot[N])
{
  const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256 sign = _mm256_set1_ps(-0.f), two = _mm256_set1_ps(2.f), zero = _mm256_setzero_ps();
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  __m256 valid[N], b0[N], b1[N], b2[N], widest[N];
  for(int c = 0; c < N; ++c)
  {
    valid[c] = _mm256_castsi256_ps(_mm256_cmpeq_epi32(
      _mm256_and_si256(_mm256_set1_epi32(int(candidates[c]->valid_octants)), lane_bit), lane_bit));
    b0[c] = _mm256_load_ps(candidates[c]->axes_f[0]);
    b1[c] = _mm256_load_ps(candidates[c]->axes_f[1]);
    b2[c] = _mm256_load_ps(candidates[c]->axes_f[2]);
    sigma[c] = zero;
    widest[c] = zero;
  }
  for(int q = 0; q < 8; ++q)
  {
    if(!((query.valid_octants >> q) & 1))
      continue;
    const __m256 a0 = _mm256_broadcast_ss(&query.axes_f[0][q]);
    const __m256 a1 = _mm256_broadcast_ss(&query.axes_f[1][q]);
    const __m256 a2 = _mm256_broadcast_ss(&query.axes_f[2][q]);
    const __m256i partner = _mm256_xor_si256(lanes, _mm256_set1_epi32(q)); // lane f reads lane q ^ f
    for(int c = 0; c < N; ++c)
    {
      const __m256 dot = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a0, b0[c]), _mm256_mul_ps(a1, b1[c])),
                                       _mm256_mul_ps(a2, b2[c]));
      const __m256 abs_dot = _mm256_andnot_ps(sign, dot);
      // max returns its second operand when one is NaN: a NaN x stays NaN, as in the SSE form.
      const __m256 x = _mm256_max_ps(zero, _mm256_sub_ps(two, _mm256_mul_ps(two, abs_dot)));
      widest[c] = _mm256_max_ps(widest[c], _mm256_and_ps(valid[c], abs_dot));
      const __m256 term = _mm256_and_ps(valid[c], _mm256_sqrt_ps(x));
      sigma[c] = _mm256_add_ps(sigma[c], _mm256_permutevar8x32_ps(term, partner));
    }
  }
  for(int c = 0; c < N; ++c)
  {
    __m128 w = _mm_max_ps(_mm256_castps256_ps128(widest[c]), _mm256_extractf128_ps(widest[c], 1));
    w = _mm_max_ps(w, _mm_shuffle_ps(w, w, _MM_SHUFFLE(1, 0, 3, 2)));
    w = _mm_max_ps(w, _mm_shuffle_ps(w, w, _MM_SHUFFLE(2, 3, 0, 1)));
    widest_dot[c] = _mm_cvtss_f32(w);
  }
}

// screening_flip_offsets() in AVX2 for N candidates at once (for the tests: for each candidate the
// sigma and the return value of screening_flip_offsets()).
template <int N>
__attribute__((target("avx2"))) inline void screening_flip_offsets_avx2(const Canonical_patch& query,
                                                                         const Canonical_patch* const candidates[N],
                                                                         float sigma[N][8], float closest[N])
{
  __m256 s[N];
  float widest[N];
  screening_sigmas_avx2<N>(query, candidates, s, widest);
  for(int c = 0; c < N; ++c)
  {
    _mm256_storeu_ps(sigma[c], s[c]);
    closest[c] = 2.f - 2.f * widest[c];
  }
}

// The same for one candidate, with screening_flip_offsets()'s signature.
__attribute__((target("avx2"))) inline float screening_flip_offsets_avx2(const Canonical_patch& query,
                                                                          const Canonical_patch& candidate,
                                                                          float sigma[8])
{
  const Canonical_patch* const candidates[1] = { &candidate };
  float one[1][8], closest[1];
  screening_flip_offsets_avx2<1>(query, candidates, one, closest);
  std::copy(one[0], one[0] + 8, sigma);
  return closest[0];
}

// screened_flips() of a screening sigma and its largest valid |a.b|: the same mask.
__attribute__((target("avx2"))) inline unsigned screened_flips_of_sigma_avx2(__m256 sigma, float widest_dot,
                                                                              double tie_tolerance)
{
  const __m128 halves[2] = { _mm256_castps256_ps128(sigma), _mm256_extractf128_ps(sigma, 1) };
  return screened_flip_mask(halves, screening_bound(2.f - 2.f * widest_dot), tie_tolerance);
}

// screened_flips() in AVX2: the same mask.
__attribute__((target("avx2"))) inline unsigned screened_flips_avx2(const Canonical_patch& query,
                                                                     const Canonical_patch& candidate,
                                                                     double tie_tolerance)
{
  const Canonical_patch* const candidates[1] = { &candidate };
  __m256 sigma[1];
  float widest[1];
  screening_sigmas_avx2<1>(query, candidates, sigma, widest);
  return screened_flips_of_sigma_avx2(sigma[0], widest[0], tie_tolerance);
}

// best_flip() with the AVX2 screening of N candidates at once: the same flips.
template <int N>
__attribute__((target("avx2"))) inline void best_flips_avx2(const Canonical_patch& query,
                                                            const Canonical_patch* const candidates[N], int flips[N],
                                                            double tie_tolerance = 1e-9)
{
  __m256 sigma[N];
  float widest[N];
  screening_sigmas_avx2<N>(query, candidates, sigma, widest);
  for(int c = 0; c < N; ++c)
  {
    const int flip = single_screened_flip(screened_flips_of_sigma_avx2(sigma[c], widest[c], tie_tolerance));
    flips[c] = flip >= 0 ? flip : exact_best_flip(query, *candidates[c], tie_tolerance);
  }
}

// best_flip() with the AVX2 screening: the same flip.
__attribute__((target("avx2"))) inline int best_flip_avx2(const Canonical_patch& query,
                                                           const Canonical_patch& candidate,
                                                           double tie_tolerance = 1e-9)
{
  const Canonical_patch* const candidates[1] = { &candidate };
  int flip[1];
  best_flips_avx2<1>(query, candidates, flip, tie_tolerance);
  return flip[0];
}

#else

inline bool avx2_screening_available() { return false; }

#endif

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_PAPER_FLIP_SCREENING_AVX2_H
