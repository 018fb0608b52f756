// The forces of body-body pairs of a list, as a pure function of the pairs' state: what the
// serial loop adds at once and the threaded loop stores per pair and gathers per body. One
// definition for both, so that they add the very same numbers (bit-identical runs for any
// number of threads).
//
// The kernel works on a batch of pairs at a time: it gathers the pairs' bodies, takes their
// geometry (pair_geometry.hpp) and puts them through the one contact law (contact_law.hpp),
// a group of pairs at a time in the lanes of the build's wide type (wide.hpp). The law has no
// branch on a pair's state: every pair is evaluated as if touching, and selects keep what
// its state asks for. About 40 % of a bed's list pairs are apart and which ones changes from
// pair to pair, so a branch on it would be mispredicted often. With a record window and the
// AVX-512 backend, a group goes from the bodies' records into registers directly.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/body_record_window.hpp"
#include "core/contact_law.hpp"
#include "core/pair_list.hpp"
#include "core/particles.hpp"
#include "core/pair_geometry.hpp"
#include "core/simd_transpose.hpp"
#include "core/wide.hpp"

namespace crater {

/// Pairs per block of a force loop. The energy a step dissipates is summed per block, then
/// the blocks in order, by the serial and the threaded loop alike: a floating-point sum
/// depends on its order, and this order does not depend on the number of threads.
constexpr std::size_t kPairBlock = 1024;

/// Pairs per batch of the kernel: its results (9 doubles a pair) stay in the L1 cache
/// between the loop that makes them and the one that adds them to the bodies.
constexpr std::size_t kPairBatch = 128;
static_assert(kPairBlock % kPairBatch == 0, "a block is whole batches");

/// Raw views of the arrays a force loop touches. __restrict tells the compiler that the
/// force arrays it writes never alias the positions it reads, so those stay in registers
/// instead of being reloaded after every store (measured: see bench/core_bench).
struct BodyArrays {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict vx;
  const double* __restrict vy;
  const double* __restrict vx_pred;
  const double* __restrict vy_pred;
  const double* __restrict omega;
  const double* __restrict radius;
  ContactSums* __restrict sums;
  /// The bodies' material indices, read by the pair loop of a law with a material table only.
  const std::uint8_t* __restrict material;
  /// Where the gather may copy the bodies' records (null: it reads the arrays).
  BodyRecordWindow* window = nullptr;

  explicit BodyArrays(Particles& p, BodyRecordWindow* records = nullptr)
      : x(p.x.data()), y(p.y.data()), vx(p.vx.data()), vy(p.vy.data()),
        vx_pred(p.vx_pred.data()), vy_pred(p.vy_pred.data()), omega(p.omega.data()),
        radius(p.radius.data()), sums(p.sums.data()), material(p.material.data()), window(records) {}
  RecordSources sources() const { return {x, y, vx, vy, vx_pred, vy_pred, radius, omega}; }
};

/// Raw views of a pair list: the pairs, their dashpots and the history the kernel updates.
struct PairArrays {
  const std::uint32_t* __restrict i;
  const std::uint32_t* __restrict j;
  const double* __restrict gamma;
  double* __restrict xi;
  std::uint8_t* __restrict touching;

