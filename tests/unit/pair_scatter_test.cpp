// The additions of a batch's pair results to the bodies (core/pair_scatter.hpp): the fast
// path (eight pairs transposed into registers, one 32-byte read-modify-write per body b, on
// machines with AVX-512) against the plainest possible loop, one pair after another, bit for
// bit, and so is the threads' form that keeps the sides of bodies up to a limit for later.
// Runs of a shared body a span batch borders and vector groups; the batch values include
// both zeros, whose signs an addition must treat as the scalar loop does.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/pair_scatter.hpp"

namespace crater {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

struct Case {
  Particles bodies;
  PairList pairs;
};

/// A list sorted by (i, j), b > a, with runs of 1 to 12 pairs sharing body a (as a bed's
/// list has), and bodies whose sums start random, some at -0.0.
Case randomCase(std::size_t n, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Case c;
  for (std::size_t k = 0; k < n; ++k) c.bodies.add({.radius = 1e-3 * (1.5 + u(rng))}, 1e-3);
  for (std::size_t k = 0; k < n; ++k) {
    ContactSums& s = c.bodies.sums[k];
    s = {u(rng), u(rng), u(rng), 1.0 + u(rng)};
    if (k % 9 == 0) s.fx = -0.0;
    if (k % 10 == 0) s.fy = 0.0;
  }
  for (std::uint32_t a = 0; a + 1 < n; ++a) {
    const auto run = static_cast<std::uint32_t>(rng() % 13);  // 0 to 12 partners
    std::vector<std::uint32_t> partners;
    for (std::uint32_t m = 0; m < run; ++m) {
      partners.push_back(std::min<std::uint32_t>(static_cast<std::uint32_t>(n - 1), a + 1 + static_cast<std::uint32_t>(rng() % 40)));
    }
    std::sort(partners.begin(), partners.end());
    partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
    for (std::uint32_t b : partners) c.pairs.push(a, b, 0.0);
  }
  return c;
}

/// Pair k's results; a quarter of the pairs are apart (+0.0 everywhere), as the kernel gives.
void fillBatch(PairBatch& batch, std::size_t count, bool friction, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < count; ++k) {
    const bool apart = rng() % 4 == 0;
    batch.fx[k] = apart ? 0.0 : u(rng);
    batch.fy[k] = apart ? 0.0 : (k % 6 == 0 ? -0.0 : u(rng));
    batch.torque_a[k] = apart || !friction ? 0.0 : 1e-3 * u(rng);
    batch.torque_b[k] = apart || !friction ? 0.0 : 1e-3 * u(rng);
    batch.normal[k] = apart ? 0.0 : 1.0 + u(rng);
  }
}

/// The definition: each pair adds to a, then to b, in pair order.
void referenceScatter(Particles& p, const PairList& pairs, std::size_t begin, std::size_t count,
                      const PairBatch& batch) {
  for (std::size_t k = 0; k < count; ++k) {
    ContactSums& a = p.sums[pairs.i[begin + k]];
    ContactSums& b = p.sums[pairs.j[begin + k]];
    a.fx += batch.fx[k];
    a.fy += batch.fy[k];
    a.torque += batch.torque_a[k];
    a.contact_force += batch.normal[k];
    b.fx -= batch.fx[k];
    b.fy -= batch.fy[k];
    b.torque += batch.torque_b[k];
    b.contact_force += batch.normal[k];
  }
}

void expectSameSums(const Particles& got, const Particles& want) {
  ASSERT_EQ(got.sums.size(), want.sums.size());
  for (std::size_t k = 0; k < got.sums.size(); ++k) {
    ASSERT_EQ(bits(got.sums[k].fx), bits(want.sums[k].fx)) << "body " << k;
    ASSERT_EQ(bits(got.sums[k].fy), bits(want.sums[k].fy)) << "body " << k;
    ASSERT_EQ(bits(got.sums[k].torque), bits(want.sums[k].torque)) << "body " << k;
    ASSERT_EQ(bits(got.sums[k].contact_force), bits(want.sums[k].contact_force)) << "body " << k;
  }
}

void checkScatter(bool friction) {
  Case c = randomCase(600, friction ? 7 : 8);
  ASSERT_GT(c.pairs.size(), 2000u);
  Particles want = c.bodies;
  std::mt19937_64 rng(11);
  PairBatch batch;
  // Batches of every length from 1 to kPairBatch: whole vector groups, tails, and runs
  // of body a cut at every place.
  std::size_t begin = 0, length = 1;
  while (begin < c.pairs.size()) {
    const std::size_t count = std::min({length, kPairBatch, c.pairs.size() - begin});
    fillBatch(batch, count, friction, rng);
    const BodyArrays p(c.bodies);
    const PairArrays q(c.pairs);
    if (friction) {
      scatterBatch<true>(p, q, begin, count, batch);
    } else {
      scatterBatch<false>(p, q, begin, count, batch);
    }
    referenceScatter(want, c.pairs, begin, count, batch);
    begin += count;
    length = length % kPairBatch + 1;
  }
  expectSameSums(c.bodies, want);
}

TEST(PairScatter, AddsEveryPairInPairOrderBitForBit) { checkScatter(true); }

