// Short versions of `crater study convergence` and `crater study stability`: the observed
// order of each integrator on a closed-form collision, overdamped contacts and the end of a
// contact against the clipped model, and the core's stability limit against a packing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/restitution_model.hpp"
#include "scene/scene_reader.hpp"
#include "study/collision_cases.hpp"
#include "study/dt_ladder.hpp"
#include "study/stability_map.hpp"
#include "support/test_support.hpp"
#include "validation/reference_oscillator.hpp"

namespace crater {
namespace {

constexpr double kRadius = 0.75e-3;  // m, glass disk on a wall
constexpr double kDensity = 2500.0;

// Observed order of the rms restitution error over a 3-point ladder t_c/25, t_c/50, t_c/100.
double restitutionOrder(double e, Integrator integrator, bool onset_correction) {
  CollisionSetup s;
  s.law = test::makeLaw(e, 0.5);
  s.law.onset_correction = onset_correction;
  s.radius = kRadius;
  s.density = kDensity;
  s.integrator = integrator;
  std::vector<double> dts, errors;
  for (double f : {0.04, 0.02, 0.01}) {
    s.dt_fraction = f;
    dts.push_back(f);
    errors.push_back(measureCollisions(s).restitution.rms);
  }
  return observedOrder(dts, errors);
}

// Velocity Verlet is second order, but the force jumps where a contact starts: a sample at
// face value makes the dashpot act for a whole step at onset, an O(dt) error. With the
// onset correction (contact_law.hpp) the damped collision is second order again; without
// it, first. Measured (docs/accuracy.md): 2.00 and 1.00.
TEST(ConvergenceOrder, VelocityVerletIsSecondOrderWithTheOnsetCorrection) {
  const double on = restitutionOrder(0.5, Integrator::kVelocityVerlet, true);
  const double off = restitutionOrder(0.5, Integrator::kVelocityVerlet, false);
  EXPECT_NEAR(on, 2.0, 0.2);
  EXPECT_NEAR(off, 1.0, 0.2);
}

// Symplectic Euler's dashpot sees a velocity half a step off the positions' time: first
// order for any damped contact, correction or not (measured 1.00).
TEST(ConvergenceOrder, SymplecticEulerIsFirstOrderOnADampedContact) {
  EXPECT_NEAR(restitutionOrder(0.5, Integrator::kSymplecticEuler, true), 1.0, 0.15);
}

// An elastic contact (e = 1) has no dashpot: what is left is the spring's onset and exit,
// which the edge corrections give their missed impulse, so the speed error of one
// collision falls as dt^4 (measured 3.97; without the corrections dt^3, measured 3.01).
// Symplectic Euler only reads its velocities half a step off, which free flight after the
// collision does not see, so it matches.
TEST(ConvergenceOrder, ElasticCollisionIsFourthOrderWithTheEdgeCorrections) {
  EXPECT_NEAR(restitutionOrder(1.0, Integrator::kVelocityVerlet, true), 4.0, 0.4);
  EXPECT_NEAR(restitutionOrder(1.0, Integrator::kVelocityVerlet, false), 3.0, 0.3);
  EXPECT_NEAR(restitutionOrder(1.0, Integrator::kSymplecticEuler, true), 4.0, 0.4);
}

const double kMass = kDensity * std::numbers::pi * kRadius * kRadius * 1.5e-3;  // [kg]

// Overdamped contacts: e = 0.01 and 0.05 need zeta above 1 with the clipped force; the
// rebound speed and the overlap time must match the independent reference at the default
// step. measureCollisions reports errors against clippedCollision; adding clippedCollision's
// own distance from the reference (reference_oscillator.hpp) bounds the error against it.
TEST(Overdamped, RestitutionAndOverlapTimeMatchTheReference) {
  for (double e : {0.01, 0.05}) {
    CollisionSetup s;
    s.law = test::makeLaw(e, 0.5);
    ASSERT_GT(s.law.zeta, 1.0) << "e = " << e << " must be overdamped";
    s.radius = kRadius;
    s.density = kDensity;
    s.dt_fraction = 0.02;
    const CollisionErrors c = measureCollisions(s);
    const reference::OneContact ref = reference::clippedContact(s.law.kn, kMass, e, s.speed);
    const ClippedCollision model = clippedCollision(s.law.zeta);
    const double omega0 = std::sqrt(s.law.kn / kMass);
    const double model_e = std::abs(model.restitution / e - 1.0);
    const double model_overlap = std::abs(model.overlap_duration / omega0 / ref.overlap_time - 1.0);
    // Measured 0.13 % and 0.20 %, overlap time 0.13 % and 0.16 % (docs/accuracy.md).
    EXPECT_LT(c.restitution.max_abs + model_e, 0.005) << "e = " << e;
    EXPECT_LT(c.overlap_time.max_abs + model_overlap, 0.005) << "e = " << e;
  }
}

// The oblique cases of the convergence study (gross sliding with the elastic cap,
// collision_cases.hpp): rebound angle and spin against Delta v_t = -mu J_el / m,
// Delta omega = 2 Delta v_t / R, over eight onset phases at the default step t_c/50. J_el
// comes from clippedCollision, pinned to the RK4 reference to 1e-8 (restitution_reference_test).
// Measured largest errors: angle 4.3e-5, 1.4e-4, 8.4e-5 and spin 5.1e-4, 5.2e-4, 4.7e-4
// for e = 0.1, 0.5, 0.9; a 2 % error in mu or J_el would show as 2e-2 in both.
TEST(ObliqueStudyCase, ReboundAngleAndSpinErrorsAreSmallAtTheDefaultStep) {
  for (double e : {0.1, 0.5, 0.9}) {
    CollisionSetup s;
    s.law = test::makeLaw(e, 0.5);
    s.radius = kRadius;
    s.density = kDensity;
    s.dt_fraction = 0.02;
    const CollisionErrors c = measureCollisions(s);
    EXPECT_LT(c.rebound_angle.max_abs, 5e-4) << "e = " << e;
    EXPECT_LT(c.spin.max_abs, 1e-3) << "e = " << e;
  }
}

// The end of a contact: the force is clipped at zero, never attractive. The wall may only
// push the disk up (v_y never decreases), and once the spring-dashpot sum reaches zero the
// disk leaves at constant speed while it still overlaps the wall, for the rest of the
// reference's overlap time.
TEST(EndOfContact, NoAttractionAndFreePartingWhileStillOverlapping) {
  for (double e : {0.01, 0.3}) {
    const ContactLaw law = test::makeLaw(e, 0.0);
    WorldConfig config = test::makeConfig(law, 0.02);
    config.walls = test::boxWalls(0.01, 0.01, false, false, true, false);
    World world(config);
    world.add({.x = 0.005, .y = 1.02 * kRadius, .vy = -1.0, .radius = kRadius, .density = kDensity});
    world.start();
    const Particles& p = world.particles();
    double previous_vy = p.vy[0];
    int free_overlapping_steps = 0;
    test::runUntil(world, 1000000, [&](const World&) {
      EXPECT_GE(p.vy[0], previous_vy - 1e-15) << "the wall pulled the disk back, e = " << e;
      if (p.y[0] < kRadius && p.vy[0] > 0 && p.vy[0] == previous_vy) ++free_overlapping_steps;
      previous_vy = p.vy[0];
      return p.y[0] > kRadius + 1e-5 && p.vy[0] > 0;
    });
    const reference::OneContact ref = reference::clippedContact(law.kn, kMass, e, 1.0);
    const double free_time = ref.overlap_time - ref.contact_time;
    EXPECT_NEAR(p.vy[0], e, 0.01 * e);
    ASSERT_GT(free_time / world.dt(), 3.0) << "the free parting must span several steps";
    // Steps parting freely while overlapping: the reference's share within two steps.
    EXPECT_NEAR(free_overlapping_steps, free_time / world.dt(), 2.0) << "e = " << e;
  }
}

// The core's stability limit (time_step.cpp) against a pile hit by the default projectile:
// just below it the run is stable, 30 % above it the step creates energy or blows up.
TEST(StabilityLimit, PileIsStableBelowTheCoreLimitAndNotAbove) {
  for (double e : {0.1, 0.5, 0.9}) {
    const SceneDef scene = readScene(std::string(CRATER_SOURCE_DIR) + "/scenes/default.yaml",
                                     {"contact.restitution=" + std::to_string(e)});
    const StabilityPoint probe = runStabilityPoint(scene, 1e6, 1.0, 0.02, 10);
    const double limit = probe.core_limit / probe.contact_time;
    const StabilityPoint below = runStabilityPoint(scene, 1e6, 1.0, 0.95 * limit, 60000);
    EXPECT_EQ(below.outcome, "stable") << "e = " << e << ", dt/t_c = " << below.dt_fraction
                                       << ", residual " << below.residual;
    const StabilityPoint above = runStabilityPoint(scene, 1e6, 1.0, 1.3 * limit, 60000);
    EXPECT_TRUE(above.outcome == "unstable" || above.outcome == "blow-up")
        << "e = " << e << ": " << above.outcome << " at dt/t_c = " << above.dt_fraction
        << ": the limit could be raised";
  }
}

}  // namespace
}  // namespace crater
