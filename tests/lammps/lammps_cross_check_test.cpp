// Crater against Debian's LAMMPS on the same small systems: a head-on and an oblique
// two-disk collision and a 3-disk chain, in free space without gravity. Each scene is run
// by `crater run`, its start exported as a lammps-data file and run by LAMMPS
// (tests/lammps/in.collision: gran/hooke/history, nve/sphere disc, enforce2d)
// for the same steps; Crater's final_state.csv (12 digits) and LAMMPS's dump (17 digits)
// are read back through Crater's packing readers and compared body by body.
//
// Differences are relative: positions over the smallest radius, velocities over the
// largest initial speed, spins over that speed over the smallest radius. The tolerances are
// fixed by the interoperability issue, not by these runs: 1e-9 for the undamped head-on
// collision, 1e-6 for the damped and the oblique collisions and the chain.
//
// With the keys Crater has, its law is gran/hooke/history's exactly where there is no
// dashpot (restitution 1, gamma_n = 0) and no onset correction (contact.onset_correction:
// false): the tangential spring, its Coulomb cap and the rotations then agree, with friction.
// The damped cases run the LAMMPS-compatible law (contact.damping: lammps; docs/interop.md
// "What the LAMMPS-compatible law does").
//
// Skips with a message where `lmp` is absent, except under CI=true, where it must run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "lammps/lammps_harness.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

constexpr double kKn = 2.5e6, kKtRatio = 2.0 / 7.0, kDt = 1.0e-7;

std::filesystem::path collisionDeck() {
  return std::filesystem::path(CRATER_SOURCE_DIR) / "tests/lammps/in.collision";
}

/// One system for both codes: disks (YAML list rows), the law's friction and dashpots, steps.
struct Case {
  std::string name;
  std::string bodies;
  int steps = 0;
  double mu = 0.0;
  double gamma_n = 0.0;  ///< 1/s; 0 with gamma_t = 0: the undamped law Crater has today
  double gamma_t = 0.0;  ///< 1/s
};

/// Crater's contact keys for `c`: k_n = 2.5e6 N/m, k_t = 2/7 k_n. Undamped: restitution 1
/// and no onset correction; damped: the LAMMPS-compatible law (contact.damping: lammps).
std::string contactKeys(const Case& c) {
  char text[320];
  if (c.gamma_n == 0.0 && c.gamma_t == 0.0) {
    std::snprintf(text, sizeof text,
                  "contact: {kn: %.17g, kt_ratio: %.17g, restitution: 1.0, friction: %.17g, "
                  "onset_correction: false}\n",
                  kKn, kKtRatio, c.mu);
  } else {
    std::snprintf(text, sizeof text,
                  "contact: {kn: %.17g, kt_ratio: %.17g, friction: %.17g, damping: lammps, "
                  "gamma_n: %.17g, gamma_t: %.17g}\n",
                  kKn, kKtRatio, c.mu, c.gamma_n, c.gamma_t);
  }
  return text;
}

/// The scene of `c` in free space, without gravity, `steps` steps of 1e-7 s.
std::string sceneOf(const Case& c) {
  char time[128];
  std::snprintf(time, sizeof time, "time: {end: %.17g, dt: %.17g}\n", c.steps * kDt, kDt);
  return "name: " + c.name + "\nthickness: 1.5e-3\ngravity: [0, 0]\n" + contactKeys(c) + "bodies:\n" +
         c.bodies + time + "output: {interval: 1.0e-5}\n";
}

struct CaseResult {
  std::vector<PackedBody> start, crater, lammps;
};

