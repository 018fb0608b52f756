#include "core/threaded_pair_forces.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <utility>

#include "core/parallel_chunks.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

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
  for (const auto& range : help_.results) {
    for (const std::unique_ptr<PairForces[]>& block : range) {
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
  // Speed of thread t = the blocks it computed (its range's, less what the other took, plus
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

namespace {

constexpr std::size_t kBatchesPerBlock = kPairBlock / kPairBatch;

/// Waits for a flag another thread of the team sets (which may be off its core).
template <class Ready>
void waitFor(const Ready& ready) {
  for (int spins = 0; !ready(); ++spins) {
    if (spins > 4096) std::this_thread::yield();
  }
}

}  // namespace

template <bool kFriction>
void ThreadedPairForces::evaluate(Particles& particles, PairList& pairs, const ContactLaw& law,
                                  double dt, double worst_so_far, bool sums_zero,
                                  const std::function<void(std::size_t, std::size_t)>& own_bodies) {
  const BodyArrays p(particles);
  const PairArrays q(pairs);
  const std::size_t n = pairs.size();
  const int team = team_;
  auto zeroShare = [&](int t) {
    // The zero the serial path fills the arrays with, on the thread's own bodies.
    const std::size_t from = body_border_[static_cast<std::size_t>(t)];
    const std::size_t to = body_border_[static_cast<std::size_t>(t) + 1];
    std::fill(p.sums + from, p.sums + to, ContactSums{});
  };
  // Two ranges: their last blocks are taken through the claims, so that the thread done
  // first can take the other's. The helper takes none below a range's help floor, so the
  // owner runs the blocks before it without a claim: an atomic a block waits for every
  // store before it to reach the cache, and the scatter's stores are many.
  const std::int64_t call = ++help_.call;
  auto helpFloor = [&](std::size_t r) {
    const std::size_t end = first_block_[r + 1];
    return end - std::clamp<std::size_t>((end - first_block_[r]) / kHelpShare, 1, kMaxHelpBlocks);
  };
  if (team == 2) {
    for (std::size_t t = 0; t < 2; ++t) help_.claims[t].reset(helpFloor(t), first_block_[t + 1]);
  }
  computed_.assign(static_cast<std::size_t>(team), 0);
  // The kernel and the statistics of block c, exactly as the serial loop's block gathers
  // them, each batch into `batch`, then use(begin, count, batch). The block's worst overlap
  // starts from `from`: the step's so far, or, down a range, the range's so far (then a
  // block that does not raise it repeats an earlier block's, which the ordered reduction in
  // setForces passes over, and only a batch that may raise it divides out its ratios).
  PairBlockStats step_so_far;
  step_so_far.worst = worst_so_far;
  step_so_far.worst_pair = n;
  auto runBlock = [&](const BodyArrays& bodies, std::size_t c, PairBatch& batch, auto&& use,
                      const PairBlockStats& from) {
    const std::size_t block = c * kPairBlock, block_end = std::min(n, block + kPairBlock);
    PairBlockStats s;
    s.worst = from.worst;
    s.worst_pair = from.worst_pair;
    for (std::size_t begin = block; begin < block_end; begin += kPairBatch) {
      const std::size_t count = std::min(kPairBatch, block_end - begin);
      s.contacts += evaluatePairBatch<kFriction>(bodies, q, begin, count, law, dt, batch);
      addBatchStats(batch, begin, count, s);
      use(begin, count, batch);
    }
    blocks_[c] = s;
  };
  auto windowOf = [&](std::size_t thread) {
    BodyArrays mine = p;
    mine.window = &windows_[thread];
    return mine;
  };
  // Range 1's kept additions are all written once its batches pass its shared limit: from
  // then on (or from its end) range 0's thread may add them, still after range 0's own.
  std::atomic<bool> range1_kept_all{false};
  // Range t on thread `thread`: its blocks in order, each added to the bodies as the serial
  // loop adds it, except what it keeps for later (bodies an earlier range touches).
  auto ownRange = [&](int t, std::size_t thread) {
    const auto r = static_cast<std::size_t>(t);
    std::vector<DeferredForce>& deferred = deferred_[r];
    deferred.clear();
    const BodyArrays mine = windowOf(thread);
    const std::int64_t limit = shared_limit_[r];
    bool kept_all = false;
    auto scatter = [&](std::size_t begin, std::size_t count, const auto& batch) {
      // Pairs are sorted by i < j: past the limit, every body of the batch is this range's.
      if (static_cast<std::int64_t>(q.i[begin]) > limit) {
        if (t == 1 && !kept_all) range1_kept_all.store(kept_all = true, std::memory_order_release);
        scatterBatch<kFriction>(p, q, begin, count, batch);
      } else {
        scatterBatchDeferring<kFriction>(p, q, begin, count, batch, static_cast<std::uint32_t>(limit), deferred);
      }
    };
    PairBatch batch;
    PairBlockStats so_far = step_so_far;
    const std::size_t end = first_block_[r + 1];
    std::size_t c = first_block_[r];
    // Counted here and stored once: the threads' counts share a cache line, and a store to
    // it every block would take the line from the other thread's cache every block.
    std::size_t computed = 0;
    if (team == 2) {
      // The front, block by block: first the blocks no helper takes, then through the
      // claims until it meets what the helper took.
      for (const std::size_t floor = helpFloor(r); c < floor; ++c, ++computed) {
        runBlock(mine, c, batch, scatter, so_far);
        so_far = blocks_[c];
      }
      for (; help_.claims[r].takeFront(c); ++computed) {
        runBlock(mine, c, batch, scatter, so_far);
        so_far = blocks_[c];
      }
      // The helper's blocks [c, end), in order, each once it has written them.
      for (; c < end; ++c) {
        const std::size_t slot = end - 1 - c;
        waitFor([&] { return help_.ready[r][slot].load(std::memory_order_acquire) == call; });
        const PairForces* results = help_.results[r][slot].get();
        const std::size_t block = c * kPairBlock, block_end = std::min(n, block + kPairBlock);
        std::size_t b = 0;
        for (std::size_t begin = block; begin < block_end; begin += kPairBatch, ++b) {
          scatter(begin, std::min(kPairBatch, block_end - begin), results[b]);
        }
      }
    } else {
      for (; c < end; ++c, ++computed) {
        runBlock(mine, c, batch, scatter, so_far);
        so_far = blocks_[c];
      }
    }
    computed_[thread] += computed;
    if (t == 1) range1_kept_all.store(true, std::memory_order_release);
  };
  // Thread `thread`, its own range done, computes range t's last blocks into the buffers.
  std::atomic<std::size_t> helped{0};
  auto helpRange = [&](int t, std::size_t thread) {
    const auto r = static_cast<std::size_t>(t);
    const std::size_t end = first_block_[r + 1];
    const BodyArrays mine = windowOf(thread);
    PairBatch batch;
    // The back block while it lies above the help floor.
    for (std::size_t c = 0; help_.claims[r].takeBack(c, helpFloor(r));) {
      const std::size_t slot = end - 1 - c;
      std::unique_ptr<PairForces[]>& results = help_.results[r][slot];
      if (!results) results = std::make_unique_for_overwrite<PairForces[]>(kBatchesPerBlock);
      PairForces* const out = results.get();
      const std::size_t first_pair = c * kPairBlock;
      runBlock(
          mine, c, batch,
          [&](std::size_t begin, std::size_t count, const PairBatch& done) {
            out[(begin - first_pair) / kPairBatch].copyFrom(done, count);
          },
          step_so_far);
      help_.ready[r][slot].store(call, std::memory_order_release);
      ++computed_[thread];
      helped.fetch_add(1, std::memory_order_relaxed);
    }
  };
  // Range t's bodies past its shared limit have all their additions once the range is
  // done (no other range touches them); its bodies up to the limit (the band) once its kept
  // additions are in.
  auto pastBand = [&](int t) {
    const auto r = static_cast<std::size_t>(t);
    const auto past = static_cast<std::size_t>(shared_limit_[r] + 1);
    return std::clamp(past, body_border_[r], body_border_[r + 1]);
  };
  auto ownBodies = [&](int t) {
    if (own_bodies) own_bodies(pastBand(t), body_border_[static_cast<std::size_t>(t) + 1]);
  };
  auto bandBodies = [&](int t) {
    if (own_bodies) own_bodies(body_border_[static_cast<std::size_t>(t)], pastBand(t));
  };
  for (BodyRecordWindow& window : windows_) window.invalidate();  // the bodies have moved
  // With two ranges on two threads, range 0's thread adds range 1's kept additions as soon
  // as both are ready, while range 1 goes on: no serial pass after the team. Otherwise (a
  // larger team, or fewer threads than ranges) they are added after it, range by range.
  bool kept_added = false;
#ifdef _OPENMP
#pragma omp parallel num_threads(team)
  {
    // Range t on thread t; should OpenMP give fewer threads (a thread limit), each takes
    // every got-th range, so that every range is done whatever the team.
    const int got = omp_get_num_threads();
    const int me = omp_get_thread_num();
    const auto thread = static_cast<std::size_t>(me);
    if (me == 0) threads_ran_ = got;
    if (!sums_zero) {
      for (int t = me; t < team; t += got) zeroShare(t);
#pragma omp barrier
    }
    const double start = omp_get_wtime();
    for (int t = me; t < team; t += got) ownRange(t, thread);
    for (int t = me; t < team; t += got) ownBodies(t);
    if (team == 2 && got == 2) {
      // Range 1's kept additions first if they are ready (they are, unless range 1's
      // thread is far behind): thread 0 is then done with them before it helps, and the
      // help evens out what they cost.
      if (me == 0 && range1_kept_all.load(std::memory_order_acquire)) {
        addDeferred<kFriction>(p, deferred_[1]);
        bandBodies(1);
        kept_added = true;
      }
      helpRange(1 - me, thread);
      seconds_[thread] = omp_get_wtime() - start;
      if (me == 0 && !kept_added) {
        waitFor([&] { return range1_kept_all.load(std::memory_order_acquire); });
        addDeferred<kFriction>(p, deferred_[1]);
        bandBodies(1);
        kept_added = true;
      }
    } else if (me < team) {
      seconds_[thread] = omp_get_wtime() - start;
    }
  }
#else
  threads_ran_ = 1;
  if (!sums_zero) {
    for (int t = 0; t < team; ++t) zeroShare(t);
  }
  for (int t = 0; t < team; ++t) ownRange(t, static_cast<std::size_t>(t));
  for (int t = 0; t < team; ++t) ownBodies(t);
#endif
  helped_ = helped.load(std::memory_order_relaxed);
  // What each range kept comes after every earlier range's additions: range by range.
  if (!kept_added) {
    for (int t = 1; t < team; ++t) addDeferred<kFriction>(p, deferred_[static_cast<std::size_t>(t)]);
    for (int t = 0; t < team; ++t) bandBodies(t);
  }
}

void ThreadedPairForces::setForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                                   ForceStats& stats, std::int64_t list_generation, int threads,
                                   bool sums_zero,
                                   const std::function<void(std::size_t, std::size_t)>& own_bodies) {
  const std::size_t n = pairs.size();
  const int team = static_cast<int>(std::clamp<std::size_t>(chunkCount(n, kPairBlock), 1,
                                                             static_cast<std::size_t>(std::max(threads, 1))));
  if (list_generation != generation_ || n != split_pairs_ || team != team_) {
    indexBlocks(pairs, team, p.size());
    generation_ = list_generation;
  } else if (team > 1) {
    rebalance(p.size());
  }
  blocks_.resize(chunkCount(n, kPairBlock));
  const double worst_so_far = stats.max_overlap_ratio;
  if (law.frictional()) {
    evaluate<true>(p, pairs, law, dt, worst_so_far, sums_zero, own_bodies);
  } else {
    evaluate<false>(p, pairs, law, dt, worst_so_far, sums_zero, own_bodies);
  }
  // The blocks in order, as the serial loop meets them.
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
