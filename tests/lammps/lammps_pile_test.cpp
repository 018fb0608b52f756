// Crater against Debian's LAMMPS on a pile: 300 grains settled by Crater in a 24 mm box,
// exported with `crater export --state start --grains` and given back as bed.file (at rest),
// hit by a 4 mm steel disk at 5 m/s, under gravity, with side walls and a floor, frictional
// (mu = 0.5 on grains and walls): undamped (restitution 1, no onset correction) and damped
// (contact.damping: lammps, gamma_n = 3e5 /s; LAMMPS's gamma_n the same). Both codes step
// 4,000 steps of 5e-8 s (tests/lammps/in.pile).
//
// Before the projectile touches the bed (at 1e-4 s; compared at 5e-5 s) the two agree to
// rounding: the bound is the head-on collision's 1e-9 of the smallest radius (measured: the
// same bits). After it, the codes add each body's
// contact forces in different orders, and the impact amplifies those last-bit differences:
// measured on this pile, the largest position difference grows as exp(lambda t): undamped
// 4.6e-12 m at 1.5e-4 s, 7.3e-11 m at 2e-4 s, 3.3e-9 m at 2.5e-4 s, 8.6e-8 m at 3e-4 s
// (lambda = 5.5e4 to 7.6e4 /s); damped 4.8e-12, 3.0e-11, 1.9e-9, 1.5e-7 m (lambda = 3.7e4
// to 8.7e4 /s). At t = 2e-4 s (some 100 us after the first contact) the bounds are 1e-9 m
// for positions and 3e-4 m/s for velocities (measured 2.0e-5 and 1.0e-5 m/s): 14 and 33
// times the measured position differences, which the divergence reaches 2.6 and 3.5
// e-foldings (30 to 60 us) later. A law that differs, not only rounding, fails them: an
// extra tangential-history increment v_t dt at t = 0 alone gives 1.5e-9 m by 1e-4 s.
//
// Skips with a message where `lmp` is absent, except under CI=true, where it must run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lammps/lammps_harness.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

constexpr double kWidth = 0.024, kHeight = 0.06, kDt = 5.0e-8;
constexpr int kSteps = 4000, kEvery = 1000;

// Undamped: restitution 1, no onset correction (the keys Crater has had all along).
const char* const kUndamped =
    "contact: {kn: 2.5e6, kt_ratio: 0.2857142857142857, restitution: 1.0, friction: 0.5, "
    "onset_correction: false}\n"
    "walls: {left: true, right: true, bottom: true, top: false, friction: 0.5, restitution: 1.0}\n";
// Damped: the LAMMPS-compatible law, gamma_n = 3e5 /s on grains and walls.
const char* const kDamped =
    "contact: {kn: 2.5e6, kt_ratio: 0.2857142857142857, friction: 0.5, damping: lammps, gamma_n: 3.0e5}\n"
    "walls: {left: true, right: true, bottom: true, top: false, friction: 0.5}\n";

/// Prepares the 300-grain bed with Crater's own deposition (default law) and writes it,
/// at rest, as bed.csv in `dir`. False (with a failure) where a step fails.
bool writeSettledBed(const std::filesystem::path& dir) {
  test::writeFile(dir / "prep.yaml",
                  "name: prep\nthickness: 1.5e-3\ndomain: {width: 0.024, height: 0.06}\n"
                  "bed: {size: {kind: uniform, min: 1.2e-3, max: 1.8e-3}, count: 300, seed: 7, density: 2500}\n"
                  "time: {end: 1.0e-12}\n");
  const test::ProgramResult prep = test::runCrater("run prep.yaml --quiet --out prep", dir);
  if (prep.exit_code != 0) {
    ADD_FAILURE() << "crater run prep.yaml: " << prep.output;
    return false;
  }
  const test::ProgramResult exported =
      test::runCrater("export prep --state start --grains --format csv --out settled.csv", dir);
  if (exported.exit_code != 0) {
    ADD_FAILURE() << "crater export prep: " << exported.output;
    return false;
  }
  // At rest: LAMMPS's first force evaluation (setup) leaves the tangential history as it
  // is, Crater's adds v_t dt to it; with v = 0 both start from the same springs.
  std::vector<PackedBody> grains = readPacking(dir / "settled.csv", PackingFormat::kCsv);
  for (PackedBody& g : grains) g.vx = g.vy = g.omega = 0.0;
  test::writeFile(dir / "bed.csv", formatPacking(grains, PackingFormat::kCsv, {.width = kWidth, .height = kHeight}));
  return true;
}

