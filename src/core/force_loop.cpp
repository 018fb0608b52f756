#include "core/force_loop.hpp"

#include <algorithm>
#include <cmath>

#include "core/material_table.hpp"
#include "core/pair_kernel.hpp"
#include "core/pair_scatter.hpp"

namespace crater {
namespace {

// Frictionless scenes take the kFriction = false instance: no tangential work at all.
template <bool kFriction>
void pairLoop(Particles& particles, PairList& pairs, const ContactLaw& law, double dt,
              ForceStats& stats) {
  const BodyArrays p(particles);
  const PairArrays q(pairs);
  const std::size_t n = pairs.size();
  PairBatch batch;
  double normal_dissipation = 0.0, slip_dissipation = 0.0;
  PairBlockStats worst;
  worst.worst = stats.max_overlap_ratio;
  worst.worst_pair = n;
  for (std::size_t block = 0; block < n; block += kPairBlock) {
    const std::size_t block_end = std::min(n, block + kPairBlock);
    PairBlockStats s;
    s.worst = worst.worst;
    s.worst_pair = worst.worst_pair;
    for (std::size_t begin = block; begin < block_end; begin += kPairBatch) {
      const std::size_t count = std::min(kPairBatch, block_end - begin);
      s.contacts += evaluatePairBatch<kFriction>(p, q, begin, count, law, dt, batch);
      addBatchStats(batch, begin, count, s);
      scatterBatch<kFriction>(p, q, begin, count, batch);
    }
    normal_dissipation += s.normal_dissipation;
    slip_dissipation += s.slip_dissipation;
    stats.contacts += s.contacts;
    worst.worst = s.worst;
    worst.worst_pair = s.worst_pair;
  }
  stats.normal_dissipation += normal_dissipation;
  stats.slip_dissipation += slip_dissipation;
  if (worst.worst_pair < n) stats.note(worst.worst, q.i[worst.worst_pair], q.j[worst.worst_pair]);
}

// The first half of a wall pair: its force on the body and what the statistics take from
// it, from the body's state alone (never from the sums), so that the pairs can be evaluated
// on any thread and in any order. The history is the pair's own.
template <bool kFriction>
void evaluateWallPairs(const Particles& p, PairList& pairs, const Walls& walls, const ContactLaw& law,
                       double dt, std::size_t begin, std::size_t end, WallPairResult* out) {
  const LawConstants<double, Quotients::kExact> c(law, dt, true, false);
  for (std::size_t k = begin; k < end; ++k) {
    WallPairResult& r = out[k];
    const std::uint32_t a = pairs.i[k];
    const ContactGeometry<double> g = wallGeometry<kFriction>(p, walls, a, static_cast<int>(pairs.j[k]));
    const ContactState<double> state{.gamma = pairs.gamma[k], .xi = kFriction ? pairs.xi[k] : 0.0,
                                     .was = static_cast<double>(pairs.touching[k]), .r_star = p.radius[a]};
    const ContactResult<double> f = law.hertz    ? contactLaw<ScalarBackend, kFriction, HertzNormal>(c, g, state)
                                    : law.lammps ? contactLaw<ScalarBackend, kFriction, LammpsNormal>(c, g, state)
                                                 : contactLaw<ScalarBackend, kFriction, LinearNormal>(c, g, state);
    pairs.touching[k] = static_cast<std::uint8_t>(f.state);
    if constexpr (kFriction) pairs.xi[k] = f.xi;
    r.kind = g.contact ? WallPairResult::kContact : f.edge ? WallPairResult::kEdge : WallPairResult::kNone;
    if (!g.contact) {
      if (f.edge) {
        r.fx = f.fx;
        r.fy = f.fy;
      }
      continue;
    }
    r.fx = f.fx;
    r.fy = f.fy;
    if constexpr (kFriction) {
      r.torque = p.radius[a] * f.tangential;
      r.slip_dissipation = f.slip_dissipation;
    }
    r.normal = f.normal;
    r.normal_dissipation = f.normal_dissipation;
    r.overlap_ratio = g.delta / p.radius[a];
  }
}

// The second half's forces alone, for results [first, end), in list order: what the one
// loop adds to the bodies, in the order it adds it.
template <bool kFriction>
void addWallResultsToBodies(Particles& p, const PairList& pairs, const WallPairResult* results,
                            std::size_t first, std::size_t end) {
  for (std::size_t k = first; k < end; ++k) {
    const WallPairResult& r = results[k];
    const std::uint32_t a = pairs.i[k];
    if (r.kind == WallPairResult::kNone) continue;
    if (r.kind == WallPairResult::kEdge) {
      p.sums[a].fx += r.fx;
      p.sums[a].fy += r.fy;
      continue;
    }
    if constexpr (kFriction) p.sums[a].torque += r.torque;
    p.sums[a].fx += r.fx;
    p.sums[a].fy += r.fy;
    p.sums[a].contact_force += r.normal;
  }
}

// The second half's statistics alone, in list order: what the one loop adds to `stats`.
template <bool kFriction>
void addWallResultStats(const PairList& pairs, const WallPairResult* results, ForceStats& stats) {
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const WallPairResult& r = results[k];
    if (r.kind != WallPairResult::kContact) continue;
    if constexpr (kFriction) stats.slip_dissipation += r.slip_dissipation;
    stats.normal_dissipation += r.normal_dissipation;
    ++stats.contacts;
    stats.note(r.overlap_ratio, pairs.i[k], -1 - static_cast<std::int64_t>(pairs.j[k]));
  }
}

}  // namespace

void addPairForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt, ForceStats& stats) {
  if (law.frictional()) {
    pairLoop<true>(p, pairs, law, dt, stats);
  } else {
    pairLoop<false>(p, pairs, law, dt, stats);
  }
}

void addWallForces(Particles& p, PairList& pairs, const Walls& walls, const ContactLaw& law,
                   double dt, ForceStats& stats, std::vector<WallPairResult>& results) {
  // The forces and the statistics touch nothing in common: two loops give one loop's bits.
  results.resize(pairs.size());
  addWallForcesOfBodies(p, pairs, walls, law, dt, 0, p.size(), results);
  addWallStats(pairs, law, results, stats);
}

void addWallForcesOfBodies(Particles& p, PairList& pairs, const Walls& walls, const ContactLaw& law,
                           double dt, std::size_t first_body, std::size_t end_body,
                           std::vector<WallPairResult>& results) {
  // The list is sorted by (body, wall): the bodies' pairs are one run of it.
  const auto first = static_cast<std::size_t>(std::lower_bound(pairs.i.begin(), pairs.i.end(), first_body) - pairs.i.begin());
  const auto end = static_cast<std::size_t>(std::lower_bound(pairs.i.begin() + static_cast<long>(first), pairs.i.end(), end_body) - pairs.i.begin());
  if (law.frictional()) {
    evaluateWallPairs<true>(p, pairs, walls, law, dt, first, end, results.data());
    addWallResultsToBodies<true>(p, pairs, results.data(), first, end);
  } else {
    evaluateWallPairs<false>(p, pairs, walls, law, dt, first, end, results.data());
    addWallResultsToBodies<false>(p, pairs, results.data(), first, end);
  }
}

void addWallStats(const PairList& pairs, const ContactLaw& law, const std::vector<WallPairResult>& results,
                  ForceStats& stats) {
  if (law.frictional()) {
    addWallResultStats<true>(pairs, results.data(), stats);
  } else {
    addWallResultStats<false>(pairs, results.data(), stats);
  }
}

double pairElasticEnergy(const Particles& p, const PairList& pairs, const ContactLaw& law) {
  double energy = 0.0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t a = pairs.i[k], b = pairs.j[k];
    const double delta = pairGeometry<false>(p, a, b).delta;
    const double r_star = p.radius[a] * p.radius[b] / (p.radius[a] + p.radius[b]);
    if (!(delta > 0.0)) continue;
    energy += law.materials ? contactElasticEnergy(pairLaw(law, p.material[a], p.material[b]), delta, pairs.history(k), r_star)
                            : contactElasticEnergy(law, delta, pairs.history(k), r_star);
  }
  return energy;
}

double wallElasticEnergy(const Particles& p, const PairList& pairs, const Walls& walls,
                         const ContactLaw& law) {
  double energy = 0.0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const double delta = wallGeometry<false>(p, walls, pairs.i[k], static_cast<int>(pairs.j[k])).delta;
    if (delta > 0.0) energy += contactElasticEnergy(law, delta, pairs.history(k), p.radius[pairs.i[k]]);
  }
  return energy;
}

}  // namespace crater
