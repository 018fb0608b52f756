// World::exportState / restore and their byte encoding: a world rebuilt from a state,
// directly or through bytes, steps on bit for bit as the original; bytes that end early
// and states whose arrays disagree are refused.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "io/world_state_codec.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

// A frictional, damped, polydisperse gas in a closed box under gravity, with one large
// body: every kind of list (small, large, walls) holds pairs and history.
WorldConfig gasConfig() {
  WorldConfig config = test::makeConfig(test::makeLaw(0.6, 0.5), 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(0.02, 0.03, true, true, true, true);
  return config;
}

void addGas(World& world) {
  test::addJitteredGrid(world, {.rows = 12, .cols = 14, .seed = 12345, .spacing = 1.05e-3, .speed = 1.0, .spin = 100.0});
  world.add({.x = 0.01, .y = 0.024, .vy = -2.0, .radius = 2.5e-3, .density = 7800,
             .kind = BodyKind::kProjectile});
}

TEST(WorldState, RestoredWorldStepsOnBitForBit) {
  World original(gasConfig());
  addGas(original);
  original.start();
  for (int k = 0; k < 10000; ++k) original.step();
  ASSERT_GT(original.lastForces().contacts, 0);

  World direct(gasConfig());
  direct.restore(original.exportState());
  BinaryWriter out;
  encodeWorldState(out, original.exportState());
  BinaryReader in(out.bytes());
  World decoded(gasConfig());
  decoded.restore(decodeWorldState(in));
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(direct.stateHash(), original.stateHash());
  EXPECT_EQ(direct.energy().residual, original.energy().residual);

  for (int k = 0; k < 10000; ++k) {
    original.step();
    direct.step();
    decoded.step();
  }
  EXPECT_EQ(direct.stateHash(), original.stateHash());
  EXPECT_EQ(decoded.stateHash(), original.stateHash());
  EXPECT_EQ(decoded.energy().dissipated_friction, original.energy().dissipated_friction);
  EXPECT_EQ(decoded.neighbours().stats().small_builds, original.neighbours().stats().small_builds);
}

TEST(WorldState, RestoreAfterARebuildFromScratchWouldDiffer) {
  // The reason the lists travel in the state: a world restarted from positions and
  // velocities alone (new lists, no history) leaves the original trajectory.
  World original(gasConfig());
  addGas(original);
  original.start();
  for (int k = 0; k < 10000; ++k) original.step();
  WorldState state = original.exportState();
  for (PairList* list : {&state.neighbours.small_pairs, &state.neighbours.small_walls}) {
    for (double& xi : list->xi) xi = 0.0;
  }
  World forgetful(gasConfig());
  forgetful.restore(std::move(state));
  for (int k = 0; k < 10000; ++k) {
    original.step();
    forgetful.step();
  }
  EXPECT_NE(forgetful.stateHash(), original.stateHash());
}

TEST(WorldState, BytesThatEndEarlyAndInconsistentStatesAreRefused) {
  World original(gasConfig());
  addGas(original);
  original.start();
  BinaryWriter out;
  encodeWorldState(out, original.exportState());
  const std::string& bytes = out.bytes();
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, bytes.size() / 2, bytes.size() - 1}) {
    BinaryReader in(std::string_view(bytes).substr(0, cut));
    EXPECT_THROW(decodeWorldState(in), std::out_of_range) << "cut at " << cut;
  }
  WorldState short_arrays = original.exportState();
  short_arrays.particles.vx.pop_back();
  World a(gasConfig());
  EXPECT_THROW(a.restore(std::move(short_arrays)), InputError);
  WorldState bad_pair = original.exportState();
  ASSERT_GT(bad_pair.neighbours.small_pairs.size(), 0u);
  bad_pair.neighbours.small_pairs.j[0] = 1u << 30;
  World b(gasConfig());
  EXPECT_THROW(b.restore(std::move(bad_pair)), InputError);
  World c(gasConfig());
  c.restore(original.exportState());
  EXPECT_THROW(c.restore(original.exportState()), std::logic_error);
}

}  // namespace
}  // namespace crater
