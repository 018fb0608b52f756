// The 8x8 transpose of doubles in eight AVX-512 registers, for the record window: eight
// fields of eight bodies become eight bodies' records, and eight pairs' differences become
// the kernel's lanes. 24 shuffles; the values are moved, never computed, so bits are kept.
#pragma once

#if defined(__AVX512F__)
#include <immintrin.h>

namespace crater {

// The unmasked intrinsics start from _mm512_undefined_pd(), which GCC 12 reports as
// "may be used uninitialized" (GCC bug 105593); the masked ones with every lane selected are
// the same instructions without it.
inline __m512d unpackLo(__m512d a, __m512d b) { return _mm512_mask_unpacklo_pd(a, 0xFF, a, b); }
inline __m512d unpackHi(__m512d a, __m512d b) { return _mm512_mask_unpackhi_pd(a, 0xFF, a, b); }
template <int kImm>
inline __m512d joinHalves(__m512d a, __m512d b) { return _mm512_mask_shuffle_f64x2(a, 0xFF, a, b, kImm); }

/// rows[r][c] becomes rows[c][r].
inline void transpose8x8(__m512d (&rows)[8]) {
  // Pairs of rows interleaved: t0 = r0[0] r1[0] r0[2] r1[2] r0[4] r1[4] r0[6] r1[6], ...
  const __m512d t0 = unpackLo(rows[0], rows[1]), t1 = unpackHi(rows[0], rows[1]);
  const __m512d t2 = unpackLo(rows[2], rows[3]), t3 = unpackHi(rows[2], rows[3]);
  const __m512d t4 = unpackLo(rows[4], rows[5]), t5 = unpackHi(rows[4], rows[5]);
  const __m512d t6 = unpackLo(rows[6], rows[7]), t7 = unpackHi(rows[6], rows[7]);
  // Quads: s0 = r0..r3 of columns 0 and 4, s1 of columns 2 and 6, s2 of 1 and 5, s3 of 3 and 7.
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512d s0 = _mm512_permutex2var_pd(t0, lo, t2), s1 = _mm512_permutex2var_pd(t0, hi, t2);
  const __m512d s2 = _mm512_permutex2var_pd(t1, lo, t3), s3 = _mm512_permutex2var_pd(t1, hi, t3);
  const __m512d s4 = _mm512_permutex2var_pd(t4, lo, t6), s5 = _mm512_permutex2var_pd(t4, hi, t6);
  const __m512d s6 = _mm512_permutex2var_pd(t5, lo, t7), s7 = _mm512_permutex2var_pd(t5, hi, t7);
  // Halves of rows 0-3 and 4-7 joined: column c whole.
  rows[0] = joinHalves<0x44>(s0, s4);
  rows[4] = joinHalves<0xEE>(s0, s4);
  rows[1] = joinHalves<0x44>(s2, s6);
  rows[5] = joinHalves<0xEE>(s2, s6);
  rows[2] = joinHalves<0x44>(s1, s5);
  rows[6] = joinHalves<0xEE>(s1, s5);
  rows[3] = joinHalves<0x44>(s3, s7);
  rows[7] = joinHalves<0xEE>(s3, s7);
}

/// The lane-wise maximum of 16 unsigned 32-bit integers (masked form: GCC bug 105593).
inline __m512i maxU32(__m512i a, __m512i b) { return _mm512_mask_max_epu32(a, 0xFFFF, a, b); }

/// -v for every lane: the sign bit flipped, as the scalar -v (0 - v would give +0 for +0).
inline __m512d negate(__m512d v) {
  return _mm512_castsi512_pd(
      _mm512_xor_si512(_mm512_castpd_si512(v), _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ULL))));
}

}  // namespace crater
#endif
