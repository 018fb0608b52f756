// The per-body and per-pair arrays start on a 64-byte cache line (core/aligned_vector.hpp)
// after everything that reallocates them: the spatial reordering of start(), growth by
// addBody, the neighbour lists' rebuilds and a restored state. The pair loop and the
// integrator read and write them 64 bytes at a time; an array 16 bytes past a line makes
// every such access straddle two.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "support/test_support.hpp"

namespace crater {
namespace {

template <class Vector>
void expectAligned(const Vector& v, const std::string& name) {
  ASSERT_FALSE(v.empty()) << name;
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % 64, 0u) << name;
}

void expectParticlesAligned(const Particles& p, const std::string& when) {
  expectAligned(p.x, "x " + when);
  expectAligned(p.y, "y " + when);
  expectAligned(p.vx, "vx " + when);
  expectAligned(p.vy, "vy " + when);
  expectAligned(p.vx_pred, "vx_pred " + when);
  expectAligned(p.vy_pred, "vy_pred " + when);
  expectAligned(p.omega, "omega " + when);
  expectAligned(p.angle, "angle " + when);
  expectAligned(p.sums, "sums " + when);
  expectAligned(p.radius, "radius " + when);
  expectAligned(p.mass, "mass " + when);
  expectAligned(p.inv_mass, "inv_mass " + when);
  expectAligned(p.inv_inertia, "inv_inertia " + when);
  expectAligned(p.gravity_scale, "gravity_scale " + when);
}

void expectPairsAligned(const PairList& pairs, const std::string& when) {
  expectAligned(pairs.i, "i " + when);
  expectAligned(pairs.j, "j " + when);
  expectAligned(pairs.gamma, "gamma " + when);
  expectAligned(pairs.xi, "xi " + when);
  expectAligned(pairs.touching, "touching " + when);
}

std::unique_ptr<World> startedPile() {
  WorldConfig config = test::makeConfig(test::makeLaw(0.5, 0.5), 0.02, true);
  config.walls = test::boxWalls(0.05, 0.05, true, true, true, false);
  auto world = std::make_unique<World>(config);
  // 37 grains: no array length is a multiple of a cache line's doubles.
  test::addJitteredGrid(*world, {.rows = 37, .cols = 1, .seed = 3, .spacing = 1.0e-3});
  world->start();
  return world;
}

TEST(AlignedArrays, BodyAndPairArraysStartOnACacheLine) {
  const auto world = startedPile();
  expectParticlesAligned(world->particles(), "after start");
  expectPairsAligned(world->neighbours().bodyPairs(), "after start");
  for (int k = 0; k < 500; ++k) world->step();
  world->addBody({.x = 0.04, .y = 0.04, .radius = 0.5e-3});
  for (int k = 0; k < 500; ++k) world->step();
  expectParticlesAligned(world->particles(), "after addBody and steps");
  expectPairsAligned(world->neighbours().bodyPairs(), "after addBody and steps");
}

TEST(AlignedArrays, ARestoredStateIsAligned) {
  const auto world = startedPile();
  for (int k = 0; k < 300; ++k) world->step();
  const WorldState state = world->exportState();
  expectParticlesAligned(state.particles, "in an exported state");
  World restored(world->config());
  restored.restore(state);
  expectParticlesAligned(restored.particles(), "restored");
  expectPairsAligned(restored.neighbours().bodyPairs(), "restored");
}

}  // namespace
}  // namespace crater
