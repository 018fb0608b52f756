// The extreme cases of scenes/extreme/: each either runs with the energy balance residual
// and the largest overlap within bounds of its own and no NaN or infinity in any output, or
// stops with exit 3 and a message naming the contact, its overlap and what k_n or dt would
// do. Never a silent tunnelling, never a NaN in a file. And a single disk resting on a wall
// for a million steps neither creeps nor jitters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>

#include "run/simulation.hpp"
#include "scene/scene_reader.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

const std::string kSource = CRATER_SOURCE_DIR;

// A run that finishes must keep its energy balance residual (|residual| / energy moved,
// summary.json) below max_residual and its largest overlap / smaller radius within
// [min_overlap, max_overlap]. The bounds are each scene's measured value (docs/accuracy.md)
// with a margin of 1.25-1.8x (residual) and 1.3-1.5x (overlap), far inside the 0.5 at
// which the engine stops: a contact law, step or balance that moved either by half would
// fail. The lower overlap bound makes sure the projectile reached the pile.
struct ExtremeCase {
  const char* scene;
  bool runs;  // true: must finish; false: must stop with exit 3
  double max_residual = 0.0;
  double min_overlap = 0.0, max_overlap = 0.0;
};

// How the case reads in ctest's test names and in failures: "kn_1e3 finishes" or
// "speed_300 stops with exit 3" (the bounds are in the table below).
void PrintTo(const ExtremeCase& c, std::ostream* os) {
  *os << c.scene << (c.runs ? " finishes" : " stops with exit 3");
}

class Extreme : public ::testing::TestWithParam<ExtremeCase> {};

bool hasNonFinite(const std::string& text) {
  for (const char* bad : {"nan", "NaN", "inf", "Inf"}) {
    if (text.find(bad) != std::string::npos) return true;
  }
  return false;
}

