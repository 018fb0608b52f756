// Friction against closed forms: an oblique impact in gross sliding, and a disk sliding on
// a floor until it rolls.
#include <gtest/gtest.h>

#include <cmath>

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
  test::runUntil(world, 1000000, [&](const World&) { return p.y[0] > 1.05 * kRadius; });
  return {p.vx[0] - vx0, p.omega[0], p.vy[0] / vn};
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

// A disk put on the floor with speed v0 and no spin slides, friction spins it up, and it
// rolls at 2/3 v0 from t = v0 / (3 mu g) on (I = m R^2 / 2).
TEST(SlidingDisk, EndsRollingAtTwoThirdsOfItsSpeed) {
  const double mu = 0.4, v0 = 0.5, g = 9.81;
  const ContactLaw law = test::makeLaw(0.5, mu);
  WorldConfig config = test::makeConfig(law, 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(10.0, 1.0, false, false, true, false);
  World world(config);
  // Start at the static overlap m g / k_n so that no bounce disturbs the slide.
  const double mass = kDensity * M_PI * kRadius * kRadius * 1.5e-3;
  world.add({.x = 0.01, .y = kRadius - mass * g / law.kn, .vx = v0, .radius = kRadius,
             .density = kDensity});
  world.start();
  const Particles& p = world.particles();
  const double t_roll = v0 / (3 * mu * g);
  test::runUntil(world, 100000000, [&](const World& w) { return w.time() > 1.5 * t_roll; });
  EXPECT_NEAR(p.vx[0], 2.0 / 3.0 * v0, 0.01 * 2.0 / 3.0 * v0);
  // Rolling without slip: v = -omega R.
  EXPECT_NEAR(-p.omega[0] * kRadius, p.vx[0], 0.01 * p.vx[0]);
}

}  // namespace
}  // namespace crater
