// The pair loop of a law with a material table (core/material_pair_batch.cpp) against the
// single-material loop pair by pair: random pairs of bodies of three materials, in every
// contact state, through evaluatePairBatch (the build's backend, from the arrays and
// through the record window), give each pair the bits that the pair's own law (pairLaw,
// no table) gives it with the dashpot list_gamma * dashpot_scale: linear with and without
// friction, and Hertz.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

#include "core/material_table.hpp"
#include "core/pair_kernel.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

constexpr std::size_t kMaterials = 3;

/// A law with a table of three materials of different friction and damping (and moduli).
ContactLaw tableLaw(ContactLaw base) {
  std::vector<MaterialPair> pairs(kMaterials * kMaterials);
  for (std::size_t a = 0; a < kMaterials; ++a) {
    for (std::size_t b = 0; b < kMaterials; ++b) {
      const double s = static_cast<double>(a + b);
      pairs[a * kMaterials + b] = {.mu = base.mu > 0 ? 0.1 + 0.2 * s : 0.0, .zeta = 0.05 + 0.1 * s,
                                   .alpha = 0.2 + 0.1 * s, .hertz_modulus = (1.0 + s) * 2.0e10,
                                   .mindlin = (1.0 + s) * 7.0e10};
    }
  }
  return lawWithMaterials(base, makeMaterialTable(base, kMaterials, pairs));
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void checkAgainstPairLaws(const ContactLaw& law, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dt = 1e-7, r = 0.5e-3;
  Particles p;
  PairList list;
  list.keep_history = law.frictional();
  constexpr int kPairs = 2 * static_cast<int>(kPairBatch) + 21;
  for (int k = 0; k < kPairs; ++k) {
    const double gap = u(rng) < 0.7 ? (u(rng) * 0.4 - 0.3) * r : 1e-4 * u(rng) * r;
    const double angle = 2.0 * M_PI * u(rng), rb = r * (0.5 + u(rng)), d = r + rb + gap;
    const auto a = p.add({.x = 0.1 * k, .y = 0.0, .vx = 4 * u(rng) - 2, .vy = 4 * u(rng) - 2,
                          .omega = 2000 * u(rng) - 1000, .radius = r,
                          .material = static_cast<std::uint8_t>(k % kMaterials)}, 1e-3);
    const auto b = p.add({.x = 0.1 * k + d * std::cos(angle), .y = d * std::sin(angle), .vx = 4 * u(rng) - 2,
                          .vy = 4 * u(rng) - 2, .omega = 2000 * u(rng) - 1000, .radius = rb,
                          .material = static_cast<std::uint8_t>((k / 3) % kMaterials)}, 1e-3);
    list.push(a, b, 0.02 * u(rng));  // unit dashpots sqrt(m* k_n) or sqrt(m*)
    list.touching.back() = static_cast<std::uint8_t>(std::min(2.0, std::floor(3.0 * u(rng))));
    if (list.keep_history) list.xi.back() = list.touching.back() == kPairApart ? 0.0 : (u(rng) - 0.5) * 1e-5;
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.vx_pred[k] = p.vx[k] + 0.3 * (u(rng) - 0.5);
    p.vy_pred[k] = p.vy[k] + 0.3 * (u(rng) - 0.5);
  }
  for (const bool window : {false, true}) {
    PairList table_list = list;
    BodyRecordWindow records;
    const BodyArrays bodies(p, window ? &records : nullptr);
    const PairArrays q(table_list);
    std::vector<PairBatch> batches((list.size() + kPairBatch - 1) / kPairBatch);
    for (std::size_t begin = 0; begin < list.size(); begin += kPairBatch) {
      const std::size_t count = std::min(kPairBatch, list.size() - begin);
      PairBatch& out = batches[begin / kPairBatch];
      law.frictional() ? evaluatePairBatch<true>(bodies, q, begin, count, law, dt, out)
                       : evaluatePairBatch<false>(bodies, q, begin, count, law, dt, out);
    }
    int touching = 0;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::uint32_t a = list.i[k], b = list.j[k];
      const ContactLaw own = pairLaw(law, p.material[a], p.material[b]);
      PairList one;
      one.keep_history = law.frictional();
      one.push(a, b, dashpotOfBodies(law, p, a, b, list.gamma[k]));
      one.touching[0] = list.touching[k];
      if (one.keep_history) one.xi[0] = list.xi[k];
      const BodyArrays plain(p);
      PairBatch want;
      const PairArrays oq(one);
      law.frictional() ? evaluatePairBatch<true>(plain, oq, 0, 1, own, dt, want)
                       : evaluatePairBatch<false>(plain, oq, 0, 1, own, dt, want);
      const PairBatch& got = batches[k / kPairBatch];
      const std::size_t at = k % kPairBatch;
      for (const auto& [g, w, what] : {std::tuple{got.fx[at], want.fx[0], "fx"}, {got.fy[at], want.fy[0], "fy"},
                                       {got.normal[at], want.normal[0], "normal"},
                                       {got.torque_a[at], want.torque_a[0], "torque_a"},
                                       {got.normal_dissipation[at], want.normal_dissipation[0], "dissipation"},
                                       {got.slip_dissipation[at], want.slip_dissipation[0], "slip"}}) {
        EXPECT_EQ(bits(g), bits(w)) << what << " of pair " << k << (window ? " through the window" : "") << ": " << g
                                    << " against " << w;
      }
      EXPECT_EQ(table_list.touching[k], one.touching[0]) << "pair " << k;
      if (one.keep_history) {
        EXPECT_EQ(bits(table_list.xi[k]), bits(one.xi[0])) << "xi of pair " << k;
      }
      touching += want.normal[0] > 0.0;
    }
    EXPECT_GT(touching, 100);
  }
}

TEST(MaterialKernel, EachPairGetsItsOwnLawsBits) {
  checkAgainstPairLaws(tableLaw(test::makeLaw(0.5, 0.5)), 21);
  checkAgainstPairLaws(tableLaw(test::makeLaw(0.5, 0.5, FrictionCap::kTotal)), 22);
  checkAgainstPairLaws(tableLaw(test::makeLaw(0.5, 0.0)), 23);
  ContactLaw hertz = test::makeLaw(0.5, 0.5);
  hertz.hertz = true;
  checkAgainstPairLaws(tableLaw(hertz), 24);
}

TEST(MaterialKernel, TheTablesDashpotIsThePairsOwn) {
  // The unit dashpot times the scale is the pair's own dashpot(m*), to rounding.
  ContactLaw hertz = test::makeLaw(0.5, 0.5);
  hertz.hertz = true;
  for (const ContactLaw& base : {test::makeLaw(0.5, 0.5), hertz}) {
    const ContactLaw law = tableLaw(base);
    for (std::uint8_t a = 0; a < kMaterials; ++a) {
      for (std::uint8_t b = 0; b < kMaterials; ++b) {
        const double m = 3.0e-6, own = pairLaw(law, a, b).dashpot(m);
        EXPECT_NEAR(law.dashpot(m) * law.materials->dashpot_scale[law.materials->pairIndex(a, b)], own, 1e-14 * own);
      }
    }
  }
}

}  // namespace
}  // namespace crater