double smallestRadius(const std::vector<PackedBody>& bodies) {
  double r = INFINITY;
  for (const PackedBody& b : bodies) r = std::min(r, b.radius);
  return r;
}

const PackedBody& projectileOf(const std::vector<PackedBody>& bodies) {
  return *std::find_if(bodies.begin(), bodies.end(), [](const PackedBody& b) { return b.kind == BodyKind::kProjectile; });
}

/// Runs the pile with Crater's contact keys `law_keys` and LAMMPS's gamma_n in both codes
/// and checks the differences before the impact and 100 us after it.
void expectPileAgrees(const std::string& name, const std::string& law_keys, double gamma_n) {
  const auto dir = test::freshDirectory("lammps-pile-" + name);
  ::setenv("CRATER_CACHE_DIR", (dir / "cache").c_str(), 1);
  if (!writeSettledBed(dir)) return;
  char time[128];
  std::snprintf(time, sizeof time, "time: {end: %.17g, dt: %.17g}\noutput: {interval: %.17g}\n", kSteps * kDt,
                kDt, kEvery * kDt);
  test::writeFile(dir / "pile.yaml",
                  std::string("name: pile\nthickness: 1.5e-3\ngravity: [0, -9.81]\n") + law_keys +
                      "domain: {width: 0.024, height: 0.06}\n"
                      "bed: {file: bed.csv, format: csv, density: 2500}\n"
                      "projectile: {diameter: 4.0e-3, density: 7800, velocity: [0, -5], end_at_stop: false}\n" +
                      time);
  if (!test::runCraterAndExportStart(dir, "pile.yaml", "run", "start.data")) return;
  char vars[320];
  std::snprintf(vars, sizeof vars,
                " -var data start.data -var width %.17g -var height %.17g -var dt %.17g -var steps %d"
                " -var every %d -var out frames.dump",
                kWidth, kHeight, kDt, kSteps, kEvery);
  test::LammpsLaw law;
  law.kt = 0.2857142857142857 * law.kn;  // as Crater forms k_t from kt_ratio
  law.mu = 0.5;
  law.gamma_n = gamma_n;
  if (!test::runLammps(dir, std::filesystem::path(CRATER_SOURCE_DIR) / "tests/lammps/in.pile",
                       test::lammpsLawVars(law) + vars)) {
    return;
  }

  // t = 5e-5 s: the projectile is still falling freely (it touches the bed at 1e-4 s);
  // positions as stored (doubles).
  const std::vector<PackedBody> before = test::storedStateAt(dir, "run", kEvery * kDt);
  ASSERT_EQ(before.size(), 301u);  // ASSERT in a void function: returns from it
  const double r_min = smallestRadius(before);
  EXPECT_NEAR(projectileOf(before).vy, -5.0 - 9.81 * kEvery * kDt, 1e-6) << "no contact before 5e-5 s";
  const test::Difference early = test::compareBodies(before, test::dumpFrameAt(dir / "frames.dump", kEvery), r_min, 5.0);
  EXPECT_LE(early.position, 1e-9) << "before the impact";

  // t = 2e-4 s, the run's end: final_state.csv (12 digits).
  const std::vector<PackedBody> after = readPacking(dir / "run" / "final_state.csv", PackingFormat::kCsv);
  EXPECT_GT(projectileOf(after).vy, -4.0) << "the projectile must have hit the bed";
  const std::vector<PackedBody> lammps = test::dumpFrameAt(dir / "frames.dump", kSteps);
  const test::Difference late = test::compareBodies(after, lammps, 1.0, 1.0);  // absolute: m, m/s
  EXPECT_LE(late.position, 1e-9) << "m, 100 us after the first contact";
  EXPECT_LE(late.velocity, 3e-4) << "m/s, 100 us after the first contact";
  std::printf("pile (%s): largest differences, t = 5e-5 s: %.3g of r_min; t = 2e-4 s: %.3g m, %.3g m/s\n",
              name.c_str(), early.position, late.position, late.velocity);
}

#define NEEDS_LAMMPS() \
  CRATER_NEEDS(test::haveLammps(), "lmp (Debian's lammps) is not installed; scripts/setup.sh installs it")

TEST(LammpsPile, UndampedImpactAgreesUntilChaosSeparatesTheCodes) {
  NEEDS_LAMMPS();
  expectPileAgrees("undamped", kUndamped, 0.0);
}

TEST(LammpsPile, DampedImpactAgreesUntilChaosSeparatesTheCodes) {
  NEEDS_LAMMPS();
  expectPileAgrees("damped", kDamped, 3.0e5);
}

}  // namespace
}  // namespace crater
