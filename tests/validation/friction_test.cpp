// Friction against closed forms: oblique impacts swept through the gross-sliding threshold
// (PHYSICS-NOTES.md) with either Coulomb cap (scene key contact.friction_cap), and a disk
// sliding on a floor until it rolls.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"
#include "support/test_support.hpp"
#include "validation/reference_oscillator.hpp"

namespace crater {
namespace {

constexpr double kRadius = 0.75e-3;
constexpr double kDensity = 2500.0;

const double kMass = kDensity * M_PI * kRadius * kRadius * 1.5e-3;  // [kg], 1.5 mm thick

// J_el / m of a disk hitting the wall at v_n [m/s], from the reference (k_n of makeLaw).
double elasticImpulsePerMass(double e, double vn) {
  const double kn = test::makeLaw(e, 0.0).kn;
  return reference::clippedContact(kn, kMass, e, vn).elastic_impulse / kMass;
}

struct ObliqueResult {
  double delta_vt = 0.0;     // change of the tangential velocity [m/s]
  double delta_omega = 0.0;  // change of the spin [rad/s]
  double restitution = 0.0;
  double rebound_angle = 0.0;  // of the exit velocity from the normal [rad]
  int contact_steps = 0;       // steps with the disk touching the floor
  int slipping_steps = 0;      // of them, steps in which the slider moved
};

// A disk moving in +x hits the floor at normal speed vn with tan(theta) = vt / vn.
ObliqueResult obliqueImpact(double e, double mu, FrictionCap cap, double tan_theta) {
  const ContactLaw law = test::makeLaw(e, mu, cap);
  WorldConfig config = test::makeConfig(law, 0.02);
  config.walls = test::boxWalls(1.0, 1.0, false, false, true, false);
  World world(config);
  const double vn = 1.0;
  world.add({.x = 0.1, .y = 1.02 * kRadius, .vx = tan_theta * vn, .vy = -vn, .radius = kRadius,
             .density = kDensity});
  world.start();
  const Particles& p = world.particles();
  const double vx0 = p.vx[0];
  ObliqueResult r;
  test::runUntil(world, 1000000, [&](const World& w) {
    if (w.lastForces().contacts > 0) {
      ++r.contact_steps;
      if (w.lastForces().slip_dissipation > 0.0) ++r.slipping_steps;
    }
    return p.y[0] > 1.05 * kRadius;
  });
  r.delta_vt = p.vx[0] - vx0;
  r.delta_omega = p.omega[0];
  r.restitution = p.vy[0] / vn;
  r.rebound_angle = std::atan2(p.vx[0], p.vy[0]);
  return r;
}

// Gross sliding (tan(theta) > 3 mu (1 + e)): the slider carries mu times the normal
// impulse it is capped by. Capped by the whole normal force, that impulse is m (1 + e) v_n:
//   delta v_t = -mu (1 + e) v_n,  delta omega = -2 mu (1 + e) v_n / R.
TEST(ObliqueImpact, TotalCapMatchesTheClosedForm) {
  for (double e : {0.3, 0.5, 0.9}) {
    const double mu = 0.3;
    const double tan_theta = 50.0;
    ASSERT_GT(tan_theta, 3 * mu * (1 + e));
    const ObliqueResult r = obliqueImpact(e, mu, FrictionCap::kTotal, tan_theta);
    const double expected_vt = -mu * (1 + e) * 1.0;
    const double expected_omega = -2.0 * mu * (1 + e) * 1.0 / kRadius;
    EXPECT_NEAR(r.delta_vt, expected_vt, 0.01 * std::abs(expected_vt)) << "e = " << e;
    EXPECT_NEAR(r.delta_omega, expected_omega, 0.01 * std::abs(expected_omega)) << "e = " << e;
  }
}

// Capped by the elastic force only (seed eq. 3), the impulse is the elastic one,
// J_el = integral k delta dt, from the independent reference (reference_oscillator.hpp).
TEST(ObliqueImpact, ElasticCapMatchesTheClosedFormWithElasticImpulse) {
  for (double e : {0.3, 0.5, 0.9}) {
    const double mu = 0.3;
    const ObliqueResult r = obliqueImpact(e, mu, FrictionCap::kElastic, 50.0);
    const double impulse = elasticImpulsePerMass(e, 1.0);  // [m/s], v_n = 1 m/s
    EXPECT_NEAR(r.delta_vt, -mu * impulse, 0.01 * mu * impulse) << "e = " << e;
    EXPECT_NEAR(r.delta_omega, -2.0 * mu * impulse / kRadius, 0.01 * 2.0 * mu * impulse / kRadius)
        << "e = " << e;
    EXPECT_NEAR(r.restitution, e, 0.005 * e);
  }
}

// What holds at every angle of incidence (disk on a wall, I = m R^2 / 2, v_n = 1 m/s):
// the angular momentum about the contact point is kept, so Delta omega R = 2 Delta v_t;
// Coulomb's |F_t| <= mu F_cap bounds |Delta v_t| by mu J (J the impulse the cap is taken
// from, per unit mass); and |Delta v_t| does not fall as tan(theta) grows.
void expectEveryAngleHolds(const ObliqueResult& r, double mu_j, double& previous, double tan_theta) {
  EXPECT_NEAR(r.delta_omega * kRadius, 2.0 * r.delta_vt, 1e-9 * std::abs(r.delta_vt))
      << "tan(theta) = " << tan_theta;
  EXPECT_LE(std::abs(r.delta_vt), mu_j * (1.0 + 1e-3)) << "tan(theta) = " << tan_theta;
  EXPECT_GE(std::abs(r.delta_vt), previous * (1.0 - 1e-9)) << "tan(theta) = " << tan_theta;
  previous = std::abs(r.delta_vt);
}

// Well below the gross-sliding threshold the contact sticks for most of its duration, the
// impulse stays below mu J, and the contact point's tangential velocity v_t + 3 Delta v_t
// ends between stopped (|Delta v_t| = v_t / 3, the rigid sticking limit) and fully
// reversed (2 v_t / 3, an elastic tangential spring giving back all it stored): the
// reversal of Maw, Barber and Fawcett (1976). Measured 0.50-0.66 v_t.
void expectSticking(const ObliqueResult& r, double mu_j, double tan_theta) {
  EXPECT_LT(2 * r.slipping_steps, r.contact_steps) << "tan(theta) = " << tan_theta;
  EXPECT_LT(std::abs(r.delta_vt), 0.95 * mu_j) << "tan(theta) = " << tan_theta;
  EXPECT_GT(std::abs(r.delta_vt), tan_theta / 3.0) << "tan(theta) = " << tan_theta;
  EXPECT_LT(std::abs(r.delta_vt), 2.0 * tan_theta / 3.0) << "tan(theta) = " << tan_theta;
}

// Gross sliding: Delta v_t = -mu J, Delta omega = -2 mu J / R, and the rebound leaves at
// atan((tan(theta) - mu J) / e) from the normal.
void expectGrossSliding(const ObliqueResult& r, double e, double mu_j, double tan_theta,
                        double tolerance) {
  EXPECT_NEAR(r.delta_vt, -mu_j, tolerance * mu_j) << "tan(theta) = " << tan_theta;
  EXPECT_NEAR(r.delta_omega, -2.0 * mu_j / kRadius, tolerance * 2.0 * mu_j / kRadius)
      << "tan(theta) = " << tan_theta;
  const double angle = std::atan2(tan_theta - mu_j, e);
  EXPECT_NEAR(r.rebound_angle, angle, tolerance * angle) << "tan(theta) = " << tan_theta;
}

// The sweeps below set the cap on the law; a scene sets it with contact.friction_cap
// (default elastic, the seed's eq. 3), for the grains and the walls alike.
TEST(ObliqueSweep, SceneKeySelectsTheCapOfBothLaws) {
  const std::string scene = std::string(CRATER_SOURCE_DIR) + "/scenes/default.yaml";
  const WorldConfig plain = worldConfigFor(readScene(scene));
  EXPECT_EQ(plain.body_law.cap, FrictionCap::kElastic);
  EXPECT_EQ(plain.wall_law.cap, FrictionCap::kElastic);
  const WorldConfig total = worldConfigFor(readScene(scene, {"contact.friction_cap=total"}));
  EXPECT_EQ(total.body_law.cap, FrictionCap::kTotal);
  EXPECT_EQ(total.wall_law.cap, FrictionCap::kTotal);
}

// tan(theta) through the threshold 3 mu J_el / (m v_n) of the elastic cap (1.29 at e = 0.5,
// mu = 0.3). The cap k_n delta starts at zero with the overlap, so the spring is on it from
// the first step (k_t tan(theta) > mu k_n): above the threshold every contact step slides
// and the closed form holds (measured 4.4e-4 below it, the step's error). The sliding lasts
// down to 0.8 of the threshold, as the shrinking cap keeps the spring on it once the contact
// point would stop; from 0.4 of it down, the contact sticks.
TEST(ObliqueSweep, ElasticCapSlidesAboveTheThresholdAndSticksWellBelow) {
  const double e = 0.5, mu = 0.3;
  const double mu_j = mu * elasticImpulsePerMass(e, 1.0);
  const double threshold = 3.0 * mu_j;
  double previous = 0.0;
  for (double f : {0.1, 0.2, 0.4, 0.6, 1.1, 1.5, 3.0, 10.0}) {
    const double tan_theta = f * threshold;
    const ObliqueResult r = obliqueImpact(e, mu, FrictionCap::kElastic, tan_theta);
    expectEveryAngleHolds(r, mu_j, previous, tan_theta);
    if (f <= 0.4) expectSticking(r, mu_j, tan_theta);
    if (f > 1.0) {
      EXPECT_EQ(r.slipping_steps, r.contact_steps) << "tan(theta) = " << tan_theta;
      expectGrossSliding(r, e, mu_j, tan_theta, 5e-3);
    }
  }
}

// tan(theta) through the threshold 3 mu (1 + e) of the total cap (1.35 at e = 0.5, mu = 0.3).
// The cap mu (k_n delta + gamma v_n) is mu gamma v_n at first touch, while the spring starts
// from zero: the contact sticks at its onset until k_t xi reaches the cap, which takes a
// time proportional to 1 / tan(theta), and the impulse falls short of mu (1 + e) m v_n by a
// share that shrinks as 1 / tan^2(theta) (measured 10.4 % at the threshold, 3.1 % at twice
// it, 0.4 % at five times): the closed form holds within 1 % from five times the threshold.
TEST(ObliqueSweep, TotalCapSlidesAboveTheThresholdAndSticksWellBelow) {
  const double e = 0.5, mu = 0.3;
  const double mu_j = mu * (1.0 + e);
  const double threshold = 3.0 * mu_j;
  double previous = 0.0;
  for (double f : {0.1, 0.2, 0.4, 1.0, 2.0, 5.0, 10.0}) {
    const double tan_theta = f * threshold;
    const ObliqueResult r = obliqueImpact(e, mu, FrictionCap::kTotal, tan_theta);
    expectEveryAngleHolds(r, mu_j, previous, tan_theta);
    if (f <= 0.4) expectSticking(r, mu_j, tan_theta);
    if (f >= 5.0) expectGrossSliding(r, e, mu_j, tan_theta, 1e-2);
  }
}

// A disk put on the floor with speed v0 and no spin slides, friction spins it up, and it
// rolls at 2/3 v0 from t = v0 / (3 mu g) on (I = m R^2 / 2): while it slides, friction
// mu m g slows it by mu g and spins it up by 2 mu g / R, so its slip v + omega R falls as
// v0 - 3 mu g t. The roll time is where the slip first reaches zero (between two steps,
// interpolated); the final 2/3 v0 alone holds whatever mu is (angular momentum about the
// contact point), the roll time does not.
TEST(SlidingDisk, RollsAtTwoThirdsOfItsSpeedFromTheSlipToRollTime) {
  const double mu = 0.4, v0 = 0.5, g = 9.81;
  const ContactLaw law = test::makeLaw(0.5, mu);
  WorldConfig config = test::makeConfig(law, 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(10.0, 1.0, false, false, true, false);
  World world(config);
  // Start at the static overlap m g / k_n so that no bounce disturbs the slide.
  world.add({.x = 0.01, .y = kRadius - kMass * g / law.kn, .vx = v0, .radius = kRadius,
             .density = kDensity});
  world.start();
  const Particles& p = world.particles();
  const double t_roll = v0 / (3 * mu * g);
  double rolled_at = -1.0, previous_slip = v0, previous_t = 0.0, speed_at_half = 0.0;
  test::runUntil(world, 100000000, [&](const World& w) {
    const double slip = p.vx[0] + p.omega[0] * kRadius;
    if (rolled_at < 0.0 && slip <= 0.0) {
      rolled_at = previous_t + (w.time() - previous_t) * previous_slip / (previous_slip - slip);
    }
    if (speed_at_half == 0.0 && w.time() >= 0.5 * t_roll) speed_at_half = p.vx[0];
    previous_slip = slip;
    previous_t = w.time();
    return w.time() > 1.5 * t_roll;
  });
  ASSERT_GT(rolled_at, 0.0) << "the disk never stopped slipping";
  // Measured: the roll time within 1e-9 of v0 / (3 mu g); a 2 % error in mu moves it 2 %.
  EXPECT_NEAR(rolled_at, t_roll, 1e-4 * t_roll);
  EXPECT_NEAR(speed_at_half, v0 - mu * g * 0.5 * t_roll, 1e-4 * v0) << "deceleration mu g";
  EXPECT_NEAR(p.vx[0], 2.0 / 3.0 * v0, 0.01 * 2.0 / 3.0 * v0);
  // Rolling without slip: v = -omega R.
  EXPECT_NEAR(-p.omega[0] * kRadius, p.vx[0], 0.01 * p.vx[0]);
}

}  // namespace
}  // namespace crater
