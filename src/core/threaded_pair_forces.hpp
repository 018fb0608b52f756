// The body-pair force loop on several threads, bit-identical to the serial one
// (force_loop.cpp) for any number of threads, without atomics or colouring. The pairs are
// split into one contiguous range per thread (whole blocks); each thread evaluates its
// range with the serial loop's kernel and adds the results to the bodies as the serial loop
// does, except for the bodies an earlier range also touches: those contributions are kept
// and added after the ranges, range by range, so every body still gets its contributions in
// pair order (pair_scatter.hpp). Pairs are sorted by (i, j), and an earlier range touches
// only bodies up to its largest j, so the kept contributions are the few of the bodies near
// the ranges' borders.
#pragma once

#include <cstdint>
#include <vector>

#include "core/contact_law.hpp"
#include "core/force_loop.hpp"
#include "core/pair_kernel.hpp"
#include "core/pair_list.hpp"
#include "core/pair_scatter.hpp"
#include "core/particles.hpp"

namespace crater {

class ThreadedPairForces {
 public:
  /// Sets p.fx, p.fy, p.contact_force (and p.torque if `clear_torque`) of every body to
  /// what filling them with zero and calling addPairForces(p, pairs, ...) would give, bit for
  /// bit, and adds to `stats` what that call would add. `list_generation` changes whenever
  /// `pairs` is rebuilt (the neighbour search's build counter): the split is remade then.
  void setForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                 ForceStats& stats, std::int64_t list_generation, int threads, bool clear_torque);

 private:
  template <bool kFriction>
  void evaluate(Particles& p, PairList& pairs, const ContactLaw& law, double dt, double worst,
                bool clear_torque);
  /// The ranges of `team` threads over the list's blocks and what each must keep.
  void split(const PairList& pairs, int team);

  std::vector<PairBlockStats> blocks_;
  /// Range t is blocks [first_block_[t], first_block_[t + 1]).
  std::vector<std::size_t> first_block_;
  /// The largest body the ranges before t touch (-1 for the first range): range t keeps its
  /// contributions to bodies up to it.
  std::vector<std::int64_t> shared_limit_;
  std::vector<std::vector<DeferredForce>> deferred_;
  std::int64_t generation_ = -1;
  std::size_t split_pairs_ = 0;
  int team_ = 0;
};

}  // namespace crater
