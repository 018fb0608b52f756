// Materials per body and constants per pair (scene keys materials, contacts), through the
// scene as a user writes it: a steel disk on a glass disk head on rebounds with the pair's
// restitution (a contacts: entry, else the mean of the two materials'), within the 0.5 %
// of the linear law's restitution tests (collision_test.cpp); a steel disk sliding over a
// fixed glass body loses the tangential speed mu (1 + e) v_n of the pair's mu; a Hertz
// pair of two materials has the contact time, deepest overlap and restitution of the
// reference oscillator (reference_hertz.hpp) with the mixed E*, within the 1 % of the
// Hertz tests; a scene whose one material is contact's gives contact's bits; and a bed of
// two materials gives the same bits on 1 and 3 threads.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "run/scene_world.hpp"
#include "scene/scene_reader.hpp"
#include "support/test_support.hpp"
#include "validation/reference_hertz.hpp"

namespace crater {
namespace {

constexpr double kRadius = 0.75e-3;    // m
constexpr double kThickness = 1.5e-3;  // m (the scene's default)
constexpr double kGlass = 2500.0, kSteel = 7800.0;  // kg/m^3

double massOf(double density) { return density * std::numbers::pi * kRadius * kRadius * kThickness; }

std::unique_ptr<World> sceneWorld(const std::string& text, int threads = 1) {
  const SceneDef scene = parseScene(text, "materials-test.yaml");
  std::unique_ptr<World> world = buildSceneWorld(scene, {}, true, {}, threads).world;
  world->start();
  return world;
}

const std::string kMaterials =
    "materials:\n"
    "  - {name: glass, density: 2500, restitution: 0.5, friction: 0.5}\n"
    "  - {name: steel, density: 7800, restitution: 0.9, friction: 0.2}\n";

/// Steel at +v from the left onto glass at -v, free space; `extra` adds keys (contacts:).
std::string headOnScene(const std::string& extra) {
  return "name: steel-glass\ngravity: [0, 0]\ncontact: {kn: 2.5e6, restitution: 0.7, friction: 0.4}\n" +
         kMaterials + extra +
         "bodies:\n"
         "  - {x: -0.8e-3, y: 0, radius: 0.75e-3, vx: 1, material: steel}\n"
         "  - {x: 0.8e-3, y: 0, radius: 0.75e-3, vx: -1, material: glass}\n"
         "time: {end: 1}\n";
}

/// (v_b - v_a) after / before of a head-on collision, the bodies apart again.
double measuredRestitution(World& world) {
  const Particles& p = world.particles();
  const std::uint32_t a = world.indexOf(0), b = world.indexOf(1);
  const double before = p.vx[a] - p.vx[b];
  test::runUntil(world, 1000000, [&](const World&) {
    return p.x[b] - p.x[a] > 2.0 * kRadius && p.vx[b] - p.vx[a] > 0.0;
  });
  return (p.vx[b] - p.vx[a]) / before;
}

TEST(MaterialPairs, ContactsEntryGivesTheRestitution) {
  auto world = sceneWorld(headOnScene("contacts:\n  - {pair: [steel, glass], restitution: 0.6}\n"));
  EXPECT_NEAR(world->particles().mass[world->indexOf(0)], massOf(kSteel), 1e-12 * massOf(kSteel));
  EXPECT_NEAR(measuredRestitution(*world), 0.6, 0.005 * 0.6);
}

TEST(MaterialPairs, WithoutAnEntryTheMeanOfTheMaterials) {
  auto world = sceneWorld(headOnScene(""));
  EXPECT_NEAR(measuredRestitution(*world), 0.7, 0.005 * 0.7);  // (0.5 + 0.9) / 2
}

/// A steel disk at (vx, -vn) onto a fixed glass disk below it, friction capped by the whole
/// normal force, so that it slides throughout (vx > 3 mu (1 + e) vn) and loses
/// mu (1 + e) vn of its tangential speed. The glass disk is large (r = 0.1 m), so that the
/// normal turns by 1e-4 rad only while the steel disk slides over it.
std::string slidingScene(const std::string& extra) {
  return "name: steel-slides-on-glass\ngravity: [0, 0]\n"
         "contact: {kn: 2.5e6, restitution: 0.6, friction: 0.4, friction_cap: total}\n" +
         kMaterials + extra +
         "bodies:\n"
         "  - {x: 0, y: 0.100751, radius: 0.75e-3, vx: 1, vy: -0.1, material: steel}\n"
         "  - {x: 0, y: 0, radius: 0.1, fixed: true, material: glass}\n"
         "time: {end: 1}\n";
}

void expectSlidingLoss(const std::string& text, double e, double mu) {
  auto world = sceneWorld(text);
  const Particles& p = world->particles();
  const std::uint32_t a = world->indexOf(0), b = world->indexOf(1);
  const double vx = p.vx[a], vn = -p.vy[a];
  test::runUntil(*world, 1000000, [&](const World&) {
    return std::hypot(p.x[a] - p.x[b], p.y[a] - p.y[b]) > 0.1 + kRadius && p.vy[a] > 0.0;
  });
  const double impulse = (1.0 + e) * vn;  // per unit mass
  EXPECT_NEAR(p.vy[a], e * vn, 0.005 * e * vn);
  EXPECT_NEAR(p.vx[a], vx - mu * impulse, 0.005 * mu * impulse) << "mu = " << mu;
}

TEST(MaterialPairs, ContactsEntryGivesTheFriction) {
  expectSlidingLoss(slidingScene("contacts:\n  - {pair: [glass, steel], restitution: 0.6, friction: 0.3}\n"), 0.6,
                    0.3);
}

TEST(MaterialPairs, WithoutAnEntryTheSmallerFriction) {
  expectSlidingLoss(slidingScene("contacts:\n  - {pair: [glass, steel], restitution: 0.6}\n"), 0.6, 0.2);
}

// Hertz: glass (E 6.3e10, nu 0.24) on steel (E 2.0e11, nu 0.3) head on at +-1 m/s, the pair's
// restitution 0.8 from its entry.
TEST(MaterialPairs, HertzPairOfTwoMaterialsHasTheMixedModulus) {
  const std::string text =
      "name: hertz-steel-glass\ngravity: [0, 0]\ncontact: {model: hertz, restitution: 0.5}\n"
      "materials:\n"
      "  - {name: glass, density: 2500, youngs_modulus: 6.3e10, poisson: 0.24}\n"
      "  - {name: steel, density: 7800, youngs_modulus: 2.0e11, poisson: 0.3}\n"
      "contacts:\n  - {pair: [steel, glass], restitution: 0.8}\n"
      "bodies:\n"
      "  - {x: -0.8e-3, y: 0, radius: 0.75e-3, vx: 1, material: steel}\n"
      "  - {x: 0.8e-3, y: 0, radius: 0.75e-3, vx: -1, material: glass}\n"
      "time: {end: 1}\n";
  auto world = sceneWorld(text);
  const Particles& p = world->particles();
  const std::uint32_t a = world->indexOf(0), b = world->indexOf(1);
  const double e_star = 1.0 / ((1.0 - 0.24 * 0.24) / 6.3e10 + (1.0 - 0.3 * 0.3) / 2.0e11);
  const double m = massOf(kSteel) * massOf(kGlass) / (massOf(kSteel) + massOf(kGlass)), r = 0.5 * kRadius;
  const double c = reference::tsujiCoefficient(reference::clippedTsujiAlpha(0.8, 50000), e_star, r, m);
  const reference::HertzContact ref = reference::integrateHertz(e_star, r, m, c, 2.0);
  double start = -1.0, end = -1.0, deepest = 0.0;
  double prev_t = world->time(), prev_d = 2 * kRadius - (p.x[b] - p.x[a]);
  for (int n = 0; n < 1000000 && end < 0.0; ++n) {
    world->step();
    const double t = world->time(), d = 2 * kRadius - (p.x[b] - p.x[a]), v = p.vx[a] - p.vx[b];
    const double force = d > 0.0 ? reference::hertzK(e_star, r) * std::pow(d, 1.5) + c * std::pow(d, 0.25) * v : -1.0;
    if (start < 0.0 && d > 0.0) start = prev_t + (t - prev_t) * -prev_d / (d - prev_d);
    deepest = std::max(deepest, d);
    if (start >= 0.0 && force <= 0.0) end = t;  // within a step (1/50 of t_c) of the force's zero
    prev_t = t;
    prev_d = d;
  }
  EXPECT_NEAR(end - start, ref.contact_time, 0.02 * ref.contact_time);
  EXPECT_NEAR(deepest, ref.max_overlap, 0.01 * ref.max_overlap);
  for (int n = 0; n < 100000 && p.x[b] - p.x[a] < 2 * kRadius; ++n) world->step();
  EXPECT_NEAR((p.vx[b] - p.vx[a]) / 2.0, ref.restitution, 0.01 * ref.restitution);
  // The glass-glass E* (6.3e10 / (2 (1 - 0.24^2)) = 3.34e10 Pa) would be 40 % softer and
  // its contact 10 % longer: the test tells the two apart.
  const double glass_time = reference::closedFormContactTime(6.3e10 / (2 * (1 - 0.24 * 0.24)), r, m, 2.0);
  EXPECT_GT(glass_time, 1.05 * ref.contact_time);
}

TEST(MaterialPairs, OneMaterialEqualToContactGivesContactsBits) {
  const std::string base =
      "name: two\ngravity: [0, -9.81]\ncontact: {kn: 2.5e6, restitution: 0.5, friction: 0.5}\n"
      "domain: {width: 0.01, height: 0.01}\n";
  // Two disks falling and colliding obliquely in a box: spring, dashpot, slider and walls.
  auto bodies = [](const std::string& first, const std::string& second) {
    return "bodies:\n"
           "  - {x: 0.004, y: 0.002, radius: 0.75e-3, density: 2500, vx: 1, vy: -0.5" + first + "}\n"
           "  - {x: 0.006, y: 0.0025, radius: 0.75e-3, density: 2500, vx: -1, omega: 3" + second + "}\n"
           "time: {end: 1}\n";
  };
  auto plain = sceneWorld(base + bodies("", ""));
  auto one = sceneWorld(base + "materials: [{name: glass, density: 2500, restitution: 0.5, friction: 0.5}]\n" +
                        bodies(", material: glass", ", material: glass"));
  for (int n = 0; n < 20000; ++n) {
    plain->step();
    one->step();
  }
  EXPECT_EQ(one->stateHash(), plain->stateHash());
  // A second material of other values changes the run: the hash sees the table.
  auto two = sceneWorld(base +
                        "materials: [{name: glass, density: 2500, restitution: 0.5, friction: 0.5},"
                        " {name: rubber, restitution: 0.3, friction: 0.9}]\n" +
                        bodies(", material: rubber", ", material: glass"));
  for (int n = 0; n < 20000; ++n) two->step();
  EXPECT_NE(two->stateHash(), plain->stateHash());
}

TEST(MaterialPairs, TwoMaterialsGiveTheSameBitsOnAnyThreadCount) {
  // A jostled pile of glass disks with steel disks among them (every third body), settling
  // under gravity in a box: the materials batch in the serial and the threaded loop.
  std::string text = "name: pile\ncontact: {kn: 2.5e6, restitution: 0.5, friction: 0.5}\n" + kMaterials +
                     "contacts:\n  - {pair: [steel, glass], restitution: 0.6, friction: 0.3}\n"
                     "domain: {width: 0.04, height: 0.04}\nbodies:\n";
  for (int row = 0; row < 12; ++row) {
    for (int col = 0; col < 20; ++col) {
      // Neighbours 1.61e-3 m apart in a row and 1.615e-3 m across rows, 1.6e-3 m disks at up
      // to 0.28 m/s: they meet within some 600 steps.
      const double x = 0.001 + col * 0.00161 + (row % 2) * 0.000805, y = 0.001 + row * 0.0014;
      const bool steel = (row * 20 + col) % 3 == 0;
      text += "  - {x: " + std::to_string(x) + ", y: " + std::to_string(y) + ", radius: 0.8e-3, vx: " +
              std::to_string(0.1 * ((row * 7 + col * 3) % 5 - 2)) +
              ", vy: " + std::to_string(0.1 * ((row * 3 + col * 5) % 5 - 2)) + ", material: " + (steel ? "steel" : "glass") +
              "}\n";
    }
  }
  text += "time: {end: 1}\n";
  auto one = sceneWorld(text, 1);
  auto three = sceneWorld(text, 3);
  for (int n = 0; n < 3000; ++n) {
    one->advance();
    three->advance();
  }
  EXPECT_GT(one->energy().dissipated_normal, 0.0);
  EXPECT_EQ(three->stateHash(), one->stateHash());
}

}  // namespace
}  // namespace crater
