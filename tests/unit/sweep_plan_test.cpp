// Sweep files and their plans: the product's order and names, the --set values each run
// gets, one bed per distinct bed key, and messages that say where the mistake is.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "scene/sweep_reader.hpp"
#include "support/test_support.hpp"
#include "sweep/run_plan.hpp"

namespace crater {
namespace {

const std::string kScenes = std::string(CRATER_SOURCE_DIR) + "/scenes";

std::string errorOf(const std::string& text) {
  try {
    buildRunPlan(parseSweep(text, "s.yaml", kScenes));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepPlan, ProductRunsFirstAxisSlowestWithTemplatesAndRanges) {
  const RunPlan plan = buildRunPlan(parseSweep(R"(name: p
scene: default.yaml
set: {time.end: 0.01}
vary:
  - {key: projectile.diameter, column: diameter, values: [6.0e-3, 8.0e-3]}
  - {key: projectile.velocity, column: speed, range: {from: 5, to: 15, step: 5}, template: "[0, -{}]"}
)", "p.yaml", kScenes));
  ASSERT_EQ(plan.runs.size(), 6u);
  EXPECT_EQ(plan.columns, (std::vector<std::string>{"diameter", "speed"}));
  EXPECT_EQ(plan.runs[0].name, "diameter=6.0e-3_speed=5");
  EXPECT_EQ(plan.runs[1].name, "diameter=6.0e-3_speed=10");
  EXPECT_EQ(plan.runs[5].name, "diameter=8.0e-3_speed=15");
  EXPECT_EQ(plan.runs[4].sets, (std::vector<std::string>{"time.end=0.01", "projectile.diameter=8.0e-3",
                                                         "projectile.velocity=[0, -10]"}));
  EXPECT_DOUBLE_EQ(plan.runs[4].scene.projectiles.at(0).velocity[1], -10.0);
  EXPECT_DOUBLE_EQ(plan.runs[4].scene.projectiles.at(0).diameter, 8.0e-3);
  EXPECT_DOUBLE_EQ(plan.runs[4].scene.time.end, 0.01);
  // The projectile does not shape the bed: all six runs share one bed.
  std::vector<std::size_t> all{0, 1, 2, 3, 4, 5};
  EXPECT_EQ(firstRunOfEachBed(plan, all), (std::vector<std::size_t>{0}));
}

TEST(SweepPlan, DistinctSeedsAreDistinctBeds) {
  const RunPlan plan = buildRunPlan(parseSweep(R"(scene: default.yaml
vary:
  - {key: projectile.omega, values: [-500, 0, 500]}
  - {key: bed.seed, column: seed, values: [1, 2]}
  - key: bed.size
    column: bed
    values: [{kind: mono, diameter: 1.5e-3}, {kind: uniform, min: 1.0e-3, max: 2.0e-3}]
    labels: [mono, poly]
)", "s.yaml", kScenes));
  ASSERT_EQ(plan.runs.size(), 12u);
  EXPECT_EQ(plan.runs[3].name, "omega=-500_seed=2_bed=poly");
  EXPECT_EQ(plan.runs[3].scene.bed.size.kind, SizeKind::kUniform);
  std::vector<std::size_t> all(12);
  for (std::size_t k = 0; k < 12; ++k) all[k] = k;
  EXPECT_EQ(firstRunOfEachBed(plan, all), (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(SweepPlan, KeysThatChangeTogether) {
  const RunPlan plan = buildRunPlan(parseSweep(R"(scene: default.yaml
vary:
  - keys: [projectile.diameter, domain.width, bed.count]
    column: diameter
    values: [[6.0e-3, 0.05, 300], [9.0e-3, 0.07, 500]]
  - {key: bed.seed, column: seed, values: [1, 2]}
)", "k.yaml", kScenes));
  ASSERT_EQ(plan.runs.size(), 4u);
  EXPECT_EQ(plan.runs[2].name, "diameter=9.0e-3_seed=1");
  EXPECT_DOUBLE_EQ(plan.runs[2].scene.domain.width, 0.07);
  EXPECT_EQ(plan.runs[2].scene.bed.count, 500);
  EXPECT_DOUBLE_EQ(plan.runs[2].scene.projectiles.at(0).diameter, 9.0e-3);
  EXPECT_EQ(firstRunOfEachBed(plan, {0, 1, 2, 3}), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_NE(errorOf("scene: default.yaml\nvary: [{keys: [bed.seed, bed.count], values: [1]}]\n")
                .find("must be a list of 2 values"),
            std::string::npos);
}

// The studies of docs/reproduction.md: their size and their beds, as the report states.
TEST(SweepPlan, ShippedStudies) {
  const RunPlan pen = buildRunPlan(readSweep(kScenes + "/reproduction/penetration_sweep.yaml"));
  std::vector<std::size_t> all(pen.runs.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  EXPECT_EQ(pen.runs.size(), 3u * 13u * 5u);
  EXPECT_EQ(firstRunOfEachBed(pen, all).size(), 15u);
  const RunPlan spin = buildRunPlan(readSweep(kScenes + "/reproduction/spin_sweep.yaml"));
  all.resize(spin.runs.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  EXPECT_EQ(spin.runs.size(), 2u * 5u * 5u);
  EXPECT_EQ(firstRunOfEachBed(spin, all).size(), 10u);
}

TEST(SweepPlan, MistakesNameTheFileLineAndKey) {
  EXPECT_EQ(errorOf("scene: default.yaml\nvary:\n  - {key: bed.seed, valus: [1]}\n").rfind("s.yaml:3:21: unknown key 'vary[0].valus'", 0), 0u)
      << errorOf("scene: default.yaml\nvary:\n  - {key: bed.seed, valus: [1]}\n");
  EXPECT_NE(errorOf("scene: default.yaml\nvary:\n  - {key: bed.seed, valus: [1]}\n").find("did you mean 'vary[0].values'"),
            std::string::npos);
  EXPECT_NE(errorOf("scene: nowhere.yaml\nvary: [{key: bed.seed, values: [1]}]\n").find("no such scene file"),
            std::string::npos);
  EXPECT_NE(errorOf("scene: default.yaml\nvary: [{key: bed.seed, range: {from: 3, to: 1, step: 1}}]\n")
                .find("must be >= from"),
            std::string::npos);
  // A value the scene refuses names the run and the --set key.
  const std::string bad = errorOf("scene: default.yaml\nvary: [{key: contact.restitution, values: [0.5, 2]}]\n");
  EXPECT_NE(bad.find("run restitution=2: --set contact.restitution"), std::string::npos) << bad;
  EXPECT_NE(errorOf("scene: default.yaml\nvary: [{key: projectile.velocity, values: [[0, -5]]}]\n")
                .find("'labels' is required"),
            std::string::npos);
  EXPECT_NE(errorOf("scene: default.yaml\nvary: [{key: bed.seed, values: [1]}]\nplot: {x: speed}\n")
                .find("must be one of the swept columns"),
            std::string::npos);
}

}  // namespace
}  // namespace crater
