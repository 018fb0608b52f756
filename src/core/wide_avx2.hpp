// The AVX2 backend of the wide type: four doubles in a register, masks as all-ones or
// all-zero lanes of a register. The operations and their scalar meaning are listed in
// wide_scalar.hpp; each one here gives the scalar one's bits in every lane:
//   maxOf(a, b) = vmaxpd(b, a) = (b > a ? b : a) = std::max(a, b), NaNs and signed zeros
//   included; minOf likewise; keep(m, a) is a bitwise and (+0.0 where m is false).
#pragma once

#if defined(__AVX2__)
#include <immintrin.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace crater {

struct Mask4 {
  __m256d m;
};
inline Mask4 operator&(Mask4 a, Mask4 b) { return {_mm256_and_pd(a.m, b.m)}; }
inline Mask4 operator|(Mask4 a, Mask4 b) { return {_mm256_or_pd(a.m, b.m)}; }
inline Mask4 operator!(Mask4 a) {
  return {_mm256_xor_pd(a.m, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)))};
}

struct Wide4 {
  __m256d v;
  Wide4() : v(_mm256_setzero_pd()) {}
  Wide4(__m256d x) : v(x) {}                  // NOLINT: a register is a wide number
  Wide4(double x) : v(_mm256_set1_pd(x)) {}   // NOLINT: a constant in every lane
};
inline Wide4 operator+(Wide4 a, Wide4 b) { return _mm256_add_pd(a.v, b.v); }
inline Wide4 operator-(Wide4 a, Wide4 b) { return _mm256_sub_pd(a.v, b.v); }
inline Wide4 operator*(Wide4 a, Wide4 b) { return _mm256_mul_pd(a.v, b.v); }
inline Wide4 operator/(Wide4 a, Wide4 b) { return _mm256_div_pd(a.v, b.v); }
inline Wide4 operator-(Wide4 a) { return _mm256_xor_pd(a.v, _mm256_set1_pd(-0.0)); }
inline Wide4 sqrtOf(Wide4 a) { return _mm256_sqrt_pd(a.v); }
inline Wide4 minOf(Wide4 a, Wide4 b) { return _mm256_min_pd(b.v, a.v); }
inline Wide4 maxOf(Wide4 a, Wide4 b) { return _mm256_max_pd(b.v, a.v); }
inline Wide4 absOf(Wide4 a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v); }
inline Wide4 copySign(Wide4 magnitude, Wide4 sign) {
  const __m256d s = _mm256_set1_pd(-0.0);
  return _mm256_or_pd(_mm256_andnot_pd(s, magnitude.v), _mm256_and_pd(s, sign.v));
}
inline Mask4 operator<(Wide4 a, Wide4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline Mask4 operator>(Wide4 a, Wide4 b) { return {_mm256_cmp_pd(b.v, a.v, _CMP_LT_OQ)}; }
inline Mask4 operator==(Wide4 a, Wide4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)}; }
inline Wide4 select(Mask4 m, Wide4 a, Wide4 b) { return _mm256_blendv_pd(b.v, a.v, m.m); }
inline Wide4 keep(Mask4 m, Wide4 a) { return _mm256_and_pd(m.m, a.v); }
inline bool anyLane(Mask4 m) { return _mm256_movemask_pd(m.m) != 0; }
inline int countLanes(Mask4 m) { return std::popcount(static_cast<unsigned>(_mm256_movemask_pd(m.m))); }

/// Four pairs at a time, from the kernel's gathered arrays; the contact-edge terms are
/// skipped in a group where no lane has an edge.
struct Avx2Backend {
  using V = Wide4;
  using M = Mask4;
  static constexpr std::size_t kLanes = 4;
  static constexpr bool kSkipsQuietLanes = true;
  static constexpr bool kRecordGather = false;

  static M mask(bool all) { return {_mm256_castsi256_pd(_mm256_set1_epi64x(all ? -1 : 0))}; }
  static V load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, V v) { _mm256_storeu_pd(p, v.v); }
  static V loadStates(const std::uint8_t* p) {
    std::int32_t four;
    std::memcpy(&four, p, sizeof four);
    return _mm256_cvtepi32_pd(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(four)));
  }
  static void storeStates(std::uint8_t* p, V v) {
    const __m128i words = _mm_packus_epi32(_mm256_cvttpd_epi32(v.v), _mm_setzero_si128());
    const std::int32_t four = _mm_cvtsi128_si32(_mm_packus_epi16(words, _mm_setzero_si128()));
    std::memcpy(p, &four, sizeof four);
  }
  static V gather(const double* base, const std::uint32_t* index) {
    return _mm256_i32gather_pd(base, _mm_loadu_si128(reinterpret_cast<const __m128i*>(index)), 8);
  }
  static void scatter(double* base, const std::uint32_t* index, V v) {
    alignas(32) double lanes[4];
    _mm256_store_pd(lanes, v.v);
    for (std::size_t l = 0; l < 4; ++l) base[index[l]] = lanes[l];
  }
};

}  // namespace crater
#endif
