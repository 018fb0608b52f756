// Eight pairs at a time in AVX-512 registers, from the record window: the gather and the
// contact law of evaluatePairBatch in one pass, so that the pairs' inputs go from the
// transpose straight into the law instead of through nine arrays in memory.
//
// The operations are the scalar loop's, lane by lane and in its order, so the bits are the
// same (tests/unit/pair_kernel_test.cpp in every pair state, body_record_window_test.cpp on
// a bed):
//   std::max(a, b) is (a < b ? b : a), which is vmaxpd(b, a) for every pair of doubles, NaNs
//   and signed zeros included; std::min(a, b) is (b < a ? b : a), vminpd(b, a);
//   std::abs clears the sign bit; std::copysign takes the magnitude's bits and the sign's;
//   c ? x : 0.0 is a zero-masked move; -x flips the sign bit.
// Included by pair_kernel.hpp after PairBatch, PairArrays and the window.
#pragma once

#if defined(__AVX512F__)
#include <immintrin.h>

#include <bit>
#include <cstddef>
#include <cstdint>

namespace crater {

/// The law's constants in every lane.
struct LaneConstants {
  __m512d kn, kt, mu, dt, inv_dt, half_dt, edge_scale, inv_kt;
  bool correct, elastic_cap;
  LaneConstants(const ContactLaw& law, double step)
      : kn(_mm512_set1_pd(law.kn)), kt(_mm512_set1_pd(law.kt)), mu(_mm512_set1_pd(law.mu)),
        dt(_mm512_set1_pd(step)), inv_dt(_mm512_set1_pd(1.0 / step)),
        half_dt(_mm512_set1_pd(0.5 * step)), edge_scale(_mm512_set1_pd(law.kn / (2.0 * step))),
        inv_kt(_mm512_set1_pd(1.0 / law.kt)),  // used with friction only, as the scalar loop
        correct(law.onset_correction), elastic_cap(law.cap == FrictionCap::kElastic) {}
};

namespace lanes {
// Masked forms with every lane selected: the unmasked ones start from _mm512_undefined_pd()
// (GCC bug 105593, see simd_transpose.hpp), and so do the conversions and the and-not below.
inline __m512d maxOf(__m512d a, __m512d b) { return _mm512_mask_max_pd(b, 0xFF, b, a); }  // std::max(a, b)
inline __m512d minOf(__m512d a, __m512d b) { return _mm512_mask_min_pd(b, 0xFF, b, a); }  // std::min(a, b)
inline __m512d sqrtOf(__m512d a) { return _mm512_mask_sqrt_pd(a, 0xFF, a); }
inline __m512d bitsAnd(__m512d a, __m512i m) {
  return _mm512_castsi512_pd(_mm512_and_si512(_mm512_castpd_si512(a), m));
}
inline __m512d absOf(__m512d a) { return bitsAnd(a, _mm512_set1_epi64(0x7FFFFFFFFFFFFFFFLL)); }
inline __m512d copySign(__m512d magnitude, __m512d sign) {
  const __m512i s = _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ULL));
  return _mm512_castsi512_pd(_mm512_or_si512(_mm512_maskz_andnot_epi64(0xFF, s, _mm512_castpd_si512(magnitude)),
                                             _mm512_and_si512(s, _mm512_castpd_si512(sign))));
}
inline __mmask8 less(__m512d a, __m512d b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
inline __m512d keep(__mmask8 m, __m512d a) { return _mm512_maskz_mov_pd(m, a); }  // m ? a : 0.0
inline __m512d pick(__mmask8 m, __m512d a, __m512d b) { return _mm512_mask_blend_pd(m, b, a); }  // m ? a : b
}  // namespace lanes

/// The geometry of eight pairs, from their bodies' records to the normal, the overlap and
/// the relative speeds: the part of the law whose square root and division the rest waits
/// on. evaluatePairGroups computes it one group ahead, so that those latencies pass while
/// the group before goes through the law (software pipelining; the same operations).
struct PairLanes {
  __m512d nx, ny;      ///< unit normal from a towards b
  __m512d delta;       ///< overlap [m]; minus the gap when apart
  __m512d approach;    ///< drift speed along n, > 0 closing [m/s]
  __m512d vn;          ///< predicted speed along n [m/s]
  __m512d vt;          ///< slip speed of a's contact point relative to b's along t [m/s]
  __m512d ra, rb;      ///< radii [m]
  __mmask8 contact;    ///< d^2 < (r_a + r_b)^2
};

