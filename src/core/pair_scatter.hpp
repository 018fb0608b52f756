// Adding a batch of pair results (PairBatch) to the bodies: the one place that decides the
// order of the additions, so that the serial loop and every thread of the threaded one add
// the same numbers in the same order (bit-identical runs for any number of threads).
//
// Each body's force is its contributions summed in pair order: a gets +f, b gets -f (b - f,
// which IEEE defines as b + (-f)), a gets r_a F_t and b gets r_b F_t in torque, both get
// |F_n| in contact force. A thread that owns a range of pairs adds straight to the bodies
// no earlier range can touch, and keeps its contributions to the others (DeferredForce) to
// be added after every earlier range, in pair order: the serial order, whatever the split
// (the contributions that are all zero need no keeping: scatterBatchDeferring).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/pair_kernel.hpp"

namespace crater {

/// One contribution kept for later: added to body `body` as fx += fx, ... (signs applied).
struct DeferredForce {
  std::uint32_t body;
  double fx, fy, torque, normal;
};

/// What the additions read of a batch (PairBatch less the statistics), kept for later: a
/// worker done with its own range computes blocks of another's, and their owner adds them
/// when it reaches them (threaded_pair_forces.hpp). 40 bytes a pair.
struct PairForces {
  alignas(64) double fx[kPairBatch];
  alignas(64) double fy[kPairBatch];
  alignas(64) double torque_a[kPairBatch];
  alignas(64) double torque_b[kPairBatch];
  alignas(64) double normal[kPairBatch];

