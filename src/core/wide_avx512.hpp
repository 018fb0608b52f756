// The AVX-512 backend of the wide type: eight doubles in a register, masks in a mask
// register. The operations and their scalar meaning are listed in wide_scalar.hpp; each
// one here gives the scalar one's bits in every lane:
//   maxOf(a, b) = vmaxpd(b, a), which is (b > a ? b : a) = std::max(a, b) for every pair of
//   doubles, NaNs and signed zeros included; minOf(a, b) = vminpd(b, a) likewise;
//   keep(m, a) is a zero-masked move (+0.0 where m is false).
// Masked forms with every lane selected stand in for the unmasked intrinsics, which start
// from _mm512_undefined_pd() (GCC bug 105593, see simd_transpose.hpp).
// Besides, the gather of a pair's two body records (body_record_window.hpp) into lanes.
#pragma once

#if defined(__AVX512F__)
#include <immintrin.h>

#include <bit>
#include <cstddef>
#include <cstdint>

#include "core/body_record_window.hpp"
#include "core/simd_transpose.hpp"

namespace crater {

struct Mask8 {
  __mmask8 m;
};
inline Mask8 operator&(Mask8 a, Mask8 b) { return {static_cast<__mmask8>(a.m & b.m)}; }
inline Mask8 operator|(Mask8 a, Mask8 b) { return {static_cast<__mmask8>(a.m | b.m)}; }
inline Mask8 operator!(Mask8 a) { return {static_cast<__mmask8>(~a.m)}; }

struct Wide8 {
  __m512d v;
  Wide8() : v(_mm512_setzero_pd()) {}
  Wide8(__m512d x) : v(x) {}                    // NOLINT: a register is a wide number
  Wide8(double x) : v(_mm512_set1_pd(x)) {}     // NOLINT: a constant in every lane
};
inline Wide8 operator+(Wide8 a, Wide8 b) { return _mm512_add_pd(a.v, b.v); }
inline Wide8 operator-(Wide8 a, Wide8 b) { return _mm512_sub_pd(a.v, b.v); }
inline Wide8 operator*(Wide8 a, Wide8 b) { return _mm512_mul_pd(a.v, b.v); }
inline Wide8 operator/(Wide8 a, Wide8 b) { return _mm512_div_pd(a.v, b.v); }
inline Wide8 operator-(Wide8 a) { return negate(a.v); }
inline Wide8 sqrtOf(Wide8 a) { return _mm512_mask_sqrt_pd(a.v, 0xFF, a.v); }
inline Wide8 minOf(Wide8 a, Wide8 b) { return _mm512_mask_min_pd(b.v, 0xFF, b.v, a.v); }
inline Wide8 maxOf(Wide8 a, Wide8 b) { return _mm512_mask_max_pd(b.v, 0xFF, b.v, a.v); }
inline __m512d bitsAnd(__m512d a, __m512i m) {
  return _mm512_castsi512_pd(_mm512_and_si512(_mm512_castpd_si512(a), m));
}
inline Wide8 absOf(Wide8 a) { return bitsAnd(a.v, _mm512_set1_epi64(0x7FFFFFFFFFFFFFFFLL)); }
inline Wide8 copySign(Wide8 magnitude, Wide8 sign) {
  const __m512i s = _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ULL));
  return _mm512_castsi512_pd(
      _mm512_or_si512(_mm512_maskz_andnot_epi64(0xFF, s, _mm512_castpd_si512(magnitude.v)),
                      _mm512_and_si512(s, _mm512_castpd_si512(sign.v))));
}
inline Mask8 operator<(Wide8 a, Wide8 b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
inline Mask8 operator>(Wide8 a, Wide8 b) { return {_mm512_cmp_pd_mask(b.v, a.v, _CMP_LT_OQ)}; }
inline Mask8 operator==(Wide8 a, Wide8 b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_EQ_OQ)}; }
inline Wide8 select(Mask8 m, Wide8 a, Wide8 b) { return _mm512_mask_blend_pd(m.m, b.v, a.v); }
inline Wide8 keep(Mask8 m, Wide8 a) { return _mm512_maskz_mov_pd(m.m, a.v); }
inline bool anyLane(Mask8 m) { return m.m != 0; }
inline int countLanes(Mask8 m) { return std::popcount(static_cast<unsigned>(m.m)); }

