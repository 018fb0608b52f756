// The record window of the pair kernel's gather (core/body_record_window.hpp): its records
// hold the bodies' numbers bit for bit, through ring wraps, growth and a first body that
// goes back; and the kernel gives the same bits through it as from the arrays. On a machine
// without AVX-512 the kernel never uses the window, and the second test compares the
// scalar gather with itself.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/body_record_window.hpp"
#include "core/pair_kernel.hpp"
#include "core/world.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

Particles randomBodies(std::size_t n, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles p;
  for (std::size_t k = 0; k < n; ++k) {
    p.add({.x = u(rng), .y = u(rng), .vx = u(rng), .vy = u(rng), .omega = 1000 * u(rng),
           .radius = 1e-3 * (1.5 + u(rng))}, 1e-3);
  }
  for (std::size_t k = 0; k < n; ++k) {
    p.vx_pred[k] = p.vx[k] + 0.1 * u(rng);
    p.vy_pred[k] = p.vy[k] + 0.1 * u(rng);
    // Signed zeros, whose negation must be the other zero (-v, not 0 - v).
    if (k % 5 == 0) p.vx[k] = 0.0;
    if (k % 7 == 0) p.vy[k] = -0.0;
    if (k % 11 == 0) p.vx_pred[k] = 0.0;
    if (k % 13 == 0) p.vy_pred[k] = -0.0;
  }
  return p;
}

RecordSources sourcesOf(const Particles& p) {
  return {p.x.data(), p.y.data(), p.vx.data(), p.vy.data(), p.vx_pred.data(), p.vy_pred.data(),
          p.radius.data(), p.omega.data()};
}

void expectRecords(const BodyRecordWindow& w, const Particles& p, std::uint32_t first, std::uint32_t last) {
  for (std::uint32_t b = first; b <= last; ++b) {
    const double* r = w.record(b);
    ASSERT_EQ(bits(r[kLaneX]), bits(p.x[b])) << "body " << b;
    ASSERT_EQ(bits(r[kLaneY]), bits(p.y[b])) << "body " << b;
    ASSERT_EQ(bits(r[kLaneVx]), bits(-p.vx[b])) << "body " << b;
    ASSERT_EQ(bits(r[kLaneVy]), bits(-p.vy[b])) << "body " << b;
    ASSERT_EQ(bits(r[kLanePvx]), bits(-p.vx_pred[b])) << "body " << b;
    ASSERT_EQ(bits(r[kLanePvy]), bits(-p.vy_pred[b])) << "body " << b;
    ASSERT_EQ(bits(r[kLaneRadius]), bits(p.radius[b])) << "body " << b;
    ASSERT_EQ(bits(r[kLaneSpin]), bits(p.omega[b] * p.radius[b])) << "body " << b;
  }
}

TEST(BodyRecordWindow, HoldsTheBodiesNumbersThroughWrapsGrowthAndRestarts) {
  const Particles p = randomBodies(6000, 3);
  const RecordSources src = sourcesOf(p);
  BodyRecordWindow w;
  // Spans that start and end off the groups of 8 the vector copy takes.
  ASSERT_TRUE(w.cover(src, 3, 101));
  expectRecords(w, p, 3, 101);
  ASSERT_TRUE(w.cover(src, 50, 1500));  // wider than the first ring: it grows
  expectRecords(w, p, 50, 1500);
  ASSERT_TRUE(w.cover(src, 1400, 3001));  // goes round the ring
  expectRecords(w, p, 1400, 3001);
  ASSERT_TRUE(w.cover(src, 2990, 3107));
  expectRecords(w, p, 2990, 3107);
  ASSERT_TRUE(w.cover(src, 10, 20));  // back below what it holds: copied anew
  expectRecords(w, p, 10, 20);
  ASSERT_TRUE(w.cover(src, 5990, 5999));  // past everything it held
  expectRecords(w, p, 5990, 5999);
  w.invalidate();
  ASSERT_TRUE(w.cover(src, 0, 5999));
  expectRecords(w, p, 0, 5999);
  EXPECT_GE(w.bytes(), 8192 * kRecordDoubles * sizeof(double));
  // A span wider than the largest ring is refused before anything is read.
  EXPECT_FALSE(w.cover(src, 0, BodyRecordWindow::kMaxSlots));
}

