#include "core/threaded_pair_forces.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <utility>

#include "core/parallel_chunks.hpp"

namespace crater {

void ThreadedPairForces::indexBlocks(const PairList& pairs, int team, std::size_t bodies) {
  const std::size_t n = pairs.size();
  const std::size_t blocks = chunkCount(n, kPairBlock);
  block_max_j_.resize(blocks);
  block_first_i_.resize(blocks);
  // Each block's first i and largest j, a block a task (run after every list change).
  const std::uint32_t* const pi = pairs.i.data();
  const std::uint32_t* const pj = pairs.j.data();
  forEachChunk(team, blocks, std::max<std::size_t>(1, chunkCount(blocks, static_cast<std::size_t>(team))),
               [&](std::size_t begin, std::size_t end, std::size_t) {
                 for (std::size_t c = begin; c < end; ++c) {
                   std::uint32_t top = 0;
                   for (std::size_t k = c * kPairBlock, last = std::min(n, k + kPairBlock); k < last; ++k) {
                     top = std::max(top, pj[k]);
                   }
                   block_max_j_[c] = top;
                   block_first_i_[c] = pi[c * kPairBlock];
                 }
               });
  if (weight_.size() != static_cast<std::size_t>(team)) weight_.assign(static_cast<std::size_t>(team), 1.0 / team);
  seconds_.assign(static_cast<std::size_t>(team), 0.0);
  deferred_.resize(static_cast<std::size_t>(team));
  windows_.resize(static_cast<std::size_t>(team));
  team_ = team;
  split_pairs_ = n;
  placeBorders(bodies);
}

std::size_t ThreadedPairForces::windowBytes() const {
  std::size_t bytes = 0;
  for (const BodyRecordWindow& w : windows_) bytes += w.bytes();
  return bytes;
}

std::size_t ThreadedPairForces::helpBytes() const {
  std::size_t bytes = 0;
  for (std::size_t r = 0; r < sync_.size; ++r) {
    for (const std::unique_ptr<PairForces[]>& block : sync_.ranges[r].results) {
      if (block) bytes += kPairBlock / kPairBatch * sizeof(PairForces);
    }
  }
  return bytes;
}

void ThreadedPairForces::setShares(std::vector<double> shares) {
  double total = 0.0;
  for (double w : shares) total += w;
  for (double& w : shares) w /= total;
  weight_ = std::move(shares);
  generation_ = -1;  // place the borders anew at the next call
}

void ThreadedPairForces::placeBorders(std::size_t bodies) {
  const std::size_t blocks = block_max_j_.size();
  const auto team = static_cast<std::size_t>(team_);
  first_block_.assign(team + 1, blocks);
  first_block_[0] = 0;
  double cumulative = 0.0;
  for (std::size_t t = 1; t < team; ++t) {
    cumulative += weight_[t - 1];
    // At least one block a range (the team has no more threads than blocks).
    const auto border = static_cast<std::size_t>(cumulative * static_cast<double>(blocks) + 0.5);
    first_block_[t] = std::clamp(border, first_block_[t - 1] + 1, blocks - (team - t));
  }
  shared_limit_.assign(team, -1);
  std::int64_t largest = -1;
  std::size_t c = 0;
  for (std::size_t t = 1; t < team; ++t) {
    for (; c < first_block_[t]; ++c) largest = std::max<std::int64_t>(largest, block_max_j_[c]);
    shared_limit_[t] = largest;
  }
  body_border_.assign(team + 1, bodies);
  body_border_[0] = 0;
  for (std::size_t t = 1; t < team; ++t) {
    body_border_[t] = first_block_[t] < blocks ? block_first_i_[first_block_[t]] : bodies;
  }
}

void ThreadedPairForces::rebalance(std::size_t bodies) {
  // Speed of worker t = the blocks it computed (its range's, less what others took, plus
  // what it took) / its time; the new weights are the speeds' shares, mixed with the old
  // ones so that one slow step (a time slice lost) moves little.
  // The speeds replace the times in seconds_ (the next call times anew): no allocation a step.
  const std::size_t blocks = block_max_j_.size();
  for (double s : seconds_) {
    if (!(s > 0.0)) return;
  }
  double total = 0.0;
  for (std::size_t t = 0; t < weight_.size(); ++t) {
    const double share = static_cast<double>(computed_[t]) / static_cast<double>(blocks);
    seconds_[t] = share / seconds_[t];
    total += seconds_[t];
  }
  constexpr double kMix = 0.2;
  for (std::size_t t = 0; t < weight_.size(); ++t) {
    weight_[t] = (1.0 - kMix) * weight_[t] + kMix * seconds_[t] / total;
  }
  placeBorders(bodies);
}

std::size_t ThreadedPairForces::helpFloor(std::size_t r) const {
  const std::size_t end = first_block_[r + 1];
  if (team_ == 1) return end;  // no other worker to help
  return end - std::clamp<std::size_t>((end - first_block_[r]) / kHelpShare, 1, kMaxHelpBlocks);
}

namespace {

constexpr std::size_t kBatchesPerBlock = kPairBlock / kPairBatch;

/// Waits for a flag another worker sets (which may be off its core).
template <class Ready>
void waitFor(const Ready& ready) {
  for (int spins = 0; !ready(); ++spins) {
    if (spins > 4096) std::this_thread::yield();
  }
}

double secondsNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

/// One call's work. work(me, got) is worker me's part of a team of `got`: its own ranges
/// (every got-th, should the team be smaller than the ranges), then blocks claimed from the
/// others' backs; worker 0 also adds the ranges' kept additions in range order, between the
/// blocks it helps with, and waits for the last of them. Only an owner waiting for a block
/// a helper has claimed, and worker 0 at the end, ever wait: neither waits for a worker
/// that waits, so a team of any size, on any number of cores, finishes.
template <bool kFriction>
class ThreadedPairForces::Call {
 public:
  Call(ThreadedPairForces& self, Particles& particles, PairList& pairs, const ContactLaw& law, double dt,
       double worst_so_far, const std::function<void(std::size_t, std::size_t)>& own_bodies)
      : s_(self), p_(particles), bodies_(particles), q_(pairs), law_(law), dt_(dt), n_(pairs.size()), own_bodies_(own_bodies),
        call_(self.sync_.call) {
    step_so_far_.worst = worst_so_far;
    step_so_far_.worst_pair = n_;
  }

