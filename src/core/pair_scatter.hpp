// Adding a batch of pair results (PairBatch) to the bodies: the one place that decides the
// order of the additions, so that the serial loop and every thread of the threaded one add
// the same numbers in the same order (bit-identical runs for any number of threads).
//
// Each body's force is its contributions summed in pair order: a gets +f, b gets -f (b - f,
// which IEEE defines as b + (-f)), a gets r_a F_t and b gets r_b F_t in torque, both get
// |F_n| in contact force. A thread that owns a range of pairs adds straight to the bodies
// no earlier range can touch, and keeps its contributions to the others (DeferredForce) to
// be added after every earlier range, in pair order: the serial order, whatever the split.
#pragma once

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

/// Adds a batch's results to its bodies in pair order. Every entry is added, apart pairs'
/// +0.0 included (see PairBatch): no branch. The list is sorted by (i, j), so a run of pairs
/// shares body a: its sums stay in registers for the run (a store and a reload of the same
/// address per pair would chain each addition to the last through store forwarding). A
/// body's contributions as j come from pairs with a smaller i, all before its own run, so
/// the order of the additions is unchanged.
template <bool kFriction>
inline void scatterBatch(const BodyArrays& p, const PairArrays& q, std::size_t begin,
                         std::size_t count, const PairBatch& batch) {
  std::size_t k = 0;
  while (k < count) {
    const std::uint32_t a = q.i[begin + k];
    const double ra = p.radius[a];
    double fx = p.fx[a], fy = p.fy[a], torque = p.torque[a], contact = p.contact_force[a];
    for (; k < count && q.i[begin + k] == a; ++k) {
      const std::uint32_t b = q.j[begin + k];
      fx += batch.fx[k];
      fy += batch.fy[k];
      p.fx[b] -= batch.fx[k];
      p.fy[b] -= batch.fy[k];
      if constexpr (kFriction) {
        torque += ra * batch.tangential[k];
        p.torque[b] += p.radius[b] * batch.tangential[k];
      }
      contact += batch.normal[k];
      p.contact_force[b] += batch.normal[k];
    }
    p.fx[a] = fx;
    p.fy[a] = fy;
    if constexpr (kFriction) p.torque[a] = torque;
    p.contact_force[a] = contact;
  }
}

/// scatterBatch for a thread's range of pairs: contributions to bodies up to `shared_limit`
/// (the largest body an earlier range touches) go to `deferred`, in pair order; the rest are
/// added at once. The same operations on every body as scatterBatch.
template <bool kFriction>
inline void scatterBatchDeferring(const BodyArrays& p, const PairArrays& q, std::size_t begin,
                                  std::size_t count, const PairBatch& batch,
                                  std::uint32_t shared_limit, std::vector<DeferredForce>& deferred) {
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t a = q.i[begin + k], b = q.j[begin + k];
    const double ta = kFriction ? p.radius[a] * batch.tangential[k] : 0.0;
    const double tb = kFriction ? p.radius[b] * batch.tangential[k] : 0.0;
    if (a <= shared_limit) {
      deferred.push_back({a, batch.fx[k], batch.fy[k], ta, batch.normal[k]});
    } else {
      p.fx[a] += batch.fx[k];
      p.fy[a] += batch.fy[k];
      if constexpr (kFriction) p.torque[a] += ta;
      p.contact_force[a] += batch.normal[k];
    }
    if (b <= shared_limit) {
      deferred.push_back({b, -batch.fx[k], -batch.fy[k], tb, batch.normal[k]});
    } else {
      p.fx[b] -= batch.fx[k];
      p.fy[b] -= batch.fy[k];
      if constexpr (kFriction) p.torque[b] += tb;
      p.contact_force[b] += batch.normal[k];
    }
  }
}

/// Adds what scatterBatchDeferring kept, in the order it was kept.
template <bool kFriction>
inline void addDeferred(const BodyArrays& p, const std::vector<DeferredForce>& deferred) {
  for (const DeferredForce& d : deferred) {
    p.fx[d.body] += d.fx;
    p.fy[d.body] += d.fy;
    if constexpr (kFriction) p.torque[d.body] += d.torque;
    p.contact_force[d.body] += d.normal;
  }
}

}  // namespace crater
