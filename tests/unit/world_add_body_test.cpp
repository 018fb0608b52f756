// World::addBody and World::setVelocity: a script's changes to a started world between steps
// (world.hpp). A body added between steps must be in the neighbour search (it collides, bit
// for bit as one present from the start, and as the closed form of a head-on collision),
// must be checked against the step limit, numbered as add() numbers bodies, and refused when
// it overlaps a body or a wall or is not a finite disk; a velocity set between steps must be
// the one the next step integrates from.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "core/errors.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

constexpr double kRadius = 1.0e-3;  // [m]
constexpr double kDt = 1.0e-7;      // [s], a twentieth of the pairs' stability limit
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A grain at rest at the origin (no walls), under gravity or not, with a fixed step.
std::unique_ptr<World> grainAlone(bool gravity, double restitution = 0.5) {
  WorldConfig config = test::makeConfig(test::makeLaw(restitution, 0.0), 0.02, gravity);
  config.dt = kDt;
  auto world = std::make_unique<World>(config);
  world->add({.x = 0.0, .y = 0.0, .radius = kRadius});
  return world;
}

// The disk that flies at the grain: 0.5 mm of gap, 2 m/s, so contact at about step 2,500.
BodySpec projectile() {
  return {.x = 2.5e-3, .y = 0.0, .vx = -2.0, .radius = kRadius, .kind = BodyKind::kProjectile};
}

void stepTimes(World& world, int n) {
  for (int k = 0; k < n; ++k) world.step();
}

// The reference: the projectile present from the start; the other world gets it at step
// 200 with the state it has here then (same position and velocity bits, no spin, no contact
// yet). From then on the two must be the same bits, through the collision.
TEST(WorldAddBody, AddedBetweenStepsCollidesAsIfPresentFromTheStart) {
  auto reference_owner = grainAlone(true);
  World& reference = *reference_owner;
  const std::uint32_t reference_id = reference.add(projectile());
  reference.start();
  auto added_owner = grainAlone(true);
  World& added = *added_owner;
  added.start();
  stepTimes(reference, 200);
  stepTimes(added, 200);
  const Particles& r = reference.particles();
  const std::uint32_t k = reference.indexOf(reference_id);
  BodySpec now = projectile();
  now.x = r.x[k];
  now.y = r.y[k];
  now.vx = r.vx[k];
  now.vy = r.vy[k];
  ASSERT_EQ(r.omega[k], 0.0);
  const std::uint32_t id = added.addBody(now);
  EXPECT_EQ(id, reference_id);
  EXPECT_EQ(added.stateHash(), reference.stateHash());
  EXPECT_NEAR(added.energy().residual, reference.energy().residual, 1e-12 * reference.energy().kinetic);
  for (int lap = 0; lap < 8; ++lap) {
    stepTimes(reference, 500);
    stepTimes(added, 500);
    ASSERT_EQ(added.stateHash(), reference.stateHash()) << "after step " << added.steps();
  }
  // They did collide: the grain, hit along -x, moves along -x, faster than gravity alone makes it.
  const Particles& p = added.particles();
  EXPECT_LT(p.vx[added.indexOf(0)], -0.5);
  EXPECT_NEAR(added.energy().residual, reference.energy().residual,
              1e-9 * (reference.energy().kinetic + reference.energy().dissipated_normal));
}

// A head-on collision of equal disks without friction or gravity, the second added between
// steps: momentum kept, relative velocity reversed times e. The grain ends at v (1 + e) / 2,
// the projectile at v (1 - e) / 2 (the clipped dashpot's restitution is within 1 % of e at
// dt = t_c / 50 and finer).
TEST(WorldAddBody, AddedBodyGivesTheClosedFormHeadOnCollision) {
  const double e = 0.5, v = -2.0;
  auto world_owner = grainAlone(false, e);
  World& world = *world_owner;
  world.start();
  stepTimes(world, 37);
  const std::uint32_t id = world.addBody(projectile());
  stepTimes(world, 6000);  // contact at ~2,500, over by ~2,600
  const Particles& p = world.particles();
  EXPECT_TRUE(world.snapshot(true).contacts.empty());
  EXPECT_NEAR(p.vx[world.indexOf(0)], v * (1 + e) / 2, 0.01 * std::abs(v));
  EXPECT_NEAR(p.vx[world.indexOf(id)], v * (1 - e) / 2, 0.01 * std::abs(v));
  EXPECT_NEAR(p.vx[world.indexOf(0)] + p.vx[world.indexOf(id)], v, 1e-12);  // momentum, equal masses
}

