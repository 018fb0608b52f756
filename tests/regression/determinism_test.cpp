// Determinism: the same set-up gives the same state hash, twice; and the hash notices a
// change of a single bit of the input.
#include <gtest/gtest.h>

#include "bed/random.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

std::uint64_t runPile(std::uint64_t seed, double nudge = 0.0) {
  const ContactLaw law = test::makeLaw(0.5, 0.5);
  WorldConfig config = test::makeConfig(law, 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(0.02, 0.05, true, true, true, false);
  World world(config);
  Rng rng(seed);
  for (int k = 0; k < 200; ++k) {
    world.add({.x = 0.001 + (k % 10) * 0.0019 + 1e-4 * rng.uniform(), .y = 0.001 + (k / 10) * 0.0019,
               .vx = rng.uniform(-0.1, 0.1), .vy = rng.uniform(-0.1, 0.1),
               .radius = rng.uniform(0.6e-3, 0.9e-3)});
  }
  world.add({.x = 0.01 + nudge, .y = 0.045, .vy = -5.0, .radius = 3e-3, .density = 7800,
             .kind = BodyKind::kProjectile});
  world.start();
  for (int k = 0; k < 20000; ++k) world.step();
  return world.stateHash();
}

TEST(Determinism, SameSetUpSameHash) {
  const std::uint64_t a = runPile(11);
  const std::uint64_t b = runPile(11);
  EXPECT_EQ(a, b);
}

TEST(Determinism, HashSeesTinyChanges) {
  EXPECT_NE(runPile(11), runPile(12));
  EXPECT_NE(runPile(11), runPile(11, 1e-12));
}

}  // namespace
}  // namespace crater