/// The geometry of pairs [k, k + 8) of a batch whose bodies the window covers.
template <bool kFriction>
inline PairLanes pairGeometry(const BodyRecordWindow& window, const std::uint32_t* __restrict pi,
                              const std::uint32_t* __restrict pj, std::size_t k) {
  using namespace lanes;
  const double* __restrict rec = window.data();
  const std::uint32_t mask = window.mask();
  // The gather: b - a for positions and (negated) velocities, r_a, and the spin sum, as
  // fma(a, T, b S) with S = 1 but in the radius lane (0) and T = -1 but in the radius and
  // spin lanes (1). Each lane is the one rounding of the subtraction or addition, or r_a
  // exactly: b 1 is b, fma(a, -1, b) is fl(b - a) (+0.0 for a = b, signed zeros included,
  // as the subtraction), fma(a, 1, b) is fl(a + b), and fma(a, 1, b 0) is a for a radius
  // (positive and finite). Two operations a row where a subtraction, a masked addition
  // and a masked move were three.
  const __m512d keep_b = _mm512_setr_pd(1, 1, 1, 1, 1, 1, 0, 1);
  const __m512d take_a = _mm512_setr_pd(-1, -1, -1, -1, -1, -1, 1, 1);
  static_assert(kLaneRadius == 6 && kLaneSpin == 7, "the lanes of keep_b and take_a");
  __m512d rows[8];
  for (std::size_t l = 0; l < 8; ++l) {
    const __m512d ra = _mm512_load_pd(rec + kRecordDoubles * (pi[k + l] & mask));
    const __m512d rb = _mm512_load_pd(rec + kRecordDoubles * (pj[k + l] & mask));
    rows[l] = _mm512_fmadd_pd(ra, take_a, _mm512_mul_pd(rb, keep_b));
  }
  transpose8x8(rows);
  auto radius = [&](std::size_t l) { return rec[kRecordDoubles * (pj[k + l] & mask) + kLaneRadius]; };
  PairLanes g;
  g.rb = _mm512_setr_pd(radius(0), radius(1), radius(2), radius(3), radius(4), radius(5), radius(6), radius(7));
  g.ra = rows[kLaneRadius];
  const __m512d dx = rows[kLaneX], dy = rows[kLaneY];
  const __m512d rvx = rows[kLaneVx], rvy = rows[kLaneVy];
  const __m512d reach = g.ra + g.rb;
  const __m512d d2 = dx * dx + dy * dy;
  g.contact = less(d2, reach * reach);
  const __m512d d = maxOf(sqrtOf(d2), _mm512_set1_pd(1e-300));
  const __m512d inv_d = _mm512_set1_pd(1.0) / d;
  g.nx = dx * inv_d;
  g.ny = dy * inv_d;
  g.delta = reach - d;
  g.approach = rvx * g.nx + rvy * g.ny;
  g.vn = rows[kLanePvx] * g.nx + rows[kLanePvy] * g.ny;
  g.vt = kFriction ? negate(rvx) * g.ny + rvy * g.nx + rows[kLaneSpin] : _mm512_setzero_pd();
  return g;
}