  explicit PairArrays(PairList& list)
      : i(list.i.data()), j(list.j.data()), gamma(list.gamma.data()), xi(list.xi.data()),
        touching(list.touching.data()) {}
  PairArrays(const std::uint32_t* pi, const std::uint32_t* pj, const double* pgamma, double* pxi,
             std::uint8_t* ptouching)
      : i(pi), j(pj), gamma(pgamma), xi(pxi), touching(ptouching) {}
  /// The pairs from pair `begin` on.
  PairArrays from(std::size_t begin) const {
    return {i + begin, j + begin, gamma + begin, xi + begin, touching + begin};
  }
};

/// What the pairs of one batch give, struct of arrays: body a of pair k gets (fx, fy) and
/// torque r_a F_t, body b gets (-fx, -fy) and r_b F_t, both get |F_n|. A pair apart gives
/// +0.0 everywhere; the first step apart after a loaded contact (e = 1) gives its last
/// spring impulse as (fx, fy) only. Adding a +0.0 changes no sum (s + 0.0 = s unless
/// s = -0.0, and a sum that starts at +0.0 is never -0.0), so the loops add every entry
/// without looking at the state.
struct PairBatch {
  alignas(64) double fx[kPairBatch];
  alignas(64) double fy[kPairBatch];
  alignas(64) double torque_a[kPairBatch];            ///< r_a F_t [N m]
  alignas(64) double torque_b[kPairBatch];            ///< r_b F_t [N m]
  alignas(64) double normal[kPairBatch];              ///< |F_n| [N]
  alignas(64) double normal_dissipation[kPairBatch];  ///< [J]
  alignas(64) double slip_dissipation[kPairBatch];    ///< [J]
  alignas(64) double overlap[kPairBatch];             ///< delta [m], +0.0 apart
  alignas(64) double smaller_radius[kPairBatch];      ///< min(r_a, r_b) [m]

