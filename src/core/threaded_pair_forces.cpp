#include "core/threaded_pair_forces.hpp"

#include <algorithm>

#include "core/parallel_chunks.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace crater {

void ThreadedPairForces::split(const PairList& pairs, int team) {
  const std::size_t n = pairs.size();
  const std::size_t blocks = chunkCount(n, kPairBlock);
  first_block_.resize(static_cast<std::size_t>(team) + 1);
  shared_limit_.assign(static_cast<std::size_t>(team), -1);
  // Equal shares of blocks, so of pairs: the branch-free kernel costs the same per pair.
  for (int t = 0; t <= team; ++t) first_block_[t] = blocks * static_cast<std::size_t>(t) / static_cast<std::size_t>(team);
  std::int64_t largest = -1;
  std::size_t k = 0;
  for (int t = 1; t < team; ++t) {
    const std::size_t end = std::min(n, first_block_[t] * kPairBlock);
    for (; k < end; ++k) largest = std::max<std::int64_t>(largest, pairs.j[k]);
    shared_limit_[t] = largest;
  }
  deferred_.resize(static_cast<std::size_t>(team));
  team_ = team;
  split_pairs_ = n;
}

template <bool kFriction>
void ThreadedPairForces::evaluate(Particles& particles, PairList& pairs, const ContactLaw& law,
                                  double dt, double worst_so_far, bool clear_torque) {
  const BodyArrays p(particles);
  const PairArrays q(pairs);
  const std::size_t n = pairs.size(), bodies = particles.size();
  const int team = team_;
  auto zeroShare = [&](int t) {
    const auto share = [&](std::size_t total, int u) {
      return total * static_cast<std::size_t>(u) / static_cast<std::size_t>(team);
    };
    // The zero the serial path fills the arrays with, a share of the bodies per thread.
    std::fill(p.fx + share(bodies, t), p.fx + share(bodies, t + 1), 0.0);
    std::fill(p.fy + share(bodies, t), p.fy + share(bodies, t + 1), 0.0);
    std::fill(p.contact_force + share(bodies, t), p.contact_force + share(bodies, t + 1), 0.0);
    if (clear_torque) std::fill(p.torque + share(bodies, t), p.torque + share(bodies, t + 1), 0.0);
  };
  auto pairsOf = [&](int t) {
    std::vector<DeferredForce>& deferred = deferred_[static_cast<std::size_t>(t)];
    deferred.clear();
    const std::int64_t limit = shared_limit_[static_cast<std::size_t>(t)];
    PairBatch batch;
    for (std::size_t c = first_block_[t]; c < first_block_[t + 1]; ++c) {
      const std::size_t block = c * kPairBlock, block_end = std::min(n, block + kPairBlock);
      // The statistics exactly as the serial loop's block gathers them.
      PairBlockStats s;
      s.worst = worst_so_far;
      s.worst_pair = n;
      for (std::size_t begin = block; begin < block_end; begin += kPairBatch) {
        const std::size_t count = std::min(kPairBatch, block_end - begin);
        s.contacts += evaluatePairBatch<kFriction>(p, q, begin, count, law, dt, batch);
        addBatchStats(batch, begin, count, s);
        // Pairs are sorted by i < j: past the limit, every body of the batch is this range's.
        if (static_cast<std::int64_t>(q.i[begin]) > limit) {
          scatterBatch<kFriction>(p, q, begin, count, batch);
        } else {
          scatterBatchDeferring<kFriction>(p, q, begin, count, batch,
                                           static_cast<std::uint32_t>(limit), deferred);
        }
      }
      blocks_[c] = s;
    }
  };
#ifdef _OPENMP
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num();
    zeroShare(t);
#pragma omp barrier
    pairsOf(t);
  }
#else
  for (int t = 0; t < team; ++t) zeroShare(t);
  for (int t = 0; t < team; ++t) pairsOf(t);
#endif
  // What each range kept comes after every earlier range's additions: range by range.
  for (int t = 1; t < team; ++t) addDeferred<kFriction>(p, deferred_[static_cast<std::size_t>(t)]);
}

void ThreadedPairForces::setForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                                   ForceStats& stats, std::int64_t list_generation, int threads,
                                   bool clear_torque) {
  const std::size_t n = pairs.size();
  const int team = static_cast<int>(std::clamp<std::size_t>(chunkCount(n, kPairBlock), 1,
                                                             static_cast<std::size_t>(std::max(threads, 1))));
  if (list_generation != generation_ || n != split_pairs_ || team != team_) {
    split(pairs, team);
    generation_ = list_generation;
  }
  blocks_.resize(chunkCount(n, kPairBlock));
  const double worst_so_far = stats.max_overlap_ratio;
  if (law.frictional()) {
    evaluate<true>(p, pairs, law, dt, worst_so_far, clear_torque);
  } else {
    evaluate<false>(p, pairs, law, dt, worst_so_far, clear_torque);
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