/// The law of pairs [k, k + 8) from their geometry: their history updated and their results
/// stored at [k, k + 8) of `out`, as the scalar loop of evaluatePairBatch does. Returns how
/// many touch.
template <bool kFriction>
inline std::int64_t pairLaw(const PairLanes& g, const double* __restrict gamma, double* __restrict xi,
                            std::uint8_t* __restrict touching, const LaneConstants& c, std::size_t k,
                            PairBatch& out) {
  using namespace lanes;
  const __m512d nx = g.nx, ny = g.ny, delta = g.delta, approach = g.approach, vn = g.vn;
  const __mmask8 contact = g.contact;
  const __m512i was = _mm512_maskz_cvtepu8_epi64(0xFF, _mm_loadl_epi64(reinterpret_cast<const __m128i*>(touching + k)));
  const __m512d zero = _mm512_setzero_pd();
  const __mmask8 was_apart = _mm512_cmpeq_epi64_mask(was, _mm512_set1_epi64(kPairApart));
  const __mmask8 was_loaded = _mm512_cmpeq_epi64_mask(was, _mm512_set1_epi64(kPairLoaded));
  const __mmask8 correct = c.correct ? 0xFF : 0;
  const __mmask8 onset = contact & was_apart & correct & less(zero, approach);
  const __mmask8 edge = static_cast<__mmask8>(~contact) & was_loaded & correct & less(approach, zero);
  // The contact edges (an onset or a loaded contact's end within the step) enter only their
  // own lanes, every use masked by onset or edge. Most groups of eight have neither and skip
  // that part of the law: the time since the edge (a division), the edge impulse and the
  // onset's dashpot. Without an onset, c ? x : 0.0 is +0.0 and the selects keep the plain
  // values, so each lane has the operations of the full form and its bits.
  __m512d elastic, dashpot_speed, edge_fx = zero, edge_fy = zero;
  if ((onset | edge) != 0) {
    const __m512d speed = absOf(approach);
    const __m512d since = minOf(absOf(delta) / maxOf(speed, _mm512_set1_pd(1e-300)), c.dt);
    const __m512d s = since - c.half_dt;
    const __m512d edge_force = c.edge_scale * speed * s * s;
    elastic = c.kn * delta + keep(onset, edge_force);
    dashpot_speed = pick(onset, vn * (_mm512_set1_pd(0.5) + since * c.inv_dt), vn);
    const __m512d fe = negate(edge_force);
    edge_fx = keep(edge, fe * nx);
    edge_fy = keep(edge, fe * ny);
  } else {
    elastic = c.kn * delta + zero;
    dashpot_speed = vn;
  }
  const __m512d total = elastic + _mm512_loadu_pd(gamma + k) * dashpot_speed;
  const __m512d fn = keep(contact, maxOf(zero, total));
  const __mmask8 pushing = less(zero, fn);
  // apart 0, loaded 1, clipped 2
  const __m512i state = _mm512_maskz_mov_epi64(
      contact, _mm512_mask_blend_epi64(pushing, _mm512_set1_epi64(kPairClipped), _mm512_set1_epi64(kPairLoaded)));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(touching + k), _mm512_maskz_cvtepi64_epi8(0xFF, state));
  __m512d fx = negate(fn) * nx, fy = negate(fn) * ny;
  _mm512_store_pd(out.normal + k, fn);
  _mm512_store_pd(out.normal_dissipation + k, keep(contact, (fn - elastic) * vn * c.dt));
  _mm512_store_pd(out.overlap + k, keep(contact, delta));
  _mm512_store_pd(out.smaller_radius + k, minOf(g.ra, g.rb));
  if constexpr (kFriction) {
    const __m512d grown = _mm512_loadu_pd(xi + k) + g.vt * c.dt;
    const __m512d cap = c.mu * (c.elastic_cap ? c.kn * delta : fn);
    const __m512d magnitude = absOf(grown);
    const __mmask8 slide = less(cap, c.kt * magnitude);
    const __m512d kept = cap * c.inv_kt;
    const __m512d spring = pick(slide, copySign(kept, grown), grown);
    _mm512_storeu_pd(xi + k, keep(contact, spring));
    const __m512d ft = negate(c.kt) * spring;
    fx = fx + negate(ft) * ny;
    fy = fy + ft * nx;
    const __m512d tangential = keep(contact, ft);
    _mm512_store_pd(out.torque_a + k, g.ra * tangential);
    _mm512_store_pd(out.torque_b + k, g.rb * tangential);
    _mm512_store_pd(out.slip_dissipation + k, keep(contact & slide, cap * (magnitude - kept)));
  } else {
    _mm512_store_pd(out.torque_a + k, zero);
    _mm512_store_pd(out.torque_b + k, zero);
    _mm512_store_pd(out.slip_dissipation + k, zero);
  }
  _mm512_store_pd(out.fx + k, pick(contact, fx, edge_fx));
  _mm512_store_pd(out.fy + k, pick(contact, fy, edge_fy));
  return std::popcount(static_cast<unsigned>(contact));
}

/// Pairs [from, to) of a batch (whole groups of eight, bodies covered by the window) through
/// the law, each group's geometry computed while the group before goes through the law.
/// Returns how many touch.
template <bool kFriction>
inline std::int64_t evaluatePairGroups(const BodyRecordWindow& window, const std::uint32_t* __restrict pi,
                                       const std::uint32_t* __restrict pj, const double* __restrict gamma,
                                       double* __restrict xi, std::uint8_t* __restrict touching,
                                       const LaneConstants& c, std::size_t from, std::size_t to,
                                       PairBatch& out) {
  std::int64_t contacts = 0;
  if (from + 8 > to) return contacts;
  PairLanes next = pairGeometry<kFriction>(window, pi, pj, from);
  for (std::size_t k = from; k + 8 <= to; k += 8) {
    const PairLanes now = next;
    if (k + 16 <= to) next = pairGeometry<kFriction>(window, pi, pj, k + 8);
    contacts += pairLaw<kFriction>(now, gamma, xi, touching, c, k, out);
  }
  return contacts;
}

}  // namespace crater
#endif