// ids: in creation order, as add() gives them (the next is the number of bodies made), each
// found by indexOf() whatever the engine's order; a refused body takes none.
TEST(WorldAddBody, NumbersBodiesInCreationOrderAndARefusalTakesNoId) {
  auto world_owner = grainAlone(false);
  World& world = *world_owner;
  world.add({.x = 0.0, .y = 3e-3, .radius = kRadius});
  world.add({.x = -3e-3, .y = 0.0, .radius = kRadius});
  world.start();
  world.step();
  EXPECT_THROW(world.addBody({.x = 0.0, .y = 1e-3, .radius = kRadius}), InputError);  // overlaps
  const std::uint32_t a = world.addBody({.x = 6e-3, .y = 0.0, .radius = 0.9e-3});
  const std::uint32_t b = world.addBody({.x = 0.0, .y = -6e-3, .radius = 0.8e-3});
  EXPECT_EQ(a, 3u);
  EXPECT_EQ(b, 4u);
  const Particles& p = world.particles();
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p.id[world.indexOf(a)], a);
  EXPECT_EQ(p.radius[world.indexOf(a)], 0.9e-3);
  EXPECT_EQ(p.x[world.indexOf(a)], 6e-3);
  EXPECT_EQ(p.radius[world.indexOf(b)], 0.8e-3);
  EXPECT_EQ(p.y[world.indexOf(b)], -6e-3);
}

// The step stays: a lighter disk whose pairs still allow dt lowers the limit; one that
// needs a shorter step is refused, saying so, and leaves the world as it was.
TEST(WorldAddBody, ChecksTheStepLimitWithTheNewBody) {
  auto world_owner = grainAlone(false);
  World& world = *world_owner;
  world.add({.x = 3e-3, .y = 0.0, .radius = kRadius});
  world.start();
  const StepChoice before = world.timeStep();
  ASSERT_GT(before.limit, 4 * kDt);
  // Density / 4: m* of its pair with a grain is 2/5 of the grains' (1/2 m), the limit
  // ~ sqrt(m*) about 0.63 of before, still above dt.
  world.addBody({.x = -3e-3, .y = 0.0, .radius = kRadius, .density = 2500.0 / 4});
  const StepChoice lighter = world.timeStep();
  EXPECT_LT(lighter.limit, 0.7 * before.limit);
  EXPECT_GT(lighter.limit, 0.5 * before.limit);
  EXPECT_EQ(world.dt(), kDt);
  // Density / 10,000: the limit drops ~ 70 times, below dt.
  const std::uint64_t hash = world.stateHash();
  try {
    world.addBody({.x = 0.0, .y = 3e-3, .radius = kRadius, .density = 0.25});
    FAIL() << "a body needing a shorter step was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("would need a step of at most"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(world.particles().size(), 3u);
  EXPECT_EQ(world.stateHash(), hash);
  EXPECT_EQ(world.timeStep().limit, lighter.limit);
  world.step();  // and it steps on
  EXPECT_EQ(world.steps(), 1);
}

void expectRefused(World& world, const BodySpec& spec, const std::string& says) {
  const std::size_t bodies = world.particles().size();
  try {
    world.addBody(spec);
    ADD_FAILURE() << "accepted a body that should be refused (" << says << ")";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(says), std::string::npos) << error.what();
  }
  EXPECT_EQ(world.particles().size(), bodies);
}