// Every batch of a bed's list through the kernel twice, from the records and from the
// arrays, each on its own copy of the list's history.
void compareGathers(const ContactLaw& law, std::uint64_t seed) {
  WorldConfig config = test::makeConfig(law, 0.06, /*gravity=*/true);
  World world(config);
  test::addJitteredGrid(world, {.rows = 30, .cols = 50, .seed = seed});
  world.start();
  Particles p = world.particles();
  for (std::size_t k = 0; k < p.size(); k += 9) p.vx[k] = 0.0;  // signed zeros through the kernel
  for (std::size_t k = 4; k < p.size(); k += 9) p.vy_pred[k] = -0.0;
  PairList with_window = world.neighbours().bodyPairs();
  PairList from_arrays = with_window;
  ASSERT_GT(with_window.size(), 3 * kPairBatch);
  BodyRecordWindow window;
  const BodyArrays through(p, &window), direct(p);
  const PairArrays q1(with_window), q2(from_arrays);
  PairBatch b1, b2;
  // Batches of every length from 1 to kPairBatch, so that the scalar tail is met too.
  std::size_t begin = 0, length = 1;
  while (begin < with_window.size()) {
    const std::size_t count = std::min({length, kPairBatch, with_window.size() - begin});
    const bool friction = law.frictional();
    const std::int64_t c1 = friction ? evaluatePairBatch<true>(through, q1, begin, count, law, 1e-7, b1)
                                     : evaluatePairBatch<false>(through, q1, begin, count, law, 1e-7, b1);
    const std::int64_t c2 = friction ? evaluatePairBatch<true>(direct, q2, begin, count, law, 1e-7, b2)
                                     : evaluatePairBatch<false>(direct, q2, begin, count, law, 1e-7, b2);
    ASSERT_EQ(c1, c2);
    for (std::size_t k = 0; k < count; ++k) {
      ASSERT_EQ(bits(b1.fx[k]), bits(b2.fx[k])) << "pair " << begin + k;
      ASSERT_EQ(bits(b1.fy[k]), bits(b2.fy[k])) << "pair " << begin + k;
      ASSERT_EQ(bits(b1.torque_a[k]), bits(b2.torque_a[k])) << "pair " << begin + k;
      ASSERT_EQ(bits(b1.torque_b[k]), bits(b2.torque_b[k])) << "pair " << begin + k;
      ASSERT_EQ(bits(b1.normal[k]), bits(b2.normal[k])) << "pair " << begin + k;
      ASSERT_EQ(bits(b1.normal_dissipation[k]), bits(b2.normal_dissipation[k])) << "pair " << begin + k;
      ASSERT_EQ(bits(b1.slip_dissipation[k]), bits(b2.slip_dissipation[k])) << "pair " << begin + k;
      ASSERT_EQ(bits(b1.overlap[k]), bits(b2.overlap[k])) << "pair " << begin + k;
      ASSERT_EQ(bits(b1.smaller_radius[k]), bits(b2.smaller_radius[k])) << "pair " << begin + k;
    }
    begin += count;
    length = length % kPairBatch + 1;
  }
  ASSERT_EQ(with_window.touching, from_arrays.touching);
  ASSERT_EQ(with_window.xi.size(), from_arrays.xi.size());
  for (std::size_t k = 0; k < with_window.xi.size(); ++k) {
    ASSERT_EQ(bits(with_window.xi[k]), bits(from_arrays.xi[k])) << "history of pair " << k;
  }
}

TEST(BodyRecordWindow, KernelGivesTheSameBitsAsFromTheArrays) {
  compareGathers(test::makeLaw(0.5, 0.5), 7);
  compareGathers(test::makeLaw(0.8, 0.0), 8);  // frictionless: no spin lane
}

}  // namespace
}  // namespace crater
