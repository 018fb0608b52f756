// The body-pair force loop on several threads, bit-identical to the serial one
// (force_loop.cpp) for any number of threads, without atomics or colouring. The pairs are
// split into one contiguous range per thread (whole blocks); each thread evaluates its
// range with the serial loop's kernel and adds the results to the bodies as the serial loop
// does, except for the bodies an earlier range also touches: those contributions are kept
// and added after the ranges, range by range, so every body still gets its contributions in
// pair order (pair_scatter.hpp). Pairs are sorted by (i, j), and an earlier range touches
// only bodies up to its largest j, so the kept contributions are the few of the bodies near
// the ranges' borders.
//
// The split follows the threads' speeds: on a shared machine one core may run slower than
// the other, and an equal split would keep the faster one waiting. Each call times every
// range and moves the borders towards equal times. Where the borders lie changes nothing in
// the results (the kept contributions restore the serial order for any split).
//
// The borders follow the speeds from step to step, but each step's time scatters on either
// thread, independently, by up to about 10 % on a shared machine. So with two threads a
// thread that has finished its range helps the other within the step: it takes the other
// range's blocks from its end, one at a time, and computes their kernel and statistics into
// a buffer; the range's owner adds them to the bodies, in pair order, when it reaches them.
// Who computes a pair changes nothing in its numbers, and the additions keep their order.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/contact_law.hpp"
#include "core/force_loop.hpp"
#include "core/pair_kernel.hpp"
#include "core/pair_list.hpp"
#include "core/pair_scatter.hpp"
#include "core/parallel_chunks.hpp"
#include "core/particles.hpp"

namespace crater {

class ThreadedPairForces {
 public:
  /// Sets p.sums of every body to what filling them with zero and calling addPairForces(p, pairs, ...) would give, bit for
  /// bit, and adds to `stats` what that call would add. `list_generation` changes whenever
  /// `pairs` is rebuilt (the neighbour search's build counter): the split is remade then.
  /// `sums_zero`: the sums are zero already (the pass over the bodies cleared them), so the
  /// fill is left out.
  /// `own_bodies(first, end)`, if set, is called for every body once, for runs [first, end)
  /// of one range's bodies (bodyBorders), as soon as the bodies' sums hold all their pairs'
  /// additions, and mostly on the thread of their range: to add more forces to them (the
  /// wall pairs') after the pairs', as a serial loop would. A range's bodies past what the
  /// ranges before it touch are handed over when its pairs are done; the others (the band
  /// at its start) once its kept additions are in, by the thread that adds those.
  void setForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                 ForceStats& stats, std::int64_t list_generation, int threads,
                 bool sums_zero = false,
                 const std::function<void(std::size_t, std::size_t)>& own_bodies = {});
  /// Where each thread's bodies begin (and, last, the number of bodies) at the latest call:
  /// the bodies of its pairs, so that a pass over the bodies split the same way finds them
  /// in the thread's cache. Empty before the first call.
  const std::vector<std::size_t>& bodyBorders() const { return body_border_; }
  /// Sets the threads' shares of the pairs (one per thread, normalised here) for the next
  /// call, which the measured speeds then move: any shares give the same bits (the tests
  /// check skewed ones).
  void setShares(std::vector<double> shares);
  /// Bytes the threads' record windows hold.
  std::size_t windowBytes() const;
  /// Bytes the help buffers hold (those allocated so far).
  std::size_t helpBytes() const;
  /// Blocks whose kernel a thread other than their range's owner computed at the latest
  /// call (0 unless two threads ran two ranges).
  std::size_t helpedBlocks() const { return helped_; }
  /// Threads that ran the ranges at the latest call: the team OpenMP gave (1 without
  /// OpenMP), at most one a block of pairs. Tests check it, so that a comparison of thread
  /// counts is known to have run threads.
  int threadsRan() const { return threads_ran_; }

  /// The most blocks of a range the other thread may compute in one call: a quarter of the
  /// range (an eighth leaves about a tenth of the steps unbalanced), and no more than this.
  /// Their results wait in buffers of 40 kB a block, allocated when first used: about 10
  /// bytes a pair at most.
  static constexpr std::size_t kMaxHelpBlocks = 64;
  static constexpr std::size_t kHelpShare = 4;

 private:
  template <bool kFriction>
  void evaluate(Particles& p, PairList& pairs, const ContactLaw& law, double dt, double worst,
                bool sums_zero, const std::function<void(std::size_t, std::size_t)>& own_bodies);
  /// The largest j of every block of the list (a new list, or a new team).
  void indexBlocks(const PairList& pairs, int team, std::size_t bodies);
  /// Borders of the ranges from the threads' weights, and what each range must keep.
  void placeBorders(std::size_t bodies);
  /// Moves the weights towards the speeds the last call measured.
  void rebalance(std::size_t bodies);

  std::vector<PairBlockStats> blocks_;
  /// Range t is blocks [first_block_[t], first_block_[t + 1]).
  std::vector<std::size_t> first_block_;
  /// The largest body the ranges before t touch (-1 for the first range): range t keeps its
  /// contributions to bodies up to it.
  std::vector<std::int64_t> shared_limit_;
  std::vector<std::vector<DeferredForce>> deferred_;
  /// What the two threads share within a call. Scratch: a copy starts afresh.
  struct HelpState {
    HelpState() = default;
    HelpState(const HelpState&) {}
    HelpState& operator=(const HelpState&) { return *this; }
    RangeClaims claims[2];  ///< per range, the blocks not yet taken
    /// Per range and slot (the range's last block is slot 0): the call whose results the
    /// slot's buffer holds.
    std::atomic<std::int64_t> ready[2][kMaxHelpBlocks] = {};
    std::unique_ptr<PairForces[]> results[2][kMaxHelpBlocks];  ///< a block's batches
    std::int64_t call = 0;
  };

  std::vector<BodyRecordWindow> windows_;  ///< each thread's records (pair_kernel.hpp)
  std::vector<std::uint32_t> block_max_j_;    ///< largest j of each block
  std::vector<std::uint32_t> block_first_i_;  ///< i of each block's first pair
  std::vector<std::size_t> body_border_;
  std::vector<double> weight_;   ///< share of the pairs each thread gets, summing to 1
  std::vector<double> seconds_;  ///< each thread's time at the last call [s]
  std::vector<std::size_t> computed_;  ///< blocks each thread computed at the last call
  HelpState help_;
  std::size_t helped_ = 0;
  std::int64_t generation_ = -1;
  std::size_t split_pairs_ = 0;
  int team_ = 0;
  int threads_ran_ = 0;
};

}  // namespace crater