  void work(int me, int got) {
    const auto worker = static_cast<std::size_t>(me);
    const auto team = static_cast<std::size_t>(s_.team_);
    if (me == 0) s_.threads_ran_ = got;
    const double start = secondsNow();
    for (std::size_t r = worker; r < team; r += static_cast<std::size_t>(got)) ownRange(r, worker);
    do {
      if (me == 0) {
        while (addNextKept()) {
        }
      }
    } while (helpOnce(worker));
    s_.seconds_[worker] = secondsNow() - start;
    if (me == 0) {
      while (next_kept_ < team) waitFor([&] { return addNextKept(); });
    }
  }

  std::size_t helped() const { return helped_.load(std::memory_order_relaxed); }

 private:
  RangeSync& sync(std::size_t r) { return s_.sync_.ranges[r]; }

  /// The kernel and the statistics of block c, exactly as the serial loop's block gathers
  /// them, each batch into `batch`, then use(begin, count, batch). The block's worst overlap
  /// starts from `from`: the step's so far, or, down a range, the range's so far (then a
  /// block that does not raise it repeats an earlier block's, which the ordered reduction in
  /// setForces passes over, and only a batch that may raise it divides out its ratios).
  template <class Use>
  void runBlock(const BodyArrays& bodies, std::size_t c, PairBatch& batch, const Use& use,
                const PairBlockStats& from) {
    const std::size_t block = c * kPairBlock, block_end = std::min(n_, block + kPairBlock);
    PairBlockStats s;
    s.worst = from.worst;
    s.worst_pair = from.worst_pair;
    for (std::size_t begin = block; begin < block_end; begin += kPairBatch) {
      const std::size_t count = std::min(kPairBatch, block_end - begin);
      s.contacts += evaluatePairBatch<kFriction>(bodies, q_, begin, count, law_, dt_, batch);
      addBatchStats(batch, begin, count, s);
      use(begin, count, batch);
    }
    s_.blocks_[c] = s;
  }