/// Eight pairs at a time. The law skips the contact-edge terms in a group of eight where no
/// lane has an edge (most groups): kSkipsQuietLanes.
struct Avx512Backend {
  using V = Wide8;
  using M = Mask8;
  static constexpr std::size_t kLanes = 8;
  static constexpr bool kSkipsQuietLanes = true;
  static constexpr bool kRecordGather = true;

  static M mask(bool all) { return {static_cast<__mmask8>(all ? 0xFF : 0)}; }
  static V load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, V v) { _mm512_storeu_pd(p, v.v); }
  static V loadStates(const std::uint8_t* p) {
    const __m128i bytes = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
    return _mm512_maskz_cvtepi32_pd(0xFF, _mm256_cvtepu8_epi32(bytes));
  }
  static void storeStates(std::uint8_t* p, V v) {
    const __m256i words = _mm512_maskz_cvttpd_epi32(0xFF, v.v);
    const __m128i halves = _mm_packus_epi32(_mm256_castsi256_si128(words), _mm256_extracti128_si256(words, 1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(p), _mm_packus_epi16(halves, halves));
  }
  static V gather(const double* base, const std::uint32_t* index) {
    return _mm512_i32gather_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(index)), base, 8);
  }
  static void scatter(double* base, const std::uint32_t* index, V v) {
    _mm512_i32scatter_pd(base, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index)), v.v, 8);
  }

  /// The inputs of pairs pi[l], pj[l] (l < 8) from their bodies' records in the window:
  /// rows[f] lane l is record_b[f] - record_a[f] for the positions and the (negated)
  /// velocities, r_a for the radius, and the spin sum omega_a r_a + omega_b r_b; rb the radii
  /// of the bodies b. Two vector loads a pair and one 8x8 transpose. Each row is
  /// fma(a, T, b S) with S = 1 but in the radius lane (0) and T = -1 but in the radius and
  /// spin lanes (1): b 1 is b, fma(a, -1, b) is fl(b - a) (+0.0 for a = b, as the
  /// subtraction), fma(a, 1, b) is fl(a + b), and fma(a, 1, b 0) is a for a radius
  /// (positive and finite): one rounding each, the scalar gather's.
  static void gatherRecords(const BodyRecordWindow& window, const std::uint32_t* __restrict pi,
                            const std::uint32_t* __restrict pj, V (&rows)[kRecordDoubles], V& rb) {
    const double* __restrict rec = window.data();
    const std::uint32_t mask = window.mask();
    const __m512d keep_b = _mm512_setr_pd(1, 1, 1, 1, 1, 1, 0, 1);
    const __m512d take_a = _mm512_setr_pd(-1, -1, -1, -1, -1, -1, 1, 1);
    static_assert(kLaneRadius == 6 && kLaneSpin == 7, "the lanes of keep_b and take_a");
    __m512d r[8];
    for (std::size_t l = 0; l < 8; ++l) {
      const __m512d a = _mm512_load_pd(rec + kRecordDoubles * (pi[l] & mask));
      const __m512d b = _mm512_load_pd(rec + kRecordDoubles * (pj[l] & mask));
      r[l] = _mm512_fmadd_pd(a, take_a, _mm512_mul_pd(b, keep_b));
    }
    transpose8x8(r);
    for (std::size_t f = 0; f < 8; ++f) rows[f] = r[f];
    auto radius = [&](std::size_t l) { return rec[kRecordDoubles * (pj[l] & mask) + kLaneRadius]; };
    rb = _mm512_setr_pd(radius(0), radius(1), radius(2), radius(3), radius(4), radius(5), radius(6), radius(7));
  }
};

}  // namespace crater
#endif
