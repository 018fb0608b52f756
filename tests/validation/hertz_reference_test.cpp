// The Hertz law's derived quantities (core/hertz_model.hpp, the Hertz step of
// core/time_step.hpp) pinned to the independent reference of reference_hertz.hpp: an RK4
// integration in SI units and the closed forms of Johnson's ch. 11, from E*, R*, m*, v0 and
// the dashpot only. The reference itself is checked first against its closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/hertz_model.hpp"
#include "core/time_step.hpp"
#include "validation/reference_hertz.hpp"

namespace crater {
namespace {

// Glass (E = 63 GPa, nu = 0.24): two 1.5 mm disks, 1.5 mm thick, E* = E / (2 (1 - nu^2)).
constexpr double kYoungs = 6.3e10;  // Pa
constexpr double kPoisson = 0.24;
const double kEStar = kYoungs / (2.0 * (1.0 - kPoisson * kPoisson));
constexpr double kRStar = 0.375e-3;  // m, R/2
const double kMass = 0.5 * 2500.0 * std::numbers::pi * 0.75e-3 * 0.75e-3 * 1.5e-3;  // m*, kg

// The reference's own error at its step (h^(5/4) near contact, from the dashpot's
// x^(1/4)) is about 1e-8; the engine's model is closer still.
constexpr double kClose = 1e-6;

TEST(HertzReference, UndampedMatchesTheClosedForms) {
  for (const double v : {0.1, 2.0, 35.0}) {
    for (const double m : {kMass, 40.0 * kMass}) {
      const reference::HertzContact c = reference::integrateHertz(kEStar, kRStar, m, 0.0, v, 100000);
      const double tc = reference::closedFormContactTime(kEStar, kRStar, m, v);
      const double dmax = reference::closedFormMaxOverlap(kEStar, kRStar, m, v);
      EXPECT_NEAR(c.restitution, 1.0, 1e-9) << "v = " << v;
      EXPECT_NEAR(c.contact_time, tc, 1e-9 * tc) << "v = " << v;
      EXPECT_NEAR(c.max_overlap, dmax, 1e-9 * dmax) << "v = " << v;
    }
  }
  // Johnson's 2.94 delta_max / v, and the t_c ~ v^(-1/5) of the closed form, by the RK4.
  EXPECT_NEAR(reference::contactTimeConstant(), 2.94, 0.005);
  const double slow = reference::integrateHertz(kEStar, kRStar, kMass, 0.0, 1.0, 100000).contact_time;
  const double fast = reference::integrateHertz(kEStar, kRStar, kMass, 0.0, 32.0, 100000).contact_time;
  EXPECT_NEAR(slow / fast, 2.0, 1e-8);  // 32^(1/5) = 2
}

// With the Tsuji dashpot gamma = alpha sqrt(m* K) delta^(1/4) the rebound does not depend
// on the impact speed, the mass or the stiffness: the reason that dashpot is used.
TEST(HertzReference, TsujiRestitutionIsTheSameAtEverySpeedAndMass) {
  const double alpha = 0.6;
  const double e0 = reference::integrateHertz(kEStar, kRStar, kMass,
                                              reference::tsujiCoefficient(alpha, kEStar, kRStar, kMass), 1.0)
                        .restitution;
  EXPECT_LT(e0, 0.9);
  for (const double v : {0.05, 35.0}) {
    for (const double m : {kMass, 100.0 * kMass}) {
      const double c = reference::tsujiCoefficient(alpha, kEStar, 3.0 * kRStar, m);
      const double e = reference::integrateHertz(kEStar, 3.0 * kRStar, m, c, v).restitution;
      EXPECT_NEAR(e, e0, 1e-7) << "v = " << v << ", m = " << m;
    }
  }
}

TEST(HertzModel, ClosedFormsMatchTheReference) {
  EXPECT_NEAR(hertzContactTimeFactor(), reference::contactTimeConstant(), 1e-10);
  for (const double v : {0.3, 35.0}) {
    const reference::HertzContact c = reference::integrateHertz(kEStar, kRStar, kMass, 0.0, v, 100000);
    EXPECT_NEAR(hertzContactTime(kMass, kRStar, kEStar, v), c.contact_time, 1e-9 * c.contact_time);
    EXPECT_NEAR(hertzMaxOverlap(kMass, kRStar, kEStar, v), c.max_overlap, 1e-9 * c.max_overlap);
    // The same as t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5), 2.868 = 2.943 (15/16)^(2/5).
    const double form = std::pow(kMass * kMass / (kRStar * kEStar * kEStar * v), 0.2);
    EXPECT_NEAR(c.contact_time / form, 2.868, 5e-4);
  }
}

TEST(HertzModel, DampedCollisionMatchesTheReference) {
  const double v = 3.0;
  const double unit = hertzTimeUnit(kMass, hertzCoefficient(kEStar, kRStar), v);
  for (const double alpha : {0.0, 0.05, 0.57, 2.8, 12.0}) {
    const HertzCollision engine = clippedHertzCollision(alpha);
    const double c = reference::tsujiCoefficient(alpha, kEStar, kRStar, kMass);
    const reference::HertzContact ref = reference::integrateHertz(kEStar, kRStar, kMass, c, v);
    EXPECT_NEAR(engine.restitution, ref.restitution, kClose * ref.restitution) << "alpha " << alpha;
    EXPECT_NEAR(engine.duration * unit, ref.contact_time, kClose * ref.contact_time) << "alpha " << alpha;
    EXPECT_NEAR(engine.max_overlap * v * unit, ref.max_overlap, kClose * ref.max_overlap) << "alpha " << alpha;
  }
}

// The engine's alpha(e) rebounds, in the reference, at the e asked; the reference's own
// inversion agrees.
TEST(HertzModel, DampingGivesTheRestitutionAsked) {
  EXPECT_EQ(hertzDampingForRestitution(1.0), 0.0);
  for (const double e : {0.05, 0.3, 0.5, 0.9, 0.99}) {
    const double alpha = hertzDampingForRestitution(e);
    const double c = reference::tsujiCoefficient(alpha, kEStar, kRStar, kMass);
    EXPECT_NEAR(reference::integrateHertz(kEStar, kRStar, kMass, c, 2.0).restitution, e, kClose * e) << "e " << e;
    EXPECT_NEAR(alpha, reference::clippedTsujiAlpha(e, 50000), 1e-5 * alpha) << "e " << e;
  }
}

// The closed-form Tsuji/Antypov-Elliott damping rebounds harder than it asks once the
// force is clipped at zero (the attractive tail it assumes is cut off), which is why the
// engine finds alpha(e) from the clipped collision instead. The measured figures are printed.
TEST(HertzModel, ClosedFormTsujiDampingOvershootsWhenClipped) {
  for (const double e : {0.1, 0.5, 0.9}) {
    const double alpha = reference::closedFormTsujiAlpha(e);
    const double c = reference::tsujiCoefficient(alpha, kEStar, kRStar, kMass);
    const double real = reference::integrateHertz(kEStar, kRStar, kMass, c, 2.0).restitution;
    std::printf("closed-form Tsuji damping: e asked %.2f, clipped rebound %.4f\n", e, real);
    EXPECT_GT(real, e) << "e " << e;
    EXPECT_LT(alpha, hertzDampingForRestitution(e)) << "e " << e;
  }
}

TEST(HertzModel, EffectiveConstantsAndMindlinRatio) {
  EXPECT_DOUBLE_EQ(hertzEffectiveModulus(kYoungs, kPoisson, kYoungs, kPoisson), kEStar);
  // A rigid partner (E -> infinity) leaves E / (1 - nu^2).
  EXPECT_NEAR(hertzEffectiveModulus(kYoungs, kPoisson, 1e300, 0.3), kYoungs / (1 - kPoisson * kPoisson), 1.0);
  EXPECT_DOUBLE_EQ(hertzEffectiveModulus(2e11, 0.3, kYoungs, kPoisson), hertzEffectiveModulus(kYoungs, kPoisson, 2e11, 0.3));
  const double shear = kYoungs / (2.0 * (1.0 + kPoisson));
  EXPECT_NEAR(mindlinEffectiveShear(kYoungs, kPoisson, kYoungs, kPoisson), shear / (2.0 * (2.0 - kPoisson)), 1e-6);
  for (const double nu : {0.0, 0.24, 0.3, 0.45}) {
    const double ratio = mindlinStiffnessRatio(hertzEffectiveModulus(kYoungs, nu, kYoungs, nu),
                                               mindlinEffectiveShear(kYoungs, nu, kYoungs, nu));
    EXPECT_NEAR(ratio, 2.0 * (1.0 - nu) / (2.0 - nu), 1e-14) << "nu " << nu;
  }
  EXPECT_NEAR(hertzDampingRatio(std::sqrt(6.0)), 1.0, 1e-15);
}

// The Hertz step at speed v: the contact time is the reference's, the normal mode the
// tangent stiffness 2 E* sqrt(R* delta_max) over m*, and the limit the lesser of the damped
// normal mode's and the Mindlin mode's (k_t / k_n about 0.86, contact point 3x as mobile),
// which is the lesser for an elastic contact.
TEST(HertzTimeStep, ContactTimeAndLimitAtTheImpactSpeed) {
  const double ratio = 2.0 * (1.0 - kPoisson) / (2.0 - kPoisson);
  for (const double e : {0.5, 1.0}) {
    const double alpha = hertzDampingForRestitution(e);
    for (const double v : {1.0, 35.0}) {
      const PairTimescale t = hertzPairTimescale({kMass, kRStar, kEStar, ratio, alpha, v});
      const double c = reference::tsujiCoefficient(alpha, kEStar, kRStar, kMass);
      const reference::HertzContact ref = reference::integrateHertz(kEStar, kRStar, kMass, c, v);
      EXPECT_NEAR(t.contact_time, ref.contact_time, kClose * ref.contact_time);
      const double tc_undamped = reference::closedFormContactTime(kEStar, kRStar, kMass, v);
      EXPECT_NEAR(t.half_period, tc_undamped, 1e-12 * tc_undamped);
      const double dmax = reference::closedFormMaxOverlap(kEStar, kRStar, kMass, v);
      const double omega = std::sqrt(2.0 * kEStar * std::sqrt(kRStar * dmax) / kMass);
      EXPECT_NEAR(t.omega0, omega, 1e-12 * omega);
      // Modes of a hexagonal packing: normal sqrt(3) omega with damping ratio
      // sqrt(3) alpha / sqrt(6), stable below (2 / w) (sqrt(1 + 4 z^2) - 2 z); tangential
      // sqrt(3) sqrt(3 k_t / m*), undamped, stable below 2 / w.
      const double z = std::sqrt(3.0) * alpha / std::sqrt(6.0);
      const double normal_dt = 2.0 / (std::sqrt(3.0) * omega) * (std::sqrt(1.0 + 4.0 * z * z) - 2.0 * z);
      const double tangential_dt = 2.0 / (std::sqrt(3.0) * omega * std::sqrt(3.0 * ratio));
      const double limit = std::min(normal_dt, tangential_dt);
      EXPECT_NEAR(t.critical_dt, limit, 1e-12 * limit) << "e " << e << ", v " << v;
      if (e == 1.0) {
        EXPECT_EQ(limit, tangential_dt);
      }
      EXPECT_LT(t.critical_dt, 0.2 * t.contact_time);
    }
  }
  const PairTimescale slow = hertzPairTimescale({kMass, kRStar, kEStar, ratio, 0.0, 1.0});
  const PairTimescale fast = hertzPairTimescale({kMass, kRStar, kEStar, ratio, 0.0, 32.0});
  EXPECT_NEAR(slow.contact_time / fast.contact_time, 2.0, 1e-9);
  EXPECT_NEAR(slow.critical_dt / fast.critical_dt, 2.0, 1e-9);
}

}  // namespace
}  // namespace crater