  /// Range r on `worker`: its blocks in order, each added to the bodies as the serial loop
  /// adds it, except what it keeps for later (bodies an earlier range touches). The blocks
  /// below the help floor go without a claim: an atomic a block waits for every store
  /// before it to reach the cache, and the scatter's stores are many. Then its bodies past
  /// the band are handed over.
  void ownRange(std::size_t r, std::size_t worker) {
    std::vector<DeferredForce>& deferred = s_.deferred_[r];
    deferred.clear();
    RangeSync& range = sync(r);
    const BodyArrays mine(p_, &s_.windows_[worker]);
    const std::int64_t limit = s_.shared_limit_[r];
    bool kept_all = false;
    auto scatter = [&](std::size_t begin, std::size_t count, const auto& batch) {
      // Pairs are sorted by i < j: past the limit, every body of the batch is this range's.
      if (static_cast<std::int64_t>(q_.i[begin]) > limit) {
        if (!kept_all) range.kept_all.store(kept_all = true, std::memory_order_release);
        scatterBatch<kFriction>(bodies_, q_, begin, count, batch);
      } else {
        scatterBatchDeferring<kFriction>(bodies_, q_, begin, count, batch, static_cast<std::uint32_t>(limit), deferred);
      }
    };
    PairBatch batch;
    PairBlockStats so_far = step_so_far_;
    const std::size_t end = s_.first_block_[r + 1];
    std::size_t c = s_.first_block_[r];
    // Counted here and stored once: the workers' counts share a cache line.
    std::size_t computed = 0;
    for (const std::size_t floor = s_.helpFloor(r); c < floor; ++c, ++computed) {
      runBlock(mine, c, batch, scatter, so_far);
      so_far = s_.blocks_[c];
    }
    for (; range.claims.takeFront(c); ++computed) {
      runBlock(mine, c, batch, scatter, so_far);
      so_far = s_.blocks_[c];
    }
    // The helpers' blocks [c, end), in order, each once it has been written.
    for (; c < end; ++c) {
      const std::size_t slot = end - 1 - c;
      waitFor([&] { return range.ready[slot].load(std::memory_order_acquire) == call_; });
      const PairForces* results = range.results[slot].get();
      const std::size_t block = c * kPairBlock, block_end = std::min(n_, block + kPairBlock);
      std::size_t b = 0;
      for (std::size_t begin = block; begin < block_end; begin += kPairBatch, ++b) {
        scatter(begin, std::min(kPairBatch, block_end - begin), results[b]);
      }
    }
    s_.computed_[worker] += computed;
    range.kept_all.store(true, std::memory_order_release);
    range.done.store(true, std::memory_order_release);
    handOver(pastBand(r), s_.body_border_[r + 1]);
  }

  /// One block claimed from the back of another range, its kernel computed into the range's
  /// buffer; false when no range has a claimable block left.
  bool helpOnce(std::size_t worker) {
    const auto team = static_cast<std::size_t>(s_.team_);
    for (std::size_t k = 1; k < team; ++k) {
      const std::size_t r = (worker + k) % team;
      RangeSync& range = sync(r);
      std::size_t c = 0;
      if (!range.claims.takeBack(c, s_.helpFloor(r))) continue;
      const std::size_t slot = s_.first_block_[r + 1] - 1 - c;
      std::unique_ptr<PairForces[]>& results = range.results[slot];
      if (!results) results = std::make_unique_for_overwrite<PairForces[]>(kBatchesPerBlock);
      PairForces* const out = results.get();
      const std::size_t first_pair = c * kPairBlock;
      BodyArrays mine(p_, &s_.windows_[worker]);
      PairBatch batch;
      runBlock(
          mine, c, batch,
          [&](std::size_t begin, std::size_t count, const PairBatch& done) {
            out[(begin - first_pair) / kPairBatch].copyFrom(done, count);
          },
          step_so_far_);
      range.ready[slot].store(call_, std::memory_order_release);
      ++s_.computed_[worker];
      helped_.fetch_add(1, std::memory_order_relaxed);
      return true;
    }
    return false;
  }

  /// Worker 0: the next range's kept additions and its band's hand-over, once the range
  /// before it is done (its additions, and through it every earlier range's, are in) and the
  /// range's own are all written; false if they must wait (or none are left).
  bool addNextKept() {
    const std::size_t t = next_kept_;
    if (t >= static_cast<std::size_t>(s_.team_)) return false;
    if (t > 0) {
      if (!sync(t - 1).done.load(std::memory_order_acquire)) return false;
      if (!sync(t).kept_all.load(std::memory_order_acquire)) return false;
      addDeferred<kFriction>(bodies_, s_.deferred_[t]);
    }
    handOver(s_.body_border_[t], pastBand(t));
    ++next_kept_;
    return true;
  }