TEST(PairScatter, WithoutFrictionTheTorquesStayZero) {
  checkScatter(false);
  Case c = randomCase(100, 3);
  for (ContactSums& s : c.bodies.sums) s.torque = 0.0;
  std::mt19937_64 rng(5);
  PairBatch batch;
  const std::size_t count = std::min(kPairBatch, c.pairs.size());
  fillBatch(batch, count, false, rng);
  scatterBatch<false>(BodyArrays(c.bodies), PairArrays(c.pairs), 0, count, batch);
  for (const ContactSums& s : c.bodies.sums) EXPECT_EQ(bits(s.torque), bits(0.0));
}

/// The definition of scatterBatchDeferring: pair by pair, a then b, a side whose body is at
/// most `limit` kept in order unless its four numbers are all +-0 (then it changes no sum),
/// the others added.
void referenceDeferring(Particles& p, const PairList& pairs, std::size_t begin, std::size_t count,
                        const PairBatch& batch, std::uint32_t limit, std::vector<DeferredForce>& kept) {
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t a = pairs.i[begin + k], b = pairs.j[begin + k];
    const DeferredForce to_a{a, batch.fx[k], batch.fy[k], batch.torque_a[k], batch.normal[k]};
    const DeferredForce to_b{b, -batch.fx[k], -batch.fy[k], batch.torque_b[k], batch.normal[k]};
    for (const DeferredForce& d : {to_a, to_b}) {
      if (d.body <= limit) {
        const bool zero = d.fx == 0.0 && d.fy == 0.0 && d.torque == 0.0 && d.normal == 0.0;
        if (!zero) kept.push_back(d);
      } else {
        ContactSums& s = p.sums[d.body];
        s.fx += d.fx;
        s.fy += d.fy;
        s.torque += d.torque;
        s.contact_force += d.normal;
      }
    }
  }
}

// The limits fall before the first body, inside the runs and past the last body, so that
// groups of eight hold only kept sides, only added ones, and every mix.
TEST(PairScatter, DeferringKeepsTheSidesUpToTheLimitInOrderAndAddsTheRest) {
  for (const std::uint32_t limit : {0u, 37u, 150u, 301u, 598u, 1000u}) {
    Case c = randomCase(600, 21 + limit);
    Particles want = c.bodies;
    std::vector<DeferredForce> kept, want_kept;
    kept.push_back({7, 1.0, 2.0, 3.0, 4.0});  // what a range kept before stays first
    want_kept = kept;
    std::mt19937_64 rng(limit);
    PairBatch batch;
    std::size_t begin = 0, length = 1;
    while (begin < c.pairs.size()) {
      const std::size_t count = std::min({length, kPairBatch, c.pairs.size() - begin});
      fillBatch(batch, count, true, rng);
      scatterBatchDeferring<true>(BodyArrays(c.bodies), PairArrays(c.pairs), begin, count, batch, limit, kept);
      referenceDeferring(want, c.pairs, begin, count, batch, limit, want_kept);
      begin += count;
      length = length % kPairBatch + 1;
    }
    expectSameSums(c.bodies, want);
    ASSERT_EQ(kept.size(), want_kept.size()) << "limit " << limit;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      ASSERT_EQ(kept[k].body, want_kept[k].body) << "entry " << k << ", limit " << limit;
      ASSERT_EQ(bits(kept[k].fx), bits(want_kept[k].fx)) << "entry " << k;
      ASSERT_EQ(bits(kept[k].fy), bits(want_kept[k].fy)) << "entry " << k;
      ASSERT_EQ(bits(kept[k].torque), bits(want_kept[k].torque)) << "entry " << k;
      ASSERT_EQ(bits(kept[k].normal), bits(want_kept[k].normal)) << "entry " << k;
    }
  }
}

// A side that is not a number is kept, whatever its other numbers: a NaN must reach the
// body's sums, where the run's checks stop it.
TEST(PairScatter, DeferringKeepsASideThatIsNotANumber) {
  for (const std::size_t count : {3u, 8u}) {  // the scalar loop alone, and groups of four
    Case c = randomCase(600, 5);
    ASSERT_GE(c.pairs.size(), count);
    PairBatch batch;
    for (std::size_t k = 0; k < count; ++k) {
      batch.fx[k] = batch.fy[k] = batch.torque_a[k] = batch.torque_b[k] = batch.normal[k] = 0.0;
    }
    batch.fy[1] = std::numeric_limits<double>::quiet_NaN();
    std::vector<DeferredForce> kept;
    const std::uint32_t limit = c.pairs.j[count - 1];  // every side of the batch is kept or zero
    scatterBatchDeferring<true>(BodyArrays(c.bodies), PairArrays(c.pairs), 0, count, batch, limit, kept);
    ASSERT_EQ(kept.size(), 2u) << count << " pairs";
    EXPECT_EQ(kept[0].body, c.pairs.i[1]);
    EXPECT_EQ(kept[1].body, c.pairs.j[1]);
    EXPECT_TRUE(std::isnan(kept[0].fy) && std::isnan(kept[1].fy));
  }
}

}  // namespace
}  // namespace crater
