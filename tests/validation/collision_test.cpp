// Head-on collisions against the independent reference of the clipped spring-dashpot
// (reference_oscillator.hpp, from k, m* and e only): restitution within 0.5 % of the e
// asked, contact time within 1 % of the reference's.
#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.hpp"
#include "validation/reference_oscillator.hpp"

namespace crater {
namespace {

constexpr double kRadius = 0.75e-3;     // m
constexpr double kDensity = 2500.0;     // kg/m^3
constexpr double kSpeed = 1.0;          // m/s, each disk

struct Measured {
  double restitution = 0.0;
  double contact_time = 0.0;
};

// Records (t, overlap, normal force) each step and finds contact start (overlap crosses 0)
// and end (force crosses 0) by linear interpolation between steps, so the contact time is
// resolved below one step.
class ContactClock {
 public:
  void sample(double t, double delta, double force) {
    if (!started_ && delta > 0.0 && have_prev_) {
      start_ = prev_t_ + (t - prev_t_) * (-prev_delta_) / (delta - prev_delta_);
      started_ = true;
    } else if (started_ && !ended_ && force <= 0.0) {
      end_ = prev_t_ + (t - prev_t_) * prev_force_ / (prev_force_ - force);
      ended_ = true;
    }
    prev_t_ = t;
    prev_delta_ = delta;
    prev_force_ = force;
    have_prev_ = true;
  }
  bool ended() const { return ended_; }
  double duration() const { return end_ - start_; }

 private:
  bool have_prev_ = false, started_ = false, ended_ = false;
  double prev_t_ = 0, prev_delta_ = 0, prev_force_ = 0, start_ = 0, end_ = 0;
};

double springDashpotForce(const ContactLaw& law, double gamma, double delta, double vn) {
  return delta > 0.0 ? law.kn * delta + gamma * vn : -1.0;
}

Measured diskOnDisk(double e, double dt_fraction) {
  const ContactLaw law = test::makeLaw(e, 0.5);
  World world(test::makeConfig(law, dt_fraction));
  const double gap = 0.05 * kRadius;
  world.add({.x = -kRadius - gap, .y = 0, .vx = kSpeed, .radius = kRadius, .density = kDensity});
  world.add({.x = kRadius + gap, .y = 0, .vx = -kSpeed, .radius = kRadius, .density = kDensity});
  world.start();
  const Particles& p = world.particles();
  const double m_eff = 0.5 * p.mass[0];
  const double gamma = reference::clippedGamma(law.kn, m_eff, e);  // the clock's end of contact
  ContactClock clock;
  test::runUntil(world, 1000000, [&](const World& w) {
    const double delta = 2 * kRadius - (p.x[1] - p.x[0]);
    clock.sample(w.time(), delta, springDashpotForce(law, gamma, delta, p.vx[0] - p.vx[1]));
    return clock.ended() && delta < 0.0;
  });
  return {(p.vx[1] - p.vx[0]) / (2 * kSpeed), clock.duration()};
}

Measured diskOnWall(double e, double dt_fraction) {
  const ContactLaw law = test::makeLaw(e, 0.5);
  WorldConfig config = test::makeConfig(law, dt_fraction);
  config.walls = test::boxWalls(0.01, 0.01, false, false, true, false);
  World world(config);
  world.add({.x = 0.005, .y = 1.05 * kRadius, .vy = -kSpeed, .radius = kRadius, .density = kDensity});
  world.start();
  const Particles& p = world.particles();
  const double gamma = reference::clippedGamma(law.kn, p.mass[0], e);
  ContactClock clock;
  test::runUntil(world, 1000000, [&](const World& w) {
    const double delta = kRadius - p.y[0];
    clock.sample(w.time(), delta, springDashpotForce(law, gamma, delta, -p.vy[0]));
    return clock.ended() && delta < 0.0;
  });
  return {p.vy[0] / kSpeed, clock.duration()};
}

// The reference's clipped contact time at the law's k_n (test::makeLaw).
double expectedContactTime(double e, double effective_mass) {
  const ContactLaw law = test::makeLaw(e, 0.5);
  return reference::clippedContact(law.kn, effective_mass, e, kSpeed).contact_time;
}

class HeadOn : public ::testing::TestWithParam<double> {};

TEST_P(HeadOn, DiskOnDiskRestitutionAndContactTime) {
  const double e = GetParam();
  const Measured m = diskOnDisk(e, 0.02);
  const double mass = kDensity * M_PI * kRadius * kRadius * 1.5e-3;
  EXPECT_NEAR(m.restitution, e, 0.005 * e) << "e = " << e;
  const double tc = expectedContactTime(e, 0.5 * mass);
  EXPECT_NEAR(m.contact_time, tc, 0.01 * tc) << "e = " << e;
}

TEST_P(HeadOn, DiskOnWallRestitutionAndContactTime) {
  const double e = GetParam();
  const Measured m = diskOnWall(e, 0.02);
  const double mass = kDensity * M_PI * kRadius * kRadius * 1.5e-3;
  EXPECT_NEAR(m.restitution, e, 0.005 * e) << "e = " << e;
  const double tc = expectedContactTime(e, mass);
  EXPECT_NEAR(m.contact_time, tc, 0.01 * tc) << "e = " << e;
}

INSTANTIATE_TEST_SUITE_P(Restitutions, HeadOn, ::testing::Values(0.1, 0.3, 0.5, 0.7, 0.9, 1.0));

// Without the onset correction the dashpot acts for a whole step at contact start, and the
// error is first order in dt: the correction must make it several times smaller.
TEST(HeadOnOnset, CorrectionReducesTheRestitutionError) {
  const double e = 0.3;
  ContactLaw law = test::makeLaw(e, 0.0);
  auto error = [&](bool correction) {
    law.onset_correction = correction;
    double worst = 0.0;
    // Several onset phases: start gaps that are not multiples of v dt.
    for (double gap : {0.013, 0.031, 0.047, 0.071}) {
      World world(test::makeConfig(law, 0.02));
      world.add({.x = -kRadius - gap * kRadius, .vx = kSpeed, .radius = kRadius});
      world.add({.x = kRadius + gap * kRadius, .vx = -kSpeed, .radius = kRadius});
      world.start();
      const Particles& p = world.particles();
      test::runUntil(world, 100000, [&](const World&) {
        return p.x[1] - p.x[0] > 2 * kRadius && p.vx[1] > p.vx[0];
      });
      worst = std::max(worst, std::abs((p.vx[1] - p.vx[0]) / (2 * kSpeed) - e));
    }
    return worst;
  };
  const double corrected = error(true);
  const double plain = error(false);
  EXPECT_LT(corrected, 0.25 * plain) << "corrected " << corrected << ", plain " << plain;
}

}  // namespace
}  // namespace crater