TEST(WorldAddBody, RefusesOverlapsBodiesOutsideTheBoxAndNonFiniteSpecs) {
  WorldConfig config = test::makeConfig(test::makeLaw(0.5, 0.3), 0.02, true);
  config.dt = kDt;
  config.walls = test::boxWalls(0.02, 0.02, true, true, true, false);
  World world(config);
  world.add({.x = 0.01, .y = kRadius, .radius = kRadius});
  world.start();
  world.step();
  expectRefused(world, {.x = 0.0115, .y = kRadius, .radius = kRadius}, "overlaps body 0");
  expectRefused(world, {.x = 0.01, .y = 0.5e-3, .radius = 0.4e-3}, "overlaps body 0");  // inside it
  expectRefused(world, {.x = 0.0195, .y = 0.01, .radius = kRadius}, "overlaps the right wall");
  expectRefused(world, {.x = 0.03, .y = 0.01, .radius = kRadius}, "overlaps the right wall");
  expectRefused(world, {.x = 0.01, .y = -0.01, .radius = kRadius}, "overlaps the bottom wall");
  expectRefused(world, {.x = -1.0, .y = 0.01, .radius = kRadius}, "overlaps the left wall");
  const char* kNotFinite = "must be finite";
  expectRefused(world, {.x = kNaN, .y = 0.01, .radius = kRadius}, kNotFinite);
  expectRefused(world, {.x = 0.01, .y = 0.01, .vy = kNaN, .radius = kRadius}, kNotFinite);
  expectRefused(world, {.x = 0.01, .y = 0.01, .vx = kInf, .radius = kRadius}, kNotFinite);
  expectRefused(world, {.x = 0.01, .y = 0.01, .omega = kNaN, .radius = kRadius}, kNotFinite);
  expectRefused(world, {.x = 0.01, .y = 0.01, .radius = kNaN}, kNotFinite);
  expectRefused(world, {.x = 0.01, .y = 0.01, .radius = kRadius, .density = kNaN}, kNotFinite);
  expectRefused(world, {.x = 0.01, .y = 0.01, .radius = 0.0}, "radius and density > 0");
  expectRefused(world, {.x = 0.01, .y = 0.01, .radius = kRadius, .density = -1.0}, "radius and density > 0");
  // Above the open top is inside the box.
  EXPECT_EQ(world.addBody({.x = 0.01, .y = 0.5, .radius = kRadius}), 1u);
}

// A free disk under gravity given (vx, vy) after some steps: velocity Verlet integrates
// constant acceleration exactly, so after n more steps x = x0 + vx n dt and
// y = y0 + vy n dt + g (n dt)^2 / 2, v = (vx, vy + g n dt), up to rounding. With advance()
// the pending half-kick must be done before the velocity is replaced, not after (that
// would add g dt / 2 to vy).
void expectFreeFlightFrom(bool deferred) {
  SCOPED_TRACE(deferred ? "advance()" : "step()");
  auto world_owner = grainAlone(true);
  World& world = *world_owner;
  world.start();
  auto go = [&](int n) {
    for (int k = 0; k < n; ++k) deferred ? world.advance() : world.step();
  };
  go(37);
  const double vx = 1.5, vy = 0.7, g = -9.81;
  world.setVelocity(0, vx, vy);
  const Particles& p = world.particles();
  const double x0 = p.x[0], y0 = p.y[0];
  const int n = 500;
  go(n);
  const double t = n * kDt;
  const Particles& q = world.particles();
  EXPECT_NEAR(q.x[0], x0 + vx * t, 1e-15);
  EXPECT_NEAR(q.y[0], y0 + vy * t + 0.5 * g * t * t, 1e-15);
  EXPECT_NEAR(q.vx[0], vx, 1e-12);
  EXPECT_NEAR(q.vy[0], vy + g * t, 1e-12);
}

TEST(WorldSetVelocity, NextStepsIntegrateFromTheNewVelocity) {
  expectFreeFlightFrom(false);
  expectFreeFlightFrom(true);
}

TEST(WorldSetVelocity, RefusesUnknownIdsAndNonFiniteVelocities) {
  auto world_owner = grainAlone(true);
  World& world = *world_owner;
  world.start();
  world.step();
  const std::uint64_t hash = world.stateHash();
  EXPECT_THROW(world.setVelocity(1, 0.0, 0.0), InputError);
  EXPECT_THROW(world.setVelocity(0, kNaN, 0.0), InputError);
  EXPECT_THROW(world.setVelocity(0, 0.0, -kInf), InputError);
  EXPECT_EQ(world.stateHash(), hash);
}

}  // namespace
}  // namespace crater
