#include "core/threaded_pair_forces.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/pair_kernel.hpp"
#include "core/parallel_chunks.hpp"

namespace crater {
namespace {

// Bodies per chunk of the gather: a few microseconds of work, many chunks per thread.
constexpr std::size_t kBodyChunk = 1024;

}  // namespace

void ThreadedPairForces::indexBodies(const PairList& pairs, std::size_t bodies) {
  const std::size_t n = pairs.size();
  if (n >= (std::size_t{1} << 31)) throw std::length_error("ThreadedPairForces: over 2^31 pairs");
  // Counting sort of both ends of every pair by body; filling in pair order leaves each
  // body's entries in increasing pair index, the order the serial loop adds them in.
  body_start_.assign(bodies + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    ++body_start_[pairs.i[k] + 1];
    ++body_start_[pairs.j[k] + 1];
  }
  for (std::size_t b = 0; b < bodies; ++b) body_start_[b + 1] += body_start_[b];
  entries_.resize(2 * n);
  std::vector<std::uint32_t> fill(body_start_.begin(), body_start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k) {
    const auto pair = static_cast<std::uint32_t>(k << 1);
    entries_[fill[pairs.i[k]]++] = pair;
    entries_[fill[pairs.j[k]]++] = pair | 1u;
  }
  indexed_pairs_ = n;
  indexed_bodies_ = bodies;
}

template <bool kFriction>
void ThreadedPairForces::evaluate(Particles& particles, PairList& pairs, const ContactLaw& law,
                                  double dt, double worst_so_far, int threads) {
  const BodyArrays p(particles);
  const PairArrays q(pairs);
  const std::size_t n = pairs.size();
  PairResult* __restrict out = results_.data();
  PairBlockStats* __restrict blocks = blocks_.data();
  forEachChunk(threads, n, kPairBlock, [&](std::size_t block, std::size_t block_end, std::size_t c) {
    // The statistics exactly as the serial loop's block gathers them.
    PairBlockStats s;
    s.worst = worst_so_far;
    s.worst_pair = n;
    PairBatch batch;
    for (std::size_t begin = block; begin < block_end; begin += kPairBatch) {
      const std::size_t count = std::min(kPairBatch, block_end - begin);
      s.contacts += evaluatePairBatch<kFriction>(p, q, begin, count, law, dt, batch);
      addBatchStats(batch, begin, count, s);
      for (std::size_t k = 0; k < count; ++k) {
        out[begin + k] = {batch.fx[k], batch.fy[k], batch.tangential[k], batch.normal[k]};
      }
    }
    blocks[c] = s;
  });
}

template <bool kFriction>
void ThreadedPairForces::gather(Particles& particles, int threads) const {
  const std::uint32_t* __restrict start = body_start_.data();
  const std::uint32_t* __restrict entries = entries_.data();
  const PairResult* __restrict results = results_.data();
  const double* __restrict radius = particles.radius.data();
  double* __restrict fx = particles.fx.data();
  double* __restrict fy = particles.fy.data();
  double* __restrict torque = particles.torque.data();
  double* __restrict contact_force = particles.contact_force.data();
  forEachChunk(threads, indexed_bodies_, kBodyChunk, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t b = begin; b < end; ++b) {
      // Starts from the zero the serial path fills the arrays with.
      double sx = 0.0, sy = 0.0, st = 0.0, sc = 0.0;
      for (std::uint32_t q = start[b]; q < start[b + 1]; ++q) {
        const std::uint32_t e = entries[q];
        const PairResult& r = results[e >> 1];
        const std::uint32_t second = e & 1u;
        // b -= f is b + (-f) in IEEE arithmetic, and -1 * f = -f exactly.
        const double sign = second ? -1.0 : 1.0;
        sx += sign * r.fx;
        sy += sign * r.fy;
        if constexpr (kFriction) st += radius[b] * r.tangential;
        sc += r.normal;
      }
      fx[b] = sx;
      fy[b] = sy;
      torque[b] = st;
      contact_force[b] = sc;
    }
  });
}

void ThreadedPairForces::setForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                                   ForceStats& stats, std::int64_t list_generation, int threads) {
  const std::size_t n = pairs.size();
  if (list_generation != generation_ || n != indexed_pairs_ || p.size() != indexed_bodies_) {
    indexBodies(pairs, p.size());
    generation_ = list_generation;
  }
  results_.resize(n);
  blocks_.resize(chunkCount(n, kPairBlock));
  const double worst_so_far = stats.max_overlap_ratio;
  if (law.frictional()) {
    evaluate<true>(p, pairs, law, dt, worst_so_far, threads);
    gather<true>(p, threads);
  } else {
    evaluate<false>(p, pairs, law, dt, worst_so_far, threads);
    gather<false>(p, threads);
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