TEST_P(Extreme, FinishesCleanlyOrStopsWithExitThreeAndAReason) {
  const ExtremeCase c = GetParam();
  const auto dir = test::freshDirectory(std::string("extreme-") + c.scene);
  const auto r = test::runCrater("run " + kSource + "/scenes/extreme/" + c.scene +
                                     ".yaml --out out --quiet", dir);
  const auto out = dir / "out";
  ASSERT_TRUE(std::filesystem::exists(out / "summary.json")) << r.output;
  const auto summary = nlohmann::json::parse(test::readFile(out / "summary.json"));
  for (const char* file : {"summary.json", "trajectory.csv", "energy.csv", "final_state.csv"}) {
    EXPECT_FALSE(hasNonFinite(test::readFile(out / file))) << file << " of " << c.scene;
  }
  if (c.runs) {
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(summary["status"], "done");
    EXPECT_LT(summary["energy_balance_residual_max"].get<double>(), c.max_residual) << c.scene;
    EXPECT_GT(summary["max_overlap_ratio"].get<double>(), c.min_overlap) << c.scene;
    EXPECT_LT(summary["max_overlap_ratio"].get<double>(), c.max_overlap) << c.scene;
  } else {
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_EQ(summary["status"], "failed");
    // Which contact, how large its overlap, and what stiffness or step would do.
    EXPECT_NE(r.output.find("the overlap between body"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("of the smaller radius"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("contact.kn >="), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("dt = "), std::string::npos) << r.output;
  }
}

// Measured (residual, overlap): kn_1e3 6.2e-4, 0.18; kn_1e9 4.5e-4, 2.6e-4; speed_300_stiff
// 5.3e-4, 0.060; size_ratio_20 1.1e-4, 0.039; friction_0 2.8e-4, 0.021; friction_1 1.4e-3,
// 0.028; restitution_001 8.3e-4, 0.012; restitution_1 7.2e-3, 0.028; zero_gravity 1.6e-4,
// 0.015; dense_projectile 2.0e-4, 0.11. The two large residuals come from friction:
// restitution_1's is 2.2e-5 with friction 0 and halves with dt (3.9e-3 at t_c/100, 2.0e-3
// at t_c/200), first order, as the slider's work is booked once per step; with e = 1
// friction is the only loss, so nothing else enlarges the energy moved. Its bound, 9e-3,
// is missed at t_c/33 (9.7e-3).
INSTANTIATE_TEST_SUITE_P(
    Scenes, Extreme,
    ::testing::Values(ExtremeCase{"kn_1e3", true, 1e-3, 0.09, 0.25},
                      ExtremeCase{"kn_1e9", true, 7e-4, 1.3e-4, 4e-4},
                      ExtremeCase{"speed_300", false},
                      ExtremeCase{"speed_300_stiff", true, 8e-4, 0.03, 0.09},
                      ExtremeCase{"size_ratio_20", true, 2e-4, 0.02, 0.06},
                      ExtremeCase{"friction_0", true, 5e-4, 0.01, 0.03},
                      ExtremeCase{"friction_1", true, 2e-3, 0.014, 0.04},
                      ExtremeCase{"restitution_001", true, 1.2e-3, 0.006, 0.018},
                      ExtremeCase{"restitution_1", true, 9e-3, 0.014, 0.04},
                      ExtremeCase{"zero_gravity", true, 3e-4, 0.0075, 0.022},
                      ExtremeCase{"dense_projectile", true, 3e-4, 0.05, 0.15}),
    [](const ::testing::TestParamInfo<ExtremeCase>& case_info) { return std::string(case_info.param.scene); });

// A step too long for the speed must stop the run before it can tunnel, saying the dt.
TEST(ExtremeTunnelling, TooLongAStepStopsWithTheStepNeeded) {
  const auto dir = test::freshDirectory("extreme-tunnel");
  const auto r = test::runCrater("run " + kSource +
                                     "/scenes/extreme/kn_1e3.yaml --set projectile.velocity=[0,-300] "
                                     "--out out --quiet", dir);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("tunnelling"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Use dt <="), std::string::npos) << r.output;
}

// One disk on the floor for 1e6 steps. It starts just touching, settles (e = 0.5 damps
// it within microseconds) to the static overlap delta_s = m g / k_n = 2.6e-11 m, and then
// must stay: the drift over the last half of the run below 1e-6 delta_s (no creep) and
// the speed below 1e-6 delta_s omega_0 (no jitter; omega_0 delta_s is the speed of an
// oscillation as large as the static overlap).
TEST(ExtremeResting, DiskOnAWallNeitherCreepsNorJitters) {
  const SceneDef scene = readScene(kSource + "/scenes/extreme/resting_wall.yaml");
  SceneWorld built = buildSceneWorld(scene, {}, true);
  World& world = *built.world;
  world.start();
  const Particles& p = world.particles();
  const double r = p.radius[0], m = p.mass[0];
  const double delta_s = m * 9.81 / scene.contact.kn;
  const double omega0 = std::sqrt(scene.contact.kn / m);
  double y_half = 0.0, fastest = 0.0;
  for (int k = 1; k <= 1000000; ++k) {
    world.step();
    if (k == 500000) y_half = p.y[0];
    if (k > 500000) fastest = std::max(fastest, std::hypot(p.vx[0], p.vy[0]));
  }
  std::printf("resting disk after 1e6 steps: overlap / delta_s - 1 = %.3g, drift = %.3g delta_s, "
              "max speed = %.3g delta_s omega0\n",
              (r - p.y[0]) / delta_s - 1.0, std::abs(p.y[0] - y_half) / delta_s,
              fastest / (delta_s * omega0));
  EXPECT_NEAR(r - p.y[0], delta_s, 1e-3 * delta_s) << "settled overlap";
  EXPECT_LT(std::abs(p.y[0] - y_half), 1e-6 * delta_s) << "creep";
  EXPECT_LT(std::abs(p.x[0] - 0.005), 1e-6 * delta_s) << "sideways creep";
  EXPECT_LT(fastest, 1e-6 * delta_s * omega0) << "jitter";
  EXPECT_LT(std::abs(p.omega[0]) * r, 1e-6 * delta_s * omega0) << "spin";
}

}  // namespace
}  // namespace crater