  /// The overlap ratio delta / min(r_a, r_b) of pair k (0 apart). Only the batch's largest
  /// is of use, so the kernel leaves the division to addBatchStats, which divides only in
  /// a batch whose overlaps may raise the step's worst ratio.
  double overlapRatio(std::size_t k) const { return overlap[k] / smaller_radius[k]; }
};

/// Statistics of the pairs of one block, in pair order.
struct PairBlockStats {
  double normal_dissipation = 0.0, slip_dissipation = 0.0, worst = 0.0;
  std::int64_t contacts = 0;
  std::size_t worst_pair = 0;  ///< pair index of `worst`; only meaningful if it rose
};

/// The body data of a batch's pairs, gathered into lanes, so that the law's groups read
/// contiguous arrays only, one pair at a time by scalar loads (faster than vector gathers on
/// the machines measured). Where a window is given and the backend gathers records (AVX-512),
/// groupFromRecords reads the bodies' records straight into registers instead, two vector
/// loads a pair. The same numbers either way.
struct PairInputs {
  alignas(64) double dx[kPairBatch];   ///< x_b - x_a [m]
  alignas(64) double dy[kPairBatch];
  alignas(64) double ra[kPairBatch];   ///< radii [m]
  alignas(64) double rb[kPairBatch];
  alignas(64) double rvx[kPairBatch];  ///< v_a - v_b, drift velocity [m/s]
  alignas(64) double rvy[kPairBatch];
  alignas(64) double pvx[kPairBatch];  ///< v_a - v_b, predicted velocity [m/s]
  alignas(64) double pvy[kPairBatch];
  alignas(64) double spin[kPairBatch];  ///< omega_a r_a + omega_b r_b [m/s]
};

// Vector gathers (vgatherqpd) make the whole kernel slower than these scalar loads.
#if defined(__GNUC__) && !defined(__clang__)
#define CRATER_SCALAR_LOOP __attribute__((optimize("no-tree-vectorize")))
#else
#define CRATER_SCALAR_LOOP
#endif

/// The pairs' bodies [pi[0], largest j] made present in the window (AVX-512 machines, a
/// batch of 8 pairs or more): true if the vector path may read its records.
inline bool coverBatch(const BodyArrays& p, const std::uint32_t* __restrict pi,
                       const std::uint32_t* __restrict pj, std::size_t count) {
#if defined(__AVX512F__)
  if (p.window == nullptr || count < 8) return false;
  // The largest j (and so the largest body) of the batch, 16 at a time.
  __m512i top = _mm512_setzero_si512();
  std::size_t m = 0;
  for (; m + 16 <= count; m += 16) top = maxU32(top, _mm512_loadu_si512(pj + m));
  alignas(64) std::uint32_t tops[16];
  _mm512_store_si512(tops, top);
  std::uint32_t last = 0;
  for (const std::uint32_t t : tops) last = std::max(last, t);
  for (; m < count; ++m) last = std::max(last, pj[m]);
  return p.window->cover(p.sources(), pi[0], last);
#else
  (void)p, (void)pi, (void)pj, (void)count;
  return false;
#endif
}

/// Pairs [from, count) gathered one at a time by scalar loads.
template <bool kFriction>
CRATER_SCALAR_LOOP inline void gatherPairInputs(
    const BodyArrays& p, const std::uint32_t* __restrict pi, const std::uint32_t* __restrict pj,
    std::size_t from, std::size_t count, PairInputs& in) {
  for (std::size_t k = from; k < count; ++k) {
    const std::uint32_t a = pi[k], b = pj[k];
    in.dx[k] = p.x[b] - p.x[a];
    in.dy[k] = p.y[b] - p.y[a];
    in.ra[k] = p.radius[a];
    in.rb[k] = p.radius[b];
    in.rvx[k] = p.vx[a] - p.vx[b];
    in.rvy[k] = p.vy[a] - p.vy[b];
    in.pvx[k] = p.vx_pred[a] - p.vx_pred[b];
    in.pvy[k] = p.vy_pred[a] - p.vy_pred[b];
    if constexpr (kFriction) in.spin[k] = p.omega[a] * p.radius[a] + p.omega[b] * p.radius[b];
  }
}

/// The geometry of a group of B::kLanes pairs and their radii.
template <class B>
struct PairGroup {
  ContactGeometry<typename B::V> g;
  typename B::V ra, rb;
};

/// The group of pairs [k, k + B::kLanes) from the gathered arrays.
template <class B, bool kFriction>
inline PairGroup<B> groupFromInputs(const PairInputs& in, std::size_t k) {
  using V = typename B::V;
  PairGroup<B> group;
  group.ra = B::load(in.ra + k);
  group.rb = B::load(in.rb + k);
  group.g = pairGeometry<kFriction>(B::load(in.dx + k), B::load(in.dy + k), group.ra, group.rb,
                                    B::load(in.rvx + k), B::load(in.rvy + k), B::load(in.pvx + k),
                                    B::load(in.pvy + k), kFriction ? B::load(in.spin + k) : V(0.0));
  return group;
}

/// The group of pairs pi[0..kLanes), pj[0..kLanes) from the bodies' records in the window.
template <class B, bool kFriction>
inline PairGroup<B> groupFromRecords(const BodyRecordWindow& window, const std::uint32_t* __restrict pi,
                                     const std::uint32_t* __restrict pj) {
  typename B::V rows[kRecordDoubles];
  PairGroup<B> group;
  B::gatherRecords(window, pi, pj, rows, group.rb);
  group.ra = rows[kLaneRadius];
  group.g = pairGeometry<kFriction>(rows[kLaneX], rows[kLaneY], group.ra, group.rb, rows[kLaneVx],
                                    rows[kLaneVy], rows[kLanePvx], rows[kLanePvy], rows[kLaneSpin]);
  return group;
}

/// The law (contact_law.hpp) of pairs [k, k + B::kLanes) of a batch from their geometry:
/// their history (xi, touching) updated and their results stored at [k, k + kLanes) of
/// `out`. Returns how many touch.
template <class B, bool kFriction, class Normal = LinearNormal>
inline std::int64_t lawOfGroup(const PairGroup<B>& group, const PairArrays& q, const LawConstants<typename B::V>& c,
                               std::size_t k, PairBatch& out) {
  using V = typename B::V;
  const ContactGeometry<V>& g = group.g;
  ContactState<V> state{.gamma = B::load(q.gamma + k), .xi = kFriction ? B::load(q.xi + k) : V(0.0),
                        .was = B::loadStates(q.touching + k)};
  // The Hertz law's R* from the radii the group already holds; the linear law reads none.
  if constexpr (std::is_same_v<Normal, HertzNormal>) state.r_star = group.ra * group.rb / (group.ra + group.rb);
  const ContactResult<V> r = contactLaw<B, kFriction, Normal>(c, g, state);
  B::storeStates(q.touching + k, r.state);
  B::store(out.normal + k, r.normal);
  B::store(out.normal_dissipation + k, r.normal_dissipation);
  B::store(out.overlap + k, keep(g.contact, g.delta));
  B::store(out.smaller_radius + k, minOf(group.ra, group.rb));
  if constexpr (kFriction) {
    B::store(q.xi + k, r.xi);
    B::store(out.torque_a + k, group.ra * r.tangential);
    B::store(out.torque_b + k, group.rb * r.tangential);
    B::store(out.slip_dissipation + k, r.slip_dissipation);
  } else {
    B::store(out.torque_a + k, V(0.0));
    B::store(out.torque_b + k, V(0.0));
    B::store(out.slip_dissipation + k, V(0.0));
  }
  B::store(out.fx + k, r.fx);
  B::store(out.fy + k, r.fy);
  return countLanes(g.contact);
}

/// Evaluates pairs [begin, begin + count) (count <= kPairBatch; bodies a < b) into `out`
/// with backend B (wide.hpp) and updates their history (xi, touching); returns how many of
/// them touch. Where B gathers records and the window covers the batch, whole groups come
/// from the records, each group's geometry (its square root and division) computed while the
/// group before goes through the law (software pipelining; the same operations). The rest
/// is gathered into arrays, taken a group at a time, and the last pairs one at a time by the
/// scalar backend: the same law, so the same bits on every path.
template <class B, bool kFriction, class Normal = LinearNormal>
inline std::int64_t evaluatePairBatchWith(const BodyArrays& p, const PairArrays& all, std::size_t begin,
                                          std::size_t count, const ContactLaw& law, double dt, PairBatch& out) {
  constexpr std::size_t kLanes = B::kLanes;
  const PairArrays q = all.from(begin);
  std::int64_t contacts = 0;
  std::size_t k = 0;
  if constexpr (B::kRecordGather) {
    if (coverBatch(p, q.i, q.j, count)) {
      const LawConstants<typename B::V> c(law, dt, B::mask(true), B::mask(false));
      const std::size_t groups_end = count / kLanes * kLanes;
      PairGroup<B> next = groupFromRecords<B, kFriction>(*p.window, q.i, q.j);
      for (; k < groups_end; k += kLanes) {
        const PairGroup<B> now = next;
        if (k + 2 * kLanes <= groups_end) next = groupFromRecords<B, kFriction>(*p.window, q.i + k + kLanes, q.j + k + kLanes);
        contacts += lawOfGroup<B, kFriction, Normal>(now, q, c, k, out);
      }
    }
  }
  if (k == count) return contacts;
  PairInputs in;
  gatherPairInputs<kFriction>(p, q.i, q.j, k, count, in);
  if constexpr (kLanes > 1) {
    const LawConstants<typename B::V> c(law, dt, B::mask(true), B::mask(false));
    for (; k + kLanes <= count; k += kLanes) contacts += lawOfGroup<B, kFriction, Normal>(groupFromInputs<B, kFriction>(in, k), q, c, k, out);
  }
  const LawConstants<double> c(law, dt, true, false);
  for (; k < count; ++k) {
    contacts += lawOfGroup<ScalarBackend, kFriction, Normal>(groupFromInputs<ScalarBackend, kFriction>(in, k), q, c, k, out);
  }
  return contacts;
}

/// A batch under contact.damping: lammps, out of line: its instance stays out of the
/// restitution law's loop, whose inlining it would otherwise change.
template <bool kFriction>
[[gnu::noinline]] std::int64_t evaluateLammpsPairBatch(const BodyArrays& p, const PairArrays& q,
                                                       std::size_t begin, std::size_t count,
                                                       const ContactLaw& law, double dt, PairBatch& out) {
  return evaluatePairBatchWith<WideBackend, kFriction, LammpsNormal>(p, q, begin, count, law, dt, out);
}

/// A batch under contact.model: hertz, compiled in its own translation unit
/// (hertz_pair_batch.cpp): a third instance of the batch in the force loops' units changes
/// GCC's inlining of the linear one (groupFromRecords, coverBatch, LawConstants go out of line).
template <bool kFriction>
std::int64_t evaluateHertzPairBatch(const BodyArrays& p, const PairArrays& q, std::size_t begin,
                                    std::size_t count, const ContactLaw& law, double dt, PairBatch& out);
extern template std::int64_t evaluateHertzPairBatch<true>(const BodyArrays&, const PairArrays&, std::size_t,
                                                          std::size_t, const ContactLaw&, double, PairBatch&);
extern template std::int64_t evaluateHertzPairBatch<false>(const BodyArrays&, const PairArrays&, std::size_t,
                                                           std::size_t, const ContactLaw&, double, PairBatch&);

/// A batch under a law with a material table (two or more materials), compiled in its own
/// translation unit (material_pair_batch.cpp) for the reason the Hertz batch is: each pair
/// takes its materials' mu, dashpot and Hertz moduli (core/material_table.hpp).
template <bool kFriction>
std::int64_t evaluateMaterialPairBatch(const BodyArrays& p, const PairArrays& q, std::size_t begin,
                                       std::size_t count, const ContactLaw& law, double dt, PairBatch& out);
extern template std::int64_t evaluateMaterialPairBatch<true>(const BodyArrays&, const PairArrays&, std::size_t,
                                                             std::size_t, const ContactLaw&, double, PairBatch&);
extern template std::int64_t evaluateMaterialPairBatch<false>(const BodyArrays&, const PairArrays&, std::size_t,
                                                              std::size_t, const ContactLaw&, double, PairBatch&);

/// evaluatePairBatchWith the build's wide backend (wide.hpp) and the law's normal spring and
/// damping: what the force loops call. The one test a batch of a law without materials pays
/// for them is the first line's.
template <bool kFriction>
inline std::int64_t evaluatePairBatch(const BodyArrays& p, const PairArrays& q, std::size_t begin,
                                      std::size_t count, const ContactLaw& law, double dt, PairBatch& out) {
  if (law.materials) [[unlikely]] return evaluateMaterialPairBatch<kFriction>(p, q, begin, count, law, dt, out);
  if (law.lammps) [[unlikely]] return evaluateLammpsPairBatch<kFriction>(p, q, begin, count, law, dt, out);
  if (law.hertz) [[unlikely]] return evaluateHertzPairBatch<kFriction>(p, q, begin, count, law, dt, out);
  return evaluatePairBatchWith<WideBackend, kFriction, LinearNormal>(p, q, begin, count, law, dt, out);
}

/// Whether some pair of a batch may have an overlap ratio above `worst` (never false when
/// one has). The ratio fl(delta / m) > w implies delta / m > w, as rounding is monotonic and
/// w a double, so delta > w m > fl(fl(w c) m) for c = 1 - 2^-40, each rounding being below
/// (1 + 2^-53) of its product and no product underflowing (w and m above 1e-100). A pair
/// whose delta is at most that bound cannot raise `worst`; one with m not above 1e-100 (or
/// NaN) is counted as if it could.
inline bool mayRaiseWorst(const PairBatch& r, std::size_t count, double worst) {
  if (!(worst > 1e-100)) return true;
  const double below = worst * (1.0 - 0x1p-40);
  std::size_t k = 0;
#if defined(__AVX512F__)
  {
    const __m512d w = _mm512_set1_pd(below), tiny = _mm512_set1_pd(1e-100);
    __mmask8 any = 0;
    for (; k + 8 <= count; k += 8) {
      const __m512d m = _mm512_load_pd(r.smaller_radius + k);
      const __m512d limit = _mm512_mul_pd(w, m);
      any |= _mm512_cmp_pd_mask(_mm512_load_pd(r.overlap + k), limit, _CMP_GT_OQ);
      any |= _mm512_cmp_pd_mask(m, tiny, _CMP_NGT_UQ);
    }
    if (any != 0) return true;
  }
#endif
  bool any = false;
  for (; k < count; ++k) any |= (r.overlap[k] > below * r.smaller_radius[k]) | !(r.smaller_radius[k] > 1e-100);
  return any;
}

/// Adds the statistics of a batch's pairs (first pair index `begin`) to a block's. The
/// dissipation is summed in 8 lanes (k mod 8) and then the lanes in order: a fixed order,
/// the same in the serial and the threaded loop, that does not chain every addition to
/// the one before it. The worst overlap ratio is the batch's largest, at the first pair
/// that has it, if it is above the block's so far; the ratios are divided out only where
/// mayRaiseWorst says one could be (in a bed that is a few batches a step: the list goes up
/// the bed, and the deepest grains, which overlap most, come first).
/// Always inlined: GCC 12 otherwise leaves it a call of its own, about 1 % of a step.
[[gnu::always_inline]] inline void addBatchStats(const PairBatch& r, std::size_t begin,
                                                 std::size_t count, PairBlockStats& s) {
  constexpr std::size_t kLanes = 8;
  alignas(64) double normal[kLanes] = {}, slip[kLanes] = {};
  std::size_t k = 0;
#if defined(__AVX512F__)
  // The lanes in registers (GCC 12 left the loop below scalar: 3 % of a step). The same
  // operations: a missing lane of the last group adds +0.0, which changes no lane (a lane
  // starts at +0.0, so it is never -0.0).
  {
    __m512d n = _mm512_setzero_pd(), sl = _mm512_setzero_pd();
    for (; k < count; k += kLanes) {
      const std::size_t left = count - k;
      const auto mask = static_cast<__mmask8>(left >= kLanes ? 0xFF : (1u << left) - 1);
      n = _mm512_add_pd(n, _mm512_maskz_load_pd(mask, r.normal_dissipation + k));
      sl = _mm512_add_pd(sl, _mm512_maskz_load_pd(mask, r.slip_dissipation + k));
    }
    _mm512_store_pd(normal, n);
    _mm512_store_pd(slip, sl);
  }
#endif
  for (; k < count; ++k) {
    normal[k % kLanes] += r.normal_dissipation[k];
    slip[k % kLanes] += r.slip_dissipation[k];
  }
  for (std::size_t l = 0; l < kLanes; ++l) {
    s.normal_dissipation += normal[l];
    s.slip_dissipation += slip[l];
  }
  if (!mayRaiseWorst(r, count, s.worst)) return;
  // std::max(top, v) is (top < v ? v : top): a NaN ratio is passed over.
  alignas(64) double ratio[kPairBatch];
  double batch_top = 0.0;
  k = 0;
#if defined(__AVX512F__)
  // Eight divisions a vector (GCC 12 left this loop scalar, and on two threads every
  // block's first batch comes here: 5 % of a step). max(v, top) is (v > top ? v : top),
  // std::max's choice, so a NaN is passed over and each lane is the largest of its ratios,
  // never NaN nor -0.0: the lanes' maximum is the loop's, exactly.
  {
    __m512d top = _mm512_setzero_pd();
    for (; k < count; k += 8) {
      const std::size_t left = count - k;
      const auto mask = static_cast<__mmask8>(left >= 8 ? 0xFF : (1u << left) - 1);
      const __m512d v = _mm512_maskz_div_pd(mask, _mm512_maskz_load_pd(mask, r.overlap + k),
                                                 _mm512_maskz_load_pd(mask, r.smaller_radius + k));
      _mm512_store_pd(ratio + k, v);
      top = _mm512_mask_max_pd(top, 0xFF, v, top);  // GCC 12's unmasked form warns (bug 105593)
    }
    // Through memory: GCC 12's _mm512_reduce_max_pd warns of an uninitialised register.
    alignas(64) double lanes[8];
    _mm512_store_pd(lanes, top);
    for (const double lane : lanes) batch_top = std::max(batch_top, lane);
  }
#endif
  for (; k < count; ++k) {
    ratio[k] = r.overlapRatio(k);
    batch_top = std::max(batch_top, ratio[k]);
  }
  if (!(batch_top > s.worst)) return;
  for (k = 0; k < count; ++k) {  // the first pair that has it
    if (ratio[k] == batch_top) {
      s.worst = batch_top;
      s.worst_pair = begin + k;
      return;
    }
  }
}

}  // namespace crater
