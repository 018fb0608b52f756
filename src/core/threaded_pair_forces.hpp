// The body-pair force loop on several threads, bit-identical to the serial one
// (force_loop.cpp) for any number of threads, without atomics or colouring:
//   pass 1, over blocks of pairs: evaluate every pair (evaluatePairBatch, the kernel the
//           serial loop uses) and store what it gives each side;
//   pass 2, over bodies: add each body's contributions in the order the serial loop adds
//           them, i.e. by increasing pair index, with the same operations (a += f; b -= f,
//           which IEEE defines as b + (-f)).
// The per-body index of pairs (pass 2's order) is rebuilt when the list is.
#pragma once

#include <cstdint>
#include <vector>

#include "core/contact_law.hpp"
#include "core/pair_kernel.hpp"
#include "core/force_loop.hpp"
#include "core/pair_list.hpp"
#include "core/particles.hpp"

namespace crater {

class ThreadedPairForces {
 public:
  /// Sets p.fx, p.fy, p.torque and p.contact_force of every body to what filling them with
  /// zero and calling addPairForces(p, pairs, ...) would give, bit for bit, and adds to
  /// `stats` what that call would add. `list_generation` changes whenever `pairs` is
  /// rebuilt (the neighbour search's build counter): the per-body index is remade then.
  void setForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                 ForceStats& stats, std::int64_t list_generation, int threads);

 private:
  /// What one pair gives its two bodies (see PairBatch), 32 bytes: each body forms its
  /// torque r F_t itself, the same product the serial loop forms. A pair apart gives +0.0,
  /// which the serial loop adds too, so pass 2 adds every term, with no branch.
  struct PairResult {
    double fx, fy, tangential, normal;
  };
  template <bool kFriction>
  void evaluate(Particles& p, PairList& pairs, const ContactLaw& law, double dt, double worst,
                int threads);
  template <bool kFriction>
  void gather(Particles& p, int threads) const;
  void indexBodies(const PairList& pairs, std::size_t bodies);

  std::vector<PairResult> results_;
  std::vector<PairBlockStats> blocks_;
  /// entries_[body_start_[k] .. body_start_[k + 1]) are body k's pairs in increasing pair
  /// index, each as (pair << 1) | side, side 1 when k is the pair's second body.
  std::vector<std::uint32_t> body_start_, entries_;
  std::int64_t generation_ = -1;
  std::size_t indexed_pairs_ = 0, indexed_bodies_ = 0;
};

}  // namespace crater
