// The Hertz law in the engine (contact.model: hertz), through the scene as a user writes
// it, against the independent reference of reference_hertz.hpp: a head-on collision of two
// disks and a disk on a wall at the default step (dt_fraction 0.02 of t_c at the expected
// impact speed), contact time and deepest overlap within 1 % and restitution within 1 %;
// a sliding oblique impact; the energy balance of an elastic frictional collision; and the
// same bits on 1, 2, 3 and 4 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "run/scene_world.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"
#include "support/test_support.hpp"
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

/// The started world of a scene text.
std::unique_ptr<World> hertzWorld(const std::string& text, int threads = 1) {
  const SceneDef scene = parseScene(text, "hertz-test.yaml");
  std::unique_ptr<World> world = buildSceneWorld(scene, {}, true, {}, threads).world;
  world->start();
  return world;
}

#define HERTZ_WORLD(name, ...) std::unique_ptr<World> name = hertzWorld(__VA_ARGS__)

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
    // The end: the force's zero crossing while the bodies still overlap (a dashpot ends the
    // force first), else the overlap's.
    if (r.start >= 0.0 && prev_f > 0.0 && f <= 0.0) {
      r.end = d > 0.0 ? prev_t + (t - prev_t) * prev_f / (prev_f - f) : prev_t + (t - prev_t) * prev_d / (prev_d - d);
    }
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
  // Restitution within 1 %: at the default step the head-on pair at e = 0.3 rebounds 0.6 %
  // low (the dashpot sees the predicted velocity, an error first order in dt).
  EXPECT_NEAR(c.restitution, e, 0.01 * e) << "e = " << e;
  std::printf("disk on disk, e = %.1f: contact time %+.3f %%, deepest overlap %+.3f %%, restitution %.5f\n", e,
              100 * ((c.end - c.start) / ref.contact_time - 1), 100 * (c.max_overlap / ref.max_overlap - 1),
              c.restitution);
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
  EXPECT_NEAR(c.restitution, e, 0.01 * e) << "e = " << e;
  std::printf("disk on wall, e = %.1f: contact time %+.3f %%, deepest overlap %+.3f %%, restitution %.5f\n", e,
              100 * ((c.end - c.start) / ref.contact_time - 1), 100 * (c.max_overlap / ref.max_overlap - 1),
              c.restitution);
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

// The energy balance of an elastic oblique impact on a wall at the default step. Without
// friction the Hertz spring conserves energy to the integration error: the residual stays
// within 1e-3 of the kinetic energy. With friction the balance does not close, and is
// printed, not asserted: the Mindlin stiffness k_t(delta) rises at a fixed xi while the
// contact loads and the history is rescaled as it unloads, neither the work of a force the
// balance sees (in this impact the residual rises to about +1.5 % of the kinetic energy and
// ends near -2.2 %).
TEST(HertzEnergy, ObliqueElasticImpactBalances) {
  for (const double mu : {0.0, 0.5}) {
    HERTZ_WORLD(world, wallScene(1.0, mu, 0.3, 1.0));
    const double start = world->energy().kinetic;
    double worst = 0.0, highest = 0.0;
    for (int n = 0; n < 20000; ++n) {
      world->step();
      const double residual = world->energy().residual;
      worst = std::max(worst, std::abs(residual));
      highest = std::max(highest, residual);
    }
    std::printf("mu = %.1f: energy residual at most %.3g of the kinetic energy, %.3g at the end\n", mu,
                worst / start, world->energy().residual / start);
    std::printf("  highest %.3g\n", highest / start);
    if (mu == 0.0) {
      EXPECT_LT(worst, 1e-3 * start);
    } else {
      EXPECT_GT(world->energy().dissipated_friction, 0.0);
    }
  }
}

// A 40 x 40 square of Hertz disks in free space, jostled by random start velocities: a
// few thousand list pairs, several blocks for the threaded pair loop, with friction. Any
// thread count gives the serial bits (the threaded loop runs the same law).
std::string jostledSquare() {
  std::string text = "name: hertz-square\ngravity: [0, 0]\n" + contactLine(0.5, 0.5) + "bodies:\n";
  unsigned state = 12345;
  auto next = [&] {
    state = state * 1103515245u + 12345u;
    return static_cast<double>((state >> 8) & 0xffff) / 65535.0 - 0.5;
  };
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 40; ++col) {
      text += "  - {x: " + std::to_string(col * 1.52e-3) + ", y: " + std::to_string(row * 1.52e-3) +
              ", radius: " + std::to_string(kRadius) + ", vx: " + std::to_string(next()) +
              ", vy: " + std::to_string(next()) + "}\n";
    }
  }
  return text + "time: {end: 1}\n";
}

TEST(HertzThreads, AJostledSquareIsTheSameBitsOnAnyThreadCount) {
  CRATER_NEEDS_OPENMP();
  const std::string text = jostledSquare();
  std::uint64_t serial = 0;
  for (const int threads : {1, 2, 3, 4}) {
    HERTZ_WORLD(world, text, threads);
    for (int n = 0; n < 300; ++n) world->step();
    EXPECT_GT(world->lastForces().contacts, 100) << threads << " threads";
    EXPECT_EQ(world->pairThreads(), threads);
    if (threads == 1) serial = world->stateHash();
    EXPECT_EQ(world->stateHash(), serial) << threads << " threads";
  }
}

}  // namespace
}  // namespace crater
