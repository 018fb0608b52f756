// The Hertz law in the engine (contact.model: hertz), through the scene as a user writes
// it, against the independent reference of reference_hertz.hpp: a head-on collision of two
// disks and a disk on a wall at the default step (dt_fraction 0.02 of t_c at the expected
// impact speed), contact time and deepest overlap within 1 % and restitution within 0.5 %;
// a sliding oblique impact; the energy balance of an elastic frictional collision; and the
// same bits on 1, 2, 3 and 4 threads. Until the force loops take the Hertz law, the world
// configuration refuses such a scene and these tests report themselves skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "run/scene_world.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"
#include "validation/reference_hertz.hpp"

namespace crater {
namespace {

constexpr double kRadius = 0.75e-3;   // m
constexpr double kDensity = 2500.0;   // kg/m^3
constexpr double kThickness = 1.5e-3; // m (the scene's default)
constexpr double kYoungs = 6.3e10;    // Pa
constexpr double kPoisson = 0.24;
const double kMass = kDensity * std::numbers::pi * kRadius * kRadius * kThickness;
const double kEStar = kYoungs / (2.0 * (1.0 - kPoisson * kPoisson));

std::string contactLine(double e, double mu) {
  return "contact: {model: hertz, youngs_modulus: " + std::to_string(kYoungs) +
         ", poisson: " + std::to_string(kPoisson) + ", restitution: " + std::to_string(e) +
         ", friction: " + std::to_string(mu) + "}\n";
}

/// Two disks head on at +-v along x, free space, no gravity.
std::string headOnScene(double e, double mu, double v) {
  const double gap = 0.05 * kRadius;
  return "name: hertz-head-on\ngravity: [0, 0]\n" + contactLine(e, mu) + "bodies:\n  - {x: " +
         std::to_string(-kRadius - gap) + ", y: 0, radius: " + std::to_string(kRadius) +
         ", vx: " + std::to_string(v) + "}\n  - {x: " + std::to_string(kRadius + gap) +
         ", y: 0, radius: " + std::to_string(kRadius) + ", vx: " + std::to_string(-v) + "}\n" +
         "time: {end: 1}\n";
}

/// One disk onto the floor of a box at velocity (vx, -vy), no gravity.
std::string wallScene(double e, double mu, double vx, double vy) {
  return "name: hertz-wall\ngravity: [0, 0]\n" + contactLine(e, mu) +
         "domain: {width: 0.01, height: 0.01}\nwalls: {left: false, right: false}\n"
         "bodies:\n  - {x: 0.005, y: " + std::to_string(1.05 * kRadius) + ", radius: " +
         std::to_string(kRadius) + ", vx: " + std::to_string(vx) + ", vy: " + std::to_string(-vy) +
         "}\ntime: {end: 1}\n";
}

/// The world of a scene text, or nothing while the Hertz law is refused.
std::unique_ptr<World> hertzWorld(const std::string& text, int threads = 1) {
  const SceneDef scene = parseScene(text, "hertz-test.yaml");
  try {
    worldConfigFor(scene);
  } catch (const InputError& e) {
    if (std::string(e.what()).find("the force loops take the linear law only") != std::string::npos) return nullptr;
    throw;
  }
  std::unique_ptr<World> world = buildSceneWorld(scene, {}, true, {}, threads).world;
  world->start();
  return world;
}

#define HERTZ_WORLD(name, ...)                                                               \
  std::unique_ptr<World> name = hertzWorld(__VA_ARGS__);                                     \
  if (!name) GTEST_SKIP() << "contact.model: hertz is refused: the force loops do not have it yet"

/// One contact measured from the bodies' motion: its start (overlap crossing zero) and end
/// (the reference law's force crossing zero) interpolated between steps, the deepest overlap
/// from a parabola through the three samples about the deepest one.
struct ContactRecord {
  double start = -1.0, end = -1.0, max_overlap = 0.0, restitution = 0.0;
};

template <class Overlap, class Speed>
ContactRecord record(World& world, double dashpot, double k, Overlap overlap, Speed approach) {
  ContactRecord r;
  double prev_t = world.time(), prev_d = overlap(), prev_f = -1.0;
  double d_before = -1.0;  // the sample before the previous one
  const double entry = approach();
  for (int n = 0; n < 1000000 && r.end < 0.0; ++n) {
    world.step();
    const double t = world.time(), d = overlap(), v = approach();
    const double f = d > 0.0 ? k * std::pow(d, 1.5) + dashpot * std::pow(d, 0.25) * v : -1.0;
    if (r.start < 0.0 && d > 0.0) r.start = prev_t + (t - prev_t) * -prev_d / (d - prev_d);
    if (prev_d > 0.0 && prev_d >= d && prev_d >= d_before && d_before > 0.0 && r.max_overlap == 0.0) {
      // Parabola through (-h, d_before), (0, prev_d), (h, d): its top.
      const double a = 0.5 * (d_before + d) - prev_d, b = 0.5 * (d - d_before);
      r.max_overlap = prev_d - b * b / (4.0 * a);
    }
    if (r.start >= 0.0 && prev_f > 0.0 && f <= 0.0) r.end = prev_t + (t - prev_t) * prev_f / (prev_f - f);
    d_before = prev_d;
    prev_t = t;
    prev_d = d;
    prev_f = f;
  }
  for (int n = 0; n < 100000 && overlap() > 0.0; ++n) world.step();
  r.restitution = -approach() / entry;
  return r;
}

class HertzHeadOn : public ::testing::TestWithParam<double> {};

TEST_P(HertzHeadOn, DiskOnDiskContactTimeAndOverlap) {
  const double e = GetParam(), v = 1.0;
  HERTZ_WORLD(world, headOnScene(e, 0.5, v));
  const Particles& p = world->particles();
  const double m = 0.5 * kMass, r = 0.5 * kRadius;
  const double dashpot = reference::tsujiCoefficient(reference::clippedTsujiAlpha(e, 50000), kEStar, r, m);
  const ContactRecord c = record(
      *world, dashpot, reference::hertzK(kEStar, r), [&] { return 2 * kRadius - (p.x[1] - p.x[0]); },
      [&] { return p.vx[0] - p.vx[1]; });
  const reference::HertzContact ref = reference::integrateHertz(kEStar, r, m, dashpot, 2 * v);
  EXPECT_NEAR(c.end - c.start, ref.contact_time, 0.01 * ref.contact_time) << "e = " << e;
  EXPECT_NEAR(c.max_overlap, ref.max_overlap, 0.01 * ref.max_overlap) << "e = " << e;
  EXPECT_NEAR(c.restitution, e, 0.005 * e) << "e = " << e;
  if (e == 1.0) {
    EXPECT_NEAR(c.end - c.start, reference::closedFormContactTime(kEStar, r, m, 2 * v), 0.01 * ref.contact_time);
    EXPECT_NEAR(c.max_overlap, reference::closedFormMaxOverlap(kEStar, r, m, 2 * v), 0.01 * ref.max_overlap);
  }
}

TEST_P(HertzHeadOn, DiskOnWallContactTimeAndOverlap) {
  const double e = GetParam(), v = 1.0;
  HERTZ_WORLD(world, wallScene(e, 0.5, 0.0, v));
  const Particles& p = world->particles();
  // A wall of the same material: E* as for a pair, R* = R, m* = m.
  const double dashpot = reference::tsujiCoefficient(reference::clippedTsujiAlpha(e, 50000), kEStar, kRadius, kMass);
  const ContactRecord c = record(
      *world, dashpot, reference::hertzK(kEStar, kRadius), [&] { return kRadius - p.y[0]; },
      [&] { return -p.vy[0]; });
  const reference::HertzContact ref = reference::integrateHertz(kEStar, kRadius, kMass, dashpot, v);
  EXPECT_NEAR(c.end - c.start, ref.contact_time, 0.01 * ref.contact_time) << "e = " << e;
  EXPECT_NEAR(c.max_overlap, ref.max_overlap, 0.01 * ref.max_overlap) << "e = " << e;
  EXPECT_NEAR(c.restitution, e, 0.005 * e) << "e = " << e;
}

INSTANTIATE_TEST_SUITE_P(Restitutions, HertzHeadOn, ::testing::Values(0.3, 0.5, 0.9, 1.0));

// Gross sliding throughout the contact (tan(theta) = 10 >> 3 mu (1 + e)): the tangential
// impulse is mu times the normal one whatever the normal law, so the disk (I = m R^2 / 2)
// leaves with v_x = v_x0 - mu (1 + e) v_n and omega = -2 mu (1 + e) v_n / R (the floor's
// friction on its lowest point spins it clockwise while moving right). Needs the total cap:
// the elastic cap mu K delta^(3/2) is not the normal force once the dashpot acts.
TEST(HertzFriction, SlidingImpactOnAWall) {
  const double e = 0.5, mu = 0.2, vn = 1.0, vx = 10.0;
  std::string text = wallScene(e, mu, vx, vn);
  text.replace(text.find("friction: "), 0, "friction_cap: total, ");
  HERTZ_WORLD(world, text);
  const Particles& p = world->particles();
  for (int n = 0; n < 1000000 && !(p.y[0] > kRadius && p.vy[0] > 0.0); ++n) world->step();
  const double impulse = (1.0 + e) * vn;
  EXPECT_NEAR(p.vy[0], e * vn, 0.005 * e * vn);
  EXPECT_NEAR(p.vx[0], vx - mu * impulse, 0.005 * mu * impulse);
  EXPECT_NEAR(p.omega[0], -2.0 * mu * impulse / kRadius, 0.005 * 2.0 * mu * impulse / kRadius);
}

// An elastic collision with friction at an angle that sticks for part of the contact (the
// Mindlin spring stores and returns energy; the slider dissipates): the balance residual
// stays a small fraction of the kinetic energy, at the default step.
TEST(HertzEnergy, ObliqueElasticCollisionBalances) {
  HERTZ_WORLD(world, wallScene(1.0, 0.5, 0.3, 1.0));
  const double start = world->energy().kinetic;
  double worst = 0.0;
  for (int n = 0; n < 20000; ++n) {
    world->step();
    worst = std::max(worst, std::abs(world->energy().residual));
  }
  EXPECT_LT(worst, 1e-3 * start);
  EXPECT_GT(world->energy().dissipated_friction, 0.0);
}

// The same collision pair on any thread count gives the same bits (the threaded pair loop
// runs the same law).
TEST(HertzThreads, HeadOnIsTheSameBitsOnAnyThreadCount) {
  std::uint64_t serial = 0;
  for (const int threads : {1, 2, 3, 4}) {
    HERTZ_WORLD(world, headOnScene(0.5, 0.5, 1.0), threads);
    for (int n = 0; n < 400; ++n) world->step();
    if (threads == 1) serial = world->stateHash();
    EXPECT_EQ(world->stateHash(), serial) << threads << " threads";
  }
}

}  // namespace
}  // namespace crater
