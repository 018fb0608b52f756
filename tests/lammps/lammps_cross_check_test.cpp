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
// collision, 1e-6 for the oblique collision and the chain.
//
// With the keys Crater has, its law is gran/hooke/history's exactly where there is no
// dashpot (restitution 1, gamma_n = 0) and no onset correction (contact.onset_correction:
// false): the tangential spring, its Coulomb cap and the rotations then agree, with friction.
// The damped cases need the LAMMPS-compatible law (contact.damping: lammps,
// docs/interop.md "What the LAMMPS-compatible law must do").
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

/// A scene of `bodies` (YAML list rows) in free space: k_n = 2.5e6 N/m, k_t = 2/7 k_n,
/// no dashpot, friction `mu`, no onset correction, `steps` steps of 1e-7 s.
std::string undampedScene(const std::string& name, double mu, const std::string& bodies, int steps) {
  char contact[256];
  std::snprintf(contact, sizeof contact,
                "contact: {kn: %.17g, kt_ratio: %.17g, restitution: 1.0, friction: %.17g, "
                "onset_correction: false}\n",
                kKn, kKtRatio, mu);
  char time[128];
  std::snprintf(time, sizeof time, "time: {end: %.17g, dt: %.17g}\n", steps * kDt, kDt);
  return "name: " + name + "\nthickness: 1.5e-3\ngravity: [0, 0]\n" + contact + "bodies:\n" + bodies + time +
         "output: {interval: 1.0e-5}\n";
}

struct CaseResult {
  std::vector<PackedBody> start, crater, lammps;
};

/// Runs `scene` in both codes for `steps` steps with friction `mu`.
CaseResult runBoth(const std::string& name, const std::string& scene, double mu, int steps) {
  CaseResult r;
  const auto dir = test::freshDirectory("lammps-cross-check-" + name);
  test::writeFile(dir / "scene.yaml", scene);
  if (!test::runCraterAndExportStart(dir, "scene.yaml", "run", "start.data")) return r;
  const auto summary = nlohmann::json::parse(test::readFile(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["steps"].get<int>(), steps) << "both codes must take the same steps";
  test::LammpsLaw law;
  law.kn = kKn;
  law.kt = kKtRatio * kKn;  // as Crater forms k_t
  law.mu = mu;
  char vars[200];
  std::snprintf(vars, sizeof vars, " -var data start.data -var dt %.17g -var steps %d -var out end.dump", kDt, steps);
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

TEST(LammpsCrossCheck, UndampedHeadOnCollision) {
  NEEDS_LAMMPS();
  // Two 1 mm disks 20 um apart closing at 2 m/s: contact from step 100 for about 48 steps.
  const std::string bodies =
      "  - {x: -1.01e-3, y: 0.0, radius: 1.0e-3, density: 2500, vx: 1.0}\n"
      "  - {x: 1.01e-3, y: 0.0, radius: 1.0e-3, density: 2500, vx: -1.0}\n";
  const CaseResult r = runBoth("head-on", undampedScene("head-on", 0.0, bodies, 300), 0.0, 300);
  ASSERT_EQ(r.crater.size(), 2u);
  EXPECT_GT(largestVelocityChange(r.start, r.crater), 1.9) << "the disks must have bounced";
  const test::Difference d = test::compareBodies(r.crater, r.lammps, 1.0e-3, largestSpeed(r.start));
  EXPECT_LE(d.largest(), 1e-9) << "position " << d.position << ", velocity " << d.velocity;
}

TEST(LammpsCrossCheck, UndampedObliqueCollisionWithFriction) {
  NEEDS_LAMMPS();
  // Unequal disks with spins, meeting off-centre: the contact slides, then sticks.
  const std::string bodies =
      "  - {x: -1.1e-3, y: -0.25e-3, radius: 1.0e-3, density: 2500, vx: 1.0, vy: 0.3, omega: 50}\n"
      "  - {x: 1.1e-3, y: 0.25e-3, radius: 1.2e-3, density: 2500, vx: -1.0, vy: -0.2, omega: -20}\n";
  const CaseResult r = runBoth("oblique", undampedScene("oblique", 0.5, bodies, 800), 0.5, 800);
  ASSERT_EQ(r.crater.size(), 2u);
  EXPECT_GT(largestVelocityChange(r.start, r.crater), 1.0);
  EXPECT_GT(std::abs(r.crater[1].omega - r.start[1].omega), 10.0) << "friction must have spun disk 1";
  const test::Difference d = test::compareBodies(r.crater, r.lammps, 1.0e-3, largestSpeed(r.start));
  EXPECT_LE(d.largest(), 1e-6) << "position " << d.position << ", velocity " << d.velocity << ", spin "
                               << d.spin;
}

TEST(LammpsCrossCheck, UndampedThreeDiskChainWithFriction) {
  NEEDS_LAMMPS();
  // Disk 0 runs into disk 1, which sits 0.1 um from disk 2; the three are slightly off one
  // line, so the contacts are oblique and friction acts.
  const std::string bodies =
      "  - {x: -2.03e-3, y: 0.0, radius: 1.0e-3, density: 2500, vx: 1.5}\n"
      "  - {x: 0.0, y: 0.1e-3, radius: 1.0e-3, density: 2500}\n"
      "  - {x: 2.0001e-3, y: 0.25e-3, radius: 1.0e-3, density: 2500}\n";
  const CaseResult r = runBoth("chain", undampedScene("chain", 0.3, bodies, 1000), 0.3, 1000);
  ASSERT_EQ(r.crater.size(), 3u);
  EXPECT_GT(r.crater[2].vx, 1.0) << "the chain must have passed the push on to disk 2";
  const test::Difference d = test::compareBodies(r.crater, r.lammps, 1.0e-3, largestSpeed(r.start));
  EXPECT_LE(d.largest(), 1e-6) << "position " << d.position << ", velocity " << d.velocity << ", spin "
                               << d.spin;
}

}  // namespace
}  // namespace crater