  /// Range r's bodies past its shared limit have all their additions once the range is
  /// done (no other range touches them); its bodies up to the limit (the band) once its kept
  /// additions are in.
  std::size_t pastBand(std::size_t r) const {
    const auto past = static_cast<std::size_t>(s_.shared_limit_[r] + 1);
    return std::clamp(past, s_.body_border_[r], s_.body_border_[r + 1]);
  }
  void handOver(std::size_t first, std::size_t end) {
    if (own_bodies_ && first < end) own_bodies_(first, end);
  }

  ThreadedPairForces& s_;
  Particles& p_;
  const BodyArrays bodies_;  ///< the arrays themselves, for the additions
  const PairArrays q_;
  const ContactLaw& law_;
  const double dt_;
  const std::size_t n_;
  const std::function<void(std::size_t, std::size_t)>& own_bodies_;
  const std::int64_t call_;
  PairBlockStats step_so_far_;
  std::size_t next_kept_ = 0;  ///< worker 0's: the range whose kept additions come next
  std::atomic<std::size_t> helped_{0};
};

void ThreadedPairForces::setForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                                   ForceStats& stats, std::int64_t list_generation, int workers,
                                   bool sums_zero,
                                   const std::function<void(std::size_t, std::size_t)>& own_bodies) {
  const std::size_t n = pairs.size();
  const int team = static_cast<int>(std::clamp<std::size_t>(chunkCount(n, kPairBlock), 1,
                                                             static_cast<std::size_t>(std::max(workers, 1))));
  if (list_generation != generation_ || n != split_pairs_ || team != team_) {
    indexBlocks(pairs, team, p.size());
    generation_ = list_generation;
  } else if (team > 1) {
    rebalance(p.size());
  }
  blocks_.resize(chunkCount(n, kPairBlock));
  if (!sums_zero) std::fill(p.sums.begin(), p.sums.end(), ContactSums{});
  const auto ranges = static_cast<std::size_t>(team);
  if (sync_.size != ranges) {
    sync_.ranges = std::make_unique<RangeSync[]>(ranges);
    sync_.size = ranges;
  }
  ++sync_.call;
  for (std::size_t r = 0; r < ranges; ++r) {
    RangeSync& range = sync_.ranges[r];
    range.claims.reset(helpFloor(r), first_block_[r + 1]);
    range.kept_all.store(false, std::memory_order_relaxed);
    range.done.store(false, std::memory_order_relaxed);
  }
  computed_.assign(ranges, 0);
  std::fill(seconds_.begin(), seconds_.end(), 0.0);  // a worker OpenMP did not give stays 0
  for (BodyRecordWindow& window : windows_) window.invalidate();  // the bodies have moved
  auto run = [&](auto& call) {
    runTeam(team, [&](int me, int got) { call.work(me, got); });
    helped_ = call.helped();
  };
  if (law.frictional()) {
    Call<true> call(*this, p, pairs, law, dt, stats.max_overlap_ratio, own_bodies);
    run(call);
  } else {
    Call<false> call(*this, p, pairs, law, dt, stats.max_overlap_ratio, own_bodies);
    run(call);
  }
  // The blocks in order, as the serial loop meets them.
  const double worst_so_far = stats.max_overlap_ratio;
  double normal_dissipation = 0.0, slip_dissipation = 0.0, worst = worst_so_far;
  std::size_t worst_pair = n;
  for (const PairBlockStats& s : blocks_) {
    normal_dissipation += s.normal_dissipation;
    slip_dissipation += s.slip_dissipation;
    stats.contacts += s.contacts;
    if (s.worst_pair < n && s.worst > worst) {
      worst = s.worst;
      worst_pair = s.worst_pair;
    }
  }
  stats.normal_dissipation += normal_dissipation;
  stats.slip_dissipation += slip_dissipation;
  if (worst_pair < n) stats.note(worst, pairs.i[worst_pair], pairs.j[worst_pair]);
}

}  // namespace crater
