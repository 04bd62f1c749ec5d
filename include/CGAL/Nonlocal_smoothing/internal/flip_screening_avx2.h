// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_FLIP_SCREENING_AVX2_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_FLIP_SCREENING_AVX2_H

#include <CGAL/Nonlocal_smoothing/internal/canonical_alignment.h>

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

// The screening sigma of a pair, lane f = flip f, and the largest valid |a.b|. Lane f adds the term
// of candidate octant q XOR f for each query octant q, in increasing q: per lane the same
// operations in the same order as the SSE and portable forms (no fused multiply-add), hence the
// same sigma to the last bit, and the bound of screening_bound() holds unchanged.
__attribute__((target("avx2"))) inline __m256 screening_sigma_avx2(const Canonical_patch& query,
                                                                    const Canonical_patch& candidate,
                                                                    float& widest_dot)
{
  const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256 valid = _mm256_castsi256_ps(
    _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(int(candidate.valid_octants)), lane_bit), lane_bit));
  const __m256 b0 = _mm256_load_ps(candidate.axes_f[0]);
  const __m256 b1 = _mm256_load_ps(candidate.axes_f[1]);
  const __m256 b2 = _mm256_load_ps(candidate.axes_f[2]);
  const __m256 sign = _mm256_set1_ps(-0.f), two = _mm256_set1_ps(2.f), zero = _mm256_setzero_ps();
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  __m256 sigma = zero, widest = zero;
  for(int q = 0; q < 8; ++q)
  {
    if(!((query.valid_octants >> q) & 1))
      continue;
    const __m256 a0 = _mm256_broadcast_ss(&query.axes_f[0][q]);
    const __m256 a1 = _mm256_broadcast_ss(&query.axes_f[1][q]);
    const __m256 a2 = _mm256_broadcast_ss(&query.axes_f[2][q]);
    const __m256 dot = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a0, b0), _mm256_mul_ps(a1, b1)), _mm256_mul_ps(a2, b2));
    const __m256 abs_dot = _mm256_andnot_ps(sign, dot);
    // max returns its second operand when one is NaN: a NaN x stays NaN, as in the SSE form.
    const __m256 x = _mm256_max_ps(zero, _mm256_sub_ps(two, _mm256_mul_ps(two, abs_dot)));
    widest = _mm256_max_ps(widest, _mm256_and_ps(valid, abs_dot));
    const __m256 term = _mm256_and_ps(valid, _mm256_sqrt_ps(x));
    const __m256i partner = _mm256_xor_si256(lanes, _mm256_set1_epi32(q)); // lane f reads lane q ^ f
    sigma = _mm256_add_ps(sigma, _mm256_permutevar8x32_ps(term, partner));
  }
  __m128 w = _mm_max_ps(_mm256_castps256_ps128(widest), _mm256_extractf128_ps(widest, 1));
  w = _mm_max_ps(w, _mm_shuffle_ps(w, w, _MM_SHUFFLE(1, 0, 3, 2)));
  w = _mm_max_ps(w, _mm_shuffle_ps(w, w, _MM_SHUFFLE(2, 3, 0, 1)));
  widest_dot = _mm_cvtss_f32(w);
  return sigma;
}

// screening_flip_offsets() in AVX2 (for the tests: the same sigma and the same return value).
__attribute__((target("avx2"))) inline float screening_flip_offsets_avx2(const Canonical_patch& query,
                                                                          const Canonical_patch& candidate,
                                                                          float sigma[8])
{
  float widest = 0.f;
  _mm256_storeu_ps(sigma, screening_sigma_avx2(query, candidate, widest));
  return 2.f - 2.f * widest;
}

// screened_flips() in AVX2: the same mask.
__attribute__((target("avx2"))) inline unsigned screened_flips_avx2(const Canonical_patch& query,
                                                                     const Canonical_patch& candidate,
                                                                     double tie_tolerance)
{
  float widest = 0.f;
  const __m256 sigma = screening_sigma_avx2(query, candidate, widest);
  const __m128 halves[2] = { _mm256_castps256_ps128(sigma), _mm256_extractf128_ps(sigma, 1) };
  return screened_flip_mask(halves, screening_bound(2.f - 2.f * widest), tie_tolerance);
}

// best_flip() with the AVX2 screening: the same flip.
__attribute__((target("avx2"))) inline int best_flip_avx2(const Canonical_patch& query,
                                                           const Canonical_patch& candidate,
                                                           double tie_tolerance = 1e-9)
{
  const int flip = single_screened_flip(screened_flips_avx2(query, candidate, tie_tolerance));
  return flip >= 0 ? flip : exact_best_flip(query, candidate, tie_tolerance);
}

#else

inline bool avx2_screening_available() { return false; }

#endif

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_FLIP_SCREENING_AVX2_H
