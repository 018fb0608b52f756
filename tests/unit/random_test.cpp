// The bed RNG: the standard's mt19937_64 sequence, portable transformations of it, and a
// state that a checkpoint can store and restore.
#include "bed/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/errors.hpp"

namespace crater {
namespace {

TEST(Rng, ReproducesTheStandardMt19937_64Sequence) {
  // First outputs of mt19937_64 with its default seed 5489, and the 10000th, which the
  // C++ standard fixes ([rand.predef]).
  Rng rng;
  const std::uint64_t first[] = {14514284786278117030ull, 4620546740167642908ull,
                                 13109570281517897720ull, 17462938647148434322ull,
                                 355488278567739596ull};
  for (std::uint64_t expected : first) EXPECT_EQ(rng.nextU64(), expected);
  for (int i = 5; i < 9999; ++i) rng.nextU64();
  EXPECT_EQ(rng.nextU64(), 9981545732273789042ull);
}

TEST(Rng, UniformIsTheTop53BitsOfOneWord) {
  Rng rng;
  // (14514284786278117030 >> 11) * 2^-53, exactly representable.
  EXPECT_EQ(rng.uniform(), static_cast<double>(14514284786278117030ull >> 11) * 0x1.0p-53);
  EXPECT_EQ(rng.uniform(), static_cast<double>(4620546740167642908ull >> 11) * 0x1.0p-53);
}

TEST(Rng, UniformMomentsAndRange) {
  Rng rng(7);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(2.0, 5.0);
    ASSERT_GE(u, 2.0);
    ASSERT_LE(u, 5.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // sigma of the mean = sqrt(9/12 / n) ~ 0.0019; allow 5 sigma.
  EXPECT_NEAR(mean, 3.5, 0.01);
  EXPECT_NEAR(var, 0.75, 0.01);
}

TEST(Rng, NormalMoments) {
  Rng rng(11);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.012);      // 5 / sqrt(n)
  EXPECT_NEAR(sum2 / n, 1.0, 0.016);     // 5 sqrt(2 / n)
  EXPECT_NEAR(sum4 / n, 3.0, 0.12);      // 5 sqrt(96 / n)
}

TEST(Rng, UniformIndexCoversRangeAndShuffleIsAPermutation) {
  Rng rng(3);
  std::vector<int> hits(7, 0);
  for (int i = 0; i < 70000; ++i) ++hits[rng.uniformIndex(7)];
  for (int h : hits) EXPECT_NEAR(h, 10000, 500);

  std::vector<int> items(100);
  for (int i = 0; i < 100; ++i) items[i] = i;
  Rng a(9), b(9);
  std::vector<int> x = items, y = items;
  a.shuffle(x);
  b.shuffle(y);
  EXPECT_EQ(x, y);
  EXPECT_NE(x, items);
  std::vector<int> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, items);
}

TEST(Rng, StateRoundTripRestoresTheSequenceAndTheKeptNormal) {
  Rng rng(42);
  for (int i = 0; i < 1000; ++i) rng.nextU64();
  rng.normal();  // leaves the second normal of the pair kept
  const std::string saved = rng.state();
  const std::uint64_t hash = rng.stateHash();

  std::vector<double> expected;
  for (int i = 0; i < 5; ++i) expected.push_back(rng.normal());
  for (int i = 0; i < 5; ++i) expected.push_back(rng.uniform());

  Rng restored(1);
  EXPECT_NE(restored.stateHash(), hash);
  restored.setState(saved);
  EXPECT_EQ(restored.stateHash(), hash);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(restored.normal(), expected[i]);
  for (int i = 5; i < 10; ++i) EXPECT_EQ(restored.uniform(), expected[i]);
  EXPECT_TRUE(restored == rng);
}

TEST(Rng, HashSeesTheKeptNormalAndDifferentSeeds) {
  Rng a(5), b(5), c(6);
  EXPECT_EQ(a.stateHash(), b.stateHash());
  EXPECT_NE(a.stateHash(), c.stateHash());
  a.normal();
  b.normal();
  b.normal();  // b used its kept normal, the engine is where a's is
  EXPECT_NE(a.stateHash(), b.stateHash());
}

TEST(Rng, MalformedStateIsAnInputError) {
  Rng rng;
  EXPECT_THROW(rng.setState("not a state"), InputError);
  EXPECT_THROW(rng.setState(""), InputError);
}

}  // namespace
}  // namespace crater
