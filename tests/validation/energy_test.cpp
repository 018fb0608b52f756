// Energy: conservation with e = 1 and mu = 0, and the balance (kinetic + rotational +
// elastic + gravitational + dissipated - external work = constant) with losses.
#include <gtest/gtest.h>

#include <cmath>

#include "bed/random.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

// Disks in a closed box with random velocities: a dilute gas that collides all the time.
World makeGas(const ContactLaw& law, int count, double dt_fraction, bool gravity,
              double speed = 1.0) {
  WorldConfig config = test::makeConfig(law, dt_fraction, gravity);
  config.walls = test::boxWalls(0.03, 0.03, true, true, true, true);
  World world(config);
  Rng rng(7);
  const double r = 0.75e-3;
  const int per_row = 8;
  for (int k = 0; k < count; ++k) {
    const double x = 0.002 + (k % per_row) * 0.0035 + 0.0005 * rng.uniform();
    const double y = 0.002 + (k / per_row) * 0.0035 + 0.0005 * rng.uniform();
    world.add({.x = x, .y = y, .vx = speed * rng.uniform(-1, 1), .vy = speed * rng.uniform(-1, 1),
               .omega = rng.uniform(-100, 100), .radius = r * (0.8 + 0.4 * rng.uniform())});
  }
  world.start();
  return world;
}

// Velocity Verlet with the contact-edge corrections errs by O(dt^4) per collision
// (measured: 1e-6 at t_c/50, 5e-8 at t_c/100, 5e-9 at t_c/200; without them O(dt^3),
// 3e-5 at t_c/50), and these errors add up like a random walk over thousands of
// collisions (2.8e-6 at t_c/100 here); at t_c/200 over 1e5 steps the total stays below 1e-6.
TEST(Energy, ElasticFrictionlessGasConservesEnergy) {
  const ContactLaw law = test::makeLaw(1.0, 0.0);
  World world = makeGas(law, 64, 0.005, /*gravity=*/false, /*speed=*/5.0);
  const double e0 = world.energy().mechanical();
  std::int64_t contacts = 0;
  double worst = 0.0;
  for (int k = 0; k < 100000; ++k) {
    world.step();
    contacts += world.lastForces().contacts;
    // Compare only between collisions: while a contact is on, velocity Verlet's energy
    // oscillates at O(dt^2) about the conserved shadow energy; drift is what must vanish.
    if (world.lastForces().contacts == 0) {
      worst = std::max(worst, std::abs(world.energy().mechanical() - e0) / e0);
    }
  }
  // About 150 steps per collision at t_c/200: this is over a hundred collisions.
  EXPECT_GT(contacts, 15000) << "the disks must actually collide";
  EXPECT_LT(worst, 1e-6);
}

TEST(Energy, BalanceClosesWithDampingFrictionAndGravity) {
  const ContactLaw law = test::makeLaw(0.5, 0.5);
  World world = makeGas(law, 48, 0.02, /*gravity=*/true);
  const double e0 = world.energy().kinetic + world.energy().rotational;
  for (int k = 0; k < 100000; ++k) world.step();
  const EnergyReport e = world.energy();
  EXPECT_GT(e.dissipated_normal, 0.1 * e0);
  EXPECT_GT(e.dissipated_friction, 0.01 * e0);
  const double scale = e0 + e.dissipated_normal + e.dissipated_friction;
  EXPECT_LT(std::abs(e.residual) / scale, 1e-3) << "residual " << e.residual << " J";
}

// A fixed body moving at constant speed pushes a free one: the work it does is booked as
// external work, and the balance still closes.
TEST(Energy, ExternalWorkOfAFixedBodyIsBooked) {
  const ContactLaw law = test::makeLaw(0.5, 0.3);
  World world(test::makeConfig(law, 0.02));
  world.add({.x = 0.0, .vx = 1.0, .radius = 1e-3, .fixed = true});
  world.add({.x = 2.5e-3, .y = 0.3e-3, .radius = 0.75e-3});
  world.start();
  for (int k = 0; k < 20000; ++k) world.step();
  const EnergyReport e = world.energy();
  EXPECT_GT(e.external_work, 0.0);
  EXPECT_LT(std::abs(e.residual), 1e-3 * e.external_work);
}

}  // namespace
}  // namespace crater