  /// The first `count` pairs of `batch` (all the scatter reads).
  void copyFrom(const PairBatch& batch, std::size_t count) {
    std::copy_n(batch.fx, count, fx);
    std::copy_n(batch.fy, count, fy);
    std::copy_n(batch.torque_a, count, torque_a);
    std::copy_n(batch.torque_b, count, torque_b);
    std::copy_n(batch.normal, count, normal);
  }
};

#if defined(__AVX512F__)
/// Pairs k to k + 3 of a batch as eight 32-byte contributions: sides[2 l] to body a of pair
/// k + l, (fx, fy, r_a F_t, |F_n|), and sides[2 l + 1] to its body b, (-fx, -fy, r_b F_t,
/// |F_n|): two 4x4 transposes in 256-bit registers, eight shuffles each. b - f is b + (-f)
/// in IEEE arithmetic, and without friction the torque lanes add +0.0 to +0.0. One 8x8
/// transpose of eight pairs in 512-bit registers (24 shuffles and 8 extractions of a high
/// half) is slower: some cores run a 512-bit shuffle as two 256-bit halves, and every
/// addition to a body is 256 bits wide anyway.
template <class Batch>
inline void sidesOfFourPairs(const Batch& batch, std::size_t k, __m256d (&sides)[8]) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d fx = _mm256_load_pd(batch.fx + k), fy = _mm256_load_pd(batch.fy + k);
  const __m256d normal = _mm256_load_pd(batch.normal + k);
  auto transpose = [](__m256d r0, __m256d r1, __m256d r2, __m256d r3, __m256d* out) {
    const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
    const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
    out[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
    out[2] = _mm256_permute2f128_pd(t1, t3, 0x20);
    out[4] = _mm256_permute2f128_pd(t0, t2, 0x31);
    out[6] = _mm256_permute2f128_pd(t1, t3, 0x31);
  };
  transpose(fx, fy, _mm256_load_pd(batch.torque_a + k), normal, sides);
  transpose(_mm256_xor_pd(fx, sign), _mm256_xor_pd(fy, sign), _mm256_load_pd(batch.torque_b + k), normal,
            sides + 1);
}
#endif

/// Adds a batch's results (a PairBatch or PairForces) to its bodies in pair order. Every
/// entry is added, apart pairs' +0.0 included (see PairBatch), and both bodies of every pair
/// take a read, an add and a write: no branch at all. Keeping a run of pairs' shared body a in registers (the list is
/// sorted by (i, j)) needs a branch where i changes, and runs are 1 to 4 pairs long in no
/// pattern, so that branch costs more than the store forwarding it saves. The order
/// of each body's additions is the pairs' order either way.
template <bool kFriction, class Batch>
inline void scatterBatch(const BodyArrays& p, const PairArrays& q, std::size_t begin,
                         std::size_t count, const Batch& batch) {
  const std::uint32_t* __restrict pi = q.i + begin;
  const std::uint32_t* __restrict pj = q.j + begin;
  ContactSums* __restrict sums = p.sums;
  std::size_t k = 0;
#if defined(__AVX512F__)
  if (count >= 4) {
    // Four pairs at a time (sidesOfFourPairs): each body's sums take a pair's contribution
    // in one 32-byte read, add and write, the same additions as the loop below.
    auto at = [sums](std::uint32_t body) { return reinterpret_cast<double*>(sums + body); };
    for (; k + 4 <= count; k += 4) {
      __m256d sides[8];
      sidesOfFourPairs(batch, k, sides);
      for (std::size_t l = 0; l < 4; ++l) {
        double* a = at(pi[k + l]);
        _mm256_store_pd(a, _mm256_add_pd(_mm256_load_pd(a), sides[2 * l]));
        double* b = at(pj[k + l]);
        _mm256_store_pd(b, _mm256_add_pd(_mm256_load_pd(b), sides[2 * l + 1]));
      }
    }
  }
#endif
  for (; k < count; ++k) {
    ContactSums& a = sums[pi[k]];
    ContactSums& b = sums[pj[k]];
    a.fx += batch.fx[k];
    a.fy += batch.fy[k];
    b.fx -= batch.fx[k];
    b.fy -= batch.fy[k];
    if constexpr (kFriction) {
      a.torque += batch.torque_a[k];
      b.torque += batch.torque_b[k];
    }
    a.contact_force += batch.normal[k];
    b.contact_force += batch.normal[k];
  }
}

/// scatterBatch for a thread's range of pairs: contributions to bodies up to `shared_limit`
/// (the largest body an earlier range touches) go to `deferred`, in pair order, a's before
/// b's; the rest are added at once. The same operations on every body as scatterBatch, less
/// the kept contributions whose four numbers are all +-0 (an apart pair's): a sum starts at
/// +0.0 and adding numbers to it never makes it -0.0, so adding +-0 to it changes no bit.
/// Only the batches of the band at a range's start (a few rows of grains) come here: a
/// plain loop is enough.
template <bool kFriction, class Batch>
inline void scatterBatchDeferring(const BodyArrays& p, const PairArrays& q, std::size_t begin,
                                  std::size_t count, const Batch& batch,
                                  std::uint32_t shared_limit, std::vector<DeferredForce>& deferred) {
  // Zero (+0 or -0, as != says) in all four numbers; a NaN is kept.
  auto zero = [](const DeferredForce& d) { return !(d.fx != 0.0 || d.fy != 0.0 || d.torque != 0.0 || d.normal != 0.0); };
  auto add = [&](const DeferredForce& d) {
    if (d.body <= shared_limit) {
      if (!zero(d)) deferred.push_back(d);
      return;
    }
    ContactSums& s = p.sums[d.body];
    s.fx += d.fx;
    s.fy += d.fy;
    if constexpr (kFriction) s.torque += d.torque;
    s.contact_force += d.normal;
  };
  for (std::size_t k = 0; k < count; ++k) {
    const double ta = kFriction ? batch.torque_a[k] : 0.0;
    const double tb = kFriction ? batch.torque_b[k] : 0.0;
    // b - f is b + (-f) in IEEE arithmetic: the same bits as scatterBatch's b.fx -= f.
    add({q.i[begin + k], batch.fx[k], batch.fy[k], ta, batch.normal[k]});
    add({q.j[begin + k], -batch.fx[k], -batch.fy[k], tb, batch.normal[k]});
  }
}

/// Adds what scatterBatchDeferring kept, in the order it was kept.
template <bool kFriction>
inline void addDeferred(const BodyArrays& p, const std::vector<DeferredForce>& deferred) {
  for (const DeferredForce& d : deferred) {
    ContactSums& s = p.sums[d.body];
    s.fx += d.fx;
    s.fy += d.fy;
    if constexpr (kFriction) s.torque += d.torque;
    s.contact_force += d.normal;
  }
}

}  // namespace crater