/// Runs case `c` in both codes.
CaseResult runBoth(const Case& c) {
  CaseResult r;
  const auto dir = test::freshDirectory("lammps-cross-check-" + c.name);
  test::writeFile(dir / "scene.yaml", sceneOf(c));
  if (!test::runCraterAndExportStart(dir, "scene.yaml", "run", "start.data")) return r;
  const auto summary = nlohmann::json::parse(test::readFile(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["steps"].get<int>(), c.steps) << "both codes must take the same steps";
  test::LammpsLaw law;
  law.kn = kKn;
  law.kt = kKtRatio * kKn;  // as Crater forms k_t
  law.mu = c.mu;
  law.gamma_n = c.gamma_n;
  law.gamma_t = c.gamma_t;
  char vars[200];
  std::snprintf(vars, sizeof vars, " -var data start.data -var dt %.17g -var steps %d -var out end.dump", kDt,
                c.steps);
  if (!test::runLammps(dir, collisionDeck(), test::lammpsLawVars(law) + vars)) return r;
  r.start = readPacking(dir / "start.data", PackingFormat::kLammpsData);
  r.crater = readPacking(dir / "run" / "final_state.csv", PackingFormat::kCsv);
  r.lammps = readPacking(dir / "end.dump", PackingFormat::kLammpsDump);
  return r;
}

/// The largest initial speed [m/s]: the scale of the velocity differences.
double largestSpeed(const std::vector<PackedBody>& bodies) {
  double speed = 0.0;
  for (const PackedBody& b : bodies) speed = std::max(speed, std::hypot(b.vx, b.vy));
  return speed;
}

/// The largest change of any velocity component from start to end [m/s]: the bodies met.
double largestVelocityChange(const std::vector<PackedBody>& start, const std::vector<PackedBody>& end) {
  double change = 0.0;
  for (std::size_t k = 0; k < start.size() && k < end.size(); ++k) {
    change = std::max({change, std::abs(end[k].vx - start[k].vx), std::abs(end[k].vy - start[k].vy)});
  }
  return change;
}

#define NEEDS_LAMMPS() \
  CRATER_NEEDS(test::haveLammps(), "lmp (Debian's lammps) is not installed; scripts/setup.sh installs it")

// Two 1 mm disks 20 um apart closing at 2 m/s: contact from step 100 for about 48 steps.
const char* const kHeadOn =
    "  - {x: -1.01e-3, y: 0.0, radius: 1.0e-3, density: 2500, vx: 1.0}\n"
    "  - {x: 1.01e-3, y: 0.0, radius: 1.0e-3, density: 2500, vx: -1.0}\n";
// Unequal disks with spins, meeting off-centre: the contact slides, then sticks.
const char* const kOblique =
    "  - {x: -1.1e-3, y: -0.25e-3, radius: 1.0e-3, density: 2500, vx: 1.0, vy: 0.3, omega: 50}\n"
    "  - {x: 1.1e-3, y: 0.25e-3, radius: 1.2e-3, density: 2500, vx: -1.0, vy: -0.2, omega: -20}\n";
// Disk 0 runs into disk 1, which sits 0.1 um from disk 2; the three are slightly off one
// line, so the contacts are oblique and friction acts.
const char* const kChain =
    "  - {x: -2.03e-3, y: 0.0, radius: 1.0e-3, density: 2500, vx: 1.5}\n"
    "  - {x: 0.0, y: 0.1e-3, radius: 1.0e-3, density: 2500}\n"
    "  - {x: 2.0001e-3, y: 0.25e-3, radius: 1.0e-3, density: 2500}\n";
// gamma_n of e = 0.5 for the 1 mm disk pair (m* = 5.89e-6 kg) by the textbook zeta(e):
// 2 zeta sqrt(k_n / m*) = 2.807e5 /s.
constexpr double kGammaN = 2.8e5, kGammaT = 1.0e5;

/// Checks `r` against the tolerance, printing the measured differences.
void expectWithin(const CaseResult& r, double tolerance) {
  const test::Difference d = test::compareBodies(r.crater, r.lammps, 1.0e-3, largestSpeed(r.start));
  std::printf("largest relative differences: position %.3g, velocity %.3g, spin %.3g\n", d.position,
              d.velocity, d.spin);
  EXPECT_LE(d.largest(), tolerance) << "position " << d.position << ", velocity " << d.velocity << ", spin "
                                    << d.spin;
}

TEST(LammpsCrossCheck, UndampedHeadOnCollision) {
  NEEDS_LAMMPS();
  const CaseResult r = runBoth({.name = "head-on", .bodies = kHeadOn, .steps = 300});
  ASSERT_EQ(r.crater.size(), 2u);
  EXPECT_GT(largestVelocityChange(r.start, r.crater), 1.9) << "the disks must have bounced";
  expectWithin(r, 1e-9);
}

TEST(LammpsCrossCheck, UndampedObliqueCollisionWithFriction) {
  NEEDS_LAMMPS();
  const CaseResult r = runBoth({.name = "oblique", .bodies = kOblique, .steps = 800, .mu = 0.5});
  ASSERT_EQ(r.crater.size(), 2u);
  EXPECT_GT(largestVelocityChange(r.start, r.crater), 1.0);
  EXPECT_GT(std::abs(r.crater[1].omega - r.start[1].omega), 10.0) << "friction must have spun disk 1";
  expectWithin(r, 1e-6);
}

TEST(LammpsCrossCheck, UndampedThreeDiskChainWithFriction) {
  NEEDS_LAMMPS();
  const CaseResult r = runBoth({.name = "chain", .bodies = kChain, .steps = 1000, .mu = 0.3});
  ASSERT_EQ(r.crater.size(), 3u);
  EXPECT_GT(r.crater[2].vx, 1.0) << "the chain must have passed the push on to disk 2";
  expectWithin(r, 1e-6);
}

// The damped cases run the LAMMPS-compatible law (contact.damping: lammps, gamma_n and
// gamma_t): the dashpot on the half-step velocity, F_n unclipped, the cap mu |F_n|.
TEST(LammpsCrossCheck, DampedHeadOnCollision) {
  NEEDS_LAMMPS();
  const CaseResult r = runBoth({.name = "damped-head-on", .bodies = kHeadOn, .steps = 300, .gamma_n = kGammaN});
  ASSERT_EQ(r.crater.size(), 2u);
  EXPECT_LT(std::abs(r.crater[0].vx), 0.6) << "the dashpot must have taken energy";
  expectWithin(r, 1e-6);
}

TEST(LammpsCrossCheck, DampedObliqueCollisionWithTangentialDashpot) {
  NEEDS_LAMMPS();
  const CaseResult r = runBoth(
      {.name = "damped-oblique", .bodies = kOblique, .steps = 800, .mu = 0.5, .gamma_n = kGammaN, .gamma_t = kGammaT});
  ASSERT_EQ(r.crater.size(), 2u);
  EXPECT_GT(std::abs(r.crater[1].omega - r.start[1].omega), 10.0) << "friction must have spun disk 1";
  expectWithin(r, 1e-6);
}

TEST(LammpsCrossCheck, DampedThreeDiskChain) {
  NEEDS_LAMMPS();
  const CaseResult r =
      runBoth({.name = "damped-chain", .bodies = kChain, .steps = 1000, .mu = 0.3, .gamma_n = kGammaN});
  ASSERT_EQ(r.crater.size(), 3u);
  EXPECT_GT(r.crater[2].vx, 0.3) << "the chain must have passed the push on to disk 2";
  expectWithin(r, 1e-6);
}

}  // namespace
}  // namespace crater
