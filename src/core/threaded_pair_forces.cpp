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
  // Speed of thread t = its pairs / its time; the new weights are the speeds' shares,
  // mixed with the old ones so that one slow step (a time slice lost) moves little.
  // The speeds replace the times in seconds_ (the next call times anew): no allocation a step.
  const std::size_t blocks = block_max_j_.size();
  for (double s : seconds_) {
    if (!(s > 0.0)) return;
  }
  double total = 0.0;
  for (std::size_t t = 0; t < weight_.size(); ++t) {
    const double share = static_cast<double>(first_block_[t + 1] - first_block_[t]) / static_cast<double>(blocks);
    seconds_[t] = share / seconds_[t];
    total += seconds_[t];
  }
  constexpr double kMix = 0.2;
  for (std::size_t t = 0; t < weight_.size(); ++t) {
    weight_[t] = (1.0 - kMix) * weight_[t] + kMix * seconds_[t] / total;
  }
  placeBorders(bodies);
}

template <bool kFriction>
void ThreadedPairForces::evaluate(Particles& particles, PairList& pairs, const ContactLaw& law,
                                  double dt, double worst_so_far, bool sums_zero) {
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
  // Range 1's kept additions are all written once its batches pass its shared limit: from
  // then on (or from its end) range 0's thread may add them, still after range 0's own.
  std::atomic<bool> range1_kept_all{false};
  auto pairsOf = [&](int t) {
    std::vector<DeferredForce>& deferred = deferred_[static_cast<std::size_t>(t)];
    deferred.clear();
    BodyRecordWindow& window = windows_[static_cast<std::size_t>(t)];
    window.invalidate();  // the bodies have moved
    BodyArrays mine = p;
    mine.window = &window;
    const std::int64_t limit = shared_limit_[static_cast<std::size_t>(t)];
    PairBatch batch;
    bool kept_all = false;
    for (std::size_t c = first_block_[t]; c < first_block_[t + 1]; ++c) {
      const std::size_t block = c * kPairBlock, block_end = std::min(n, block + kPairBlock);
      // The statistics exactly as the serial loop's block gathers them.
      PairBlockStats s;
      s.worst = worst_so_far;
      s.worst_pair = n;
      for (std::size_t begin = block; begin < block_end; begin += kPairBatch) {
        const std::size_t count = std::min(kPairBatch, block_end - begin);
        s.contacts += evaluatePairBatch<kFriction>(mine, q, begin, count, law, dt, batch);
        addBatchStats(batch, begin, count, s);
        // Pairs are sorted by i < j: past the limit, every body of the batch is this range's.
        if (static_cast<std::int64_t>(q.i[begin]) > limit) {
          if (t == 1 && !kept_all) range1_kept_all.store(kept_all = true, std::memory_order_release);
          scatterBatch<kFriction>(p, q, begin, count, batch);
        } else {
          scatterBatchDeferring<kFriction>(p, q, begin, count, batch,
                                           static_cast<std::uint32_t>(limit), deferred);
        }
      }
      blocks_[c] = s;
    }
    if (t == 1) range1_kept_all.store(true, std::memory_order_release);
  };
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
    if (!sums_zero) {
      for (int t = omp_get_thread_num(); t < team; t += got) zeroShare(t);
#pragma omp barrier
    }
    const bool two_on_two = team == 2 && got == 2;
    for (int t = omp_get_thread_num(); t < team; t += got) {
      const double start = omp_get_wtime();
      pairsOf(t);
      if (two_on_two && t == 0) {
        for (int spins = 0; !range1_kept_all.load(std::memory_order_acquire); ++spins) {
          if (spins > 4096) std::this_thread::yield();  // range 1's thread may be off its core
        }
        addDeferred<kFriction>(p, deferred_[1]);
        kept_added = true;
      }
      seconds_[static_cast<std::size_t>(t)] = omp_get_wtime() - start;
    }
  }
#else
  if (!sums_zero) {
    for (int t = 0; t < team; ++t) zeroShare(t);
  }
  for (int t = 0; t < team; ++t) pairsOf(t);
#endif
  // What each range kept comes after every earlier range's additions: range by range.
  if (!kept_added) {
    for (int t = 1; t < team; ++t) addDeferred<kFriction>(p, deferred_[static_cast<std::size_t>(t)]);
  }
}

void ThreadedPairForces::setForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                                   ForceStats& stats, std::int64_t list_generation, int threads,
                                   bool sums_zero) {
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
    evaluate<true>(p, pairs, law, dt, worst_so_far, sums_zero);
  } else {
    evaluate<false>(p, pairs, law, dt, worst_so_far, sums_zero);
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
