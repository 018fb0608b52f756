// The pair-forces stage of the step: the body-pair loop run by a team of N workers, with
// N = 1 the serial case, the same bits for any N (force_loop.cpp's loop is the reference),
// without atomics on the bodies or colouring.
//
// The pairs, sorted by (i, j), are split into one contiguous range of whole blocks per
// worker. Each worker evaluates its range with the serial loop's kernel and adds the
// results to the bodies as the serial loop does, except for the bodies an earlier range also
// touches (up to the earlier ranges' largest j: the band at the range's start): those
// contributions are kept and added after the earlier ranges, range after range, so every
// body still gets its contributions in pair order (pair_scatter.hpp). Worker 0 adds them as
// soon as each range and the one before it allow, while the others go on.
//
// A worker done with its range claims the last blocks of the others' (block claiming: a
// range's owner takes its blocks from the front, a helper from the back, each block goes to
// exactly one of them), computes their kernel and statistics into a buffer, and the owner
// adds them to the bodies, in pair order, when it reaches them. Who computes a pair changes
// nothing in its numbers, and the additions keep their order.
//
// The split follows the workers' speeds: each call times every worker and moves the borders
// towards equal times. Where the borders lie changes nothing in the results.
//
// The statistics are kept per block and summed in block order afterwards (kPairBlock), so
// the order of the floating-point sums does not depend on N either.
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
  /// Sets p.sums of every body to what filling them with zero and calling addPairForces(p,
  /// pairs, ...) would give, bit for bit, and adds to `stats` what that call would add.
  /// `list_generation` changes whenever `pairs` is rebuilt (the neighbour search's build
  /// counter): the split is remade then. `workers`: the team's size (1: the serial loop).
  /// `sums_zero`: the sums are zero already (the pass over the bodies cleared them), so the
  /// fill is left out.
  /// `own_bodies(first, end)`, if set, is called for every body once, for runs [first, end)
  /// of one range's bodies (bodyBorders), as soon as the bodies' sums hold all their pairs'
  /// additions, and mostly on the worker of their range: to add more forces to them (the
  /// wall pairs') after the pairs', as a serial loop would. A range's bodies past what the
  /// ranges before it touch are handed over when its pairs are done; the others (the band
  /// at its start) once its kept additions are in, by worker 0, which adds those.
  void setForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                 ForceStats& stats, std::int64_t list_generation, int workers,
                 bool sums_zero = false,
                 const std::function<void(std::size_t, std::size_t)>& own_bodies = {});
  /// Where each worker's bodies begin (and, last, the number of bodies) at the latest call:
  /// the bodies of its pairs, so that a pass over the bodies split the same way finds them
  /// in the worker's cache. Empty before the first call.
  const std::vector<std::size_t>& bodyBorders() const { return body_border_; }
  /// Sets the workers' shares of the pairs (one per worker, normalised here) for the next
  /// call, which the measured speeds then move: any shares give the same bits (the tests
  /// check skewed ones).
  void setShares(std::vector<double> shares);
  /// Bytes the workers' record windows hold.
  std::size_t windowBytes() const;
  /// Bytes the help buffers hold (those allocated so far).
  std::size_t helpBytes() const;
  /// Blocks whose kernel a worker other than their range's owner computed at the latest
  /// call.
  std::size_t helpedBlocks() const { return helped_; }
  /// Threads that ran the ranges at the latest call: the team OpenMP gave (1 without
  /// OpenMP), at most one a block of pairs. Tests check it, so that a comparison of thread
  /// counts is known to have run threads.
  int threadsRan() const { return threads_ran_; }

  /// The most blocks of a range the other workers may compute in one call: a quarter of the
  /// range (an eighth leaves about a tenth of the steps unbalanced on two workers), and no
  /// more than this. Their results wait in buffers of 40 kB a block, allocated when first
  /// used: about 10 bytes a pair at most.
  static constexpr std::size_t kMaxHelpBlocks = 64;
  static constexpr std::size_t kHelpShare = 4;

 private:
  template <bool kFriction>
  class Call;  // one call's work, worker by worker (threaded_pair_forces.cpp)

  /// What the workers share about one range within a call. Scratch: a copy starts afresh.
  struct RangeSync {
    RangeClaims claims;  ///< the range's claimable blocks not yet taken
    std::atomic<bool> kept_all{false};  ///< its kept additions are all written
    std::atomic<bool> done{false};      ///< its own additions are all in
    /// Per slot (the range's last block is slot 0): the call whose results the slot's
    /// buffer holds.
    std::atomic<std::int64_t> ready[kMaxHelpBlocks] = {};
    std::unique_ptr<PairForces[]> results[kMaxHelpBlocks];  ///< a block's batches
  };
  struct Sync {
    Sync() = default;
    Sync(const Sync&) {}
    Sync& operator=(const Sync&) { return *this; }
    std::unique_ptr<RangeSync[]> ranges;
    std::size_t size = 0;
    std::int64_t call = 0;
  };

  /// The largest j of every block of the list (a new list, or a new team).
  void indexBlocks(const PairList& pairs, int team, std::size_t bodies);
  /// Borders of the ranges from the workers' weights, and what each range must keep.
  void placeBorders(std::size_t bodies);
  /// Moves the weights towards the speeds the last call measured.
  void rebalance(std::size_t bodies);
  /// The first block of range r that other workers may claim (its end: none).
  std::size_t helpFloor(std::size_t r) const;

  std::vector<PairBlockStats> blocks_;
  /// Range t is blocks [first_block_[t], first_block_[t + 1]).
  std::vector<std::size_t> first_block_;
  /// The largest body the ranges before t touch (-1 for the first range): range t keeps its
  /// contributions to bodies up to it.
  std::vector<std::int64_t> shared_limit_;
  std::vector<std::vector<DeferredForce>> deferred_;
  std::vector<BodyRecordWindow> windows_;  ///< each worker's records (pair_kernel.hpp)
  std::vector<std::uint32_t> block_max_j_;    ///< largest j of each block
  std::vector<std::uint32_t> block_first_i_;  ///< i of each block's first pair
  std::vector<std::size_t> body_border_;
  std::vector<double> weight_;   ///< share of the pairs each worker gets, summing to 1
  std::vector<double> seconds_;  ///< each worker's time at the last call [s]
  std::vector<std::size_t> computed_;  ///< blocks each worker computed at the last call
  Sync sync_;
  std::size_t helped_ = 0;
  std::int64_t generation_ = -1;
  std::size_t split_pairs_ = 0;
  int team_ = 0;
  int threads_ran_ = 0;
};

}  // namespace crater
