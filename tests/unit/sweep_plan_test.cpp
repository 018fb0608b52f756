// Sweep files and their plans: the product's order and names, the --set values each run
// gets, one bed per distinct bed key, and messages that say where the mistake is.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "bed/size_distribution.hpp"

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
// Every run's index, for firstRunOfEachBed.
std::vector<std::size_t> allRuns(const RunPlan& plan) {
  std::vector<std::size_t> all(plan.runs.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  return all;
}

// A size distribution of one kind, the other fields at their defaults.
SizeDistributionDef monoSize(double diameter) {
  SizeDistributionDef size;
  size.diameter = diameter;
  return size;
}
SizeDistributionDef uniformSize(double min, double max) {
  SizeDistributionDef size;
  size.kind = SizeKind::kUniform;
  size.min = min;
  size.max = max;
  return size;
}

// The relative half-width w of a uniform size distribution in [d(1-w), d(1+w)].
double halfWidth(const SizeDistributionDef& size) { return (size.max - size.min) / (size.max + size.min); }

// `scene` with the bed size distribution, name and source file of `like`: a seed-literal run
// equals its primary run after this when only the bed's sizes differ.
SceneDef withBedSizeOf(SceneDef scene, const SceneDef& like) {
  scene.bed.size = like.bed.size;
  scene.name = like.name;
  scene.source_path = like.source_path;
  return scene;
}

// The same scene on another bed: the grain sizes, the grain count and the box width of `like`.
SceneDef withBedAndBoxOf(SceneDef scene, const SceneDef& like) {
  scene = withBedSizeOf(scene, like);
  scene.bed.count = like.bed.count;
  scene.domain.width = like.domain.width;
  return scene;
}

// The penetration study runs on the primary bed (uniform, w = 10 % around 1.5 mm), 18 D wide
// and 15 D deep, with the depth rest criterion, k_n = 4e6 N/m and dt = t_c/50; the
// seed-literal mono-sized bed is a separate sweep whose runs are the primary ones with the
// bed's size distribution and its box (12 D wide, 10 D deep) changed.
TEST(SweepPlan, ShippedStudies) {
  const RunPlan pen = buildRunPlan(readSweep(kScenes + "/reproduction/penetration_sweep.yaml"));
  EXPECT_EQ(pen.runs.size(), 3u * 13u * 5u);
  EXPECT_EQ(firstRunOfEachBed(pen, allRuns(pen)).size(), 15u);
  const RunPlan pen_mono = buildRunPlan(readSweep(kScenes + "/reproduction/penetration_mono_sweep.yaml"));
  ASSERT_EQ(pen_mono.runs.size(), pen.runs.size());
  EXPECT_EQ(firstRunOfEachBed(pen_mono, allRuns(pen_mono)).size(), 15u);
  for (std::size_t k = 0; k < pen.runs.size(); ++k) {
    const SceneDef& primary = pen.runs[k].scene;
    EXPECT_EQ(primary.bed.size.kind, SizeKind::kUniform) << k;
    EXPECT_NEAR(meanDiameter(primary.bed.size), 1.5e-3, 1e-15) << k;
    EXPECT_NEAR(halfWidth(primary.bed.size), 0.10, 1e-12) << k;
    EXPECT_DOUBLE_EQ(primary.projectiles.front().stop_depth_change, 0.01) << k;
    EXPECT_DOUBLE_EQ(primary.projectiles.front().stop_depth_window, 5.0e-3) << k;
    EXPECT_DOUBLE_EQ(primary.contact.kn, 4.0e6) << k;  // the finer set-up of the convergence rows
    EXPECT_DOUBLE_EQ(primary.time.dt_fraction, 0.02) << k;
    const double diameter = primary.projectiles.front().diameter;
    EXPECT_NEAR(primary.domain.width, 18.0 * diameter, 1e-12) << k;
    EXPECT_NEAR(pen_mono.runs[k].scene.domain.width, 12.0 * diameter, 1e-12) << k;
    // 1.5 times as deep as well as 1.5 times as wide: 2.25 times the grains, to a grain.
    EXPECT_NEAR(static_cast<double>(primary.bed.count), 2.25 * static_cast<double>(pen_mono.runs[k].scene.bed.count), 1.0) << k;
    EXPECT_EQ(pen_mono.runs[k].scene.bed.size, monoSize(1.5e-3)) << k;
    EXPECT_EQ(withBedAndBoxOf(pen_mono.runs[k].scene, primary), primary) << k;
  }
  // The structure sweep: the 12 mm disk's 12 D x 10 D bed (the mono study's), 1.5 mm mean
  // diameter in every case: mono, uniform with half-widths w = 2, 5, 10, 20 %, and a 50:50
  // mix in ratio 1.4.
  const RunPlan structure = buildRunPlan(readSweep(kScenes + "/reproduction/bed_structure_sweep.yaml"));
  ASSERT_EQ(structure.runs.size(), 6u * 3u);
  const double half_width[] = {0.02, 0.05, 0.10, 0.20};
  for (std::size_t b = 0; b < 6; ++b) {
    const BedDef& bed = structure.runs[3 * b].scene.bed;
    EXPECT_NEAR(meanDiameter(bed.size), 1.5e-3, 1e-15) << b;
    EXPECT_EQ(bed.count, pen_mono.runs.back().scene.bed.count);
    EXPECT_DOUBLE_EQ(structure.runs[3 * b].scene.domain.width, pen_mono.runs.back().scene.domain.width);
    if (b >= 1 && b <= 4) {
      EXPECT_NEAR(halfWidth(bed.size), half_width[b - 1], 1e-12);
    }
  }
  const SizeDistributionDef& mix = structure.runs[15].scene.bed.size;
  ASSERT_EQ(mix.diameters.size(), 2u);
  EXPECT_NEAR(mix.diameters[1] / mix.diameters[0], 1.4, 1e-12);
  EXPECT_EQ(mix.fractions, (std::vector<double>{0.5, 0.5}));
}

// The spin study likewise: the primary bed is uniform, w = 10 % around 0.9 mm, at k_n = 4e6 N/m
// and dt = t_c/50.
TEST(SweepPlan, ShippedSpinStudies) {
  const RunPlan spin = buildRunPlan(readSweep(kScenes + "/reproduction/spin_sweep.yaml"));
  EXPECT_EQ(spin.runs.size(), 5u * 5u);
  EXPECT_EQ(firstRunOfEachBed(spin, allRuns(spin)).size(), 5u);
  for (const PlannedRun& run : spin.runs) {
    EXPECT_EQ(run.scene.bed.size.kind, SizeKind::kUniform);
    EXPECT_NEAR(meanDiameter(run.scene.bed.size), 0.9e-3, 1e-15);
    EXPECT_NEAR(halfWidth(run.scene.bed.size), 0.10, 1e-12);
    EXPECT_DOUBLE_EQ(run.scene.projectiles.front().stop_depth_change, 0.01);
    // The larger bed of the spin-bed convergence sweep: 15 D x 7.5 D for the 8 mm disk.
    EXPECT_DOUBLE_EQ(run.scene.domain.width, 0.12);
    EXPECT_EQ(run.scene.bed.count, 9675);
    EXPECT_DOUBLE_EQ(run.scene.contact.kn, 4.0e6);  // the finer set-up of the spin convergence rows
    EXPECT_DOUBLE_EQ(run.scene.time.dt_fraction, 0.02);
  }
  // The seed-literal spin beds: mono-sized 0.9 mm and the seed's uniform 0.7-1.1 mm, each
  // with the primary scene's other keys (same omegas and seeds).
  const RunPlan spin_mono = buildRunPlan(readSweep(kScenes + "/reproduction/spin_mono_sweep.yaml"));
  ASSERT_EQ(spin_mono.runs.size(), 2u * 5u * 5u);
  EXPECT_EQ(firstRunOfEachBed(spin_mono, allRuns(spin_mono)).size(), 10u);
  EXPECT_EQ(spin_mono.runs.front().scene.bed.size, monoSize(0.9e-3));
  EXPECT_EQ(spin_mono.runs.back().scene.bed.size, uniformSize(0.7e-3, 1.1e-3));
  for (std::size_t k = 0; k < spin_mono.runs.size(); ++k) {
    const SceneDef& primary = spin.runs[k % spin.runs.size()].scene;
    EXPECT_EQ(withBedSizeOf(spin_mono.runs[k].scene, primary), primary) << k;
  }
}

// The convergence sweeps read, plan and pass every scene check; each set-up runs on the same
// bed seeds (paired: 1-3 unless the row gives the count), and
// each (set-up, seed) has its own bed where the set-up shapes it.
TEST(SweepPlan, ConvergenceSweepsArePairedBySeed) {
  const struct {
    const char* file;
    std::size_t runs, beds, seeds = 3;  // bed seeds 1..seeds, less `skipped`
    std::uint64_t skipped = 0;
  } kFiles[] = {{"bed_size_sweep.yaml", 4 * 2 * 3, 4 * 3}, {"time_step_sweep.yaml", 2 * 3, 2 * 3},
                {"stiffness_sweep.yaml", 2 * 3, 2 * 3}, {"spin_bed_sweep.yaml", 4 * 2 * 3, 4 * 3},
                {"time_step_steel_sweep.yaml", 2 * 3, 2 * 3}, {"stiffness_steel_sweep.yaml", 2 * 3, 2 * 3},
                {"time_step_fine_steel_sweep.yaml", 2 * 8, 2 * 8, 8},
                {"stiffness_stiffer_steel_sweep.yaml", 2 * 8, 2 * 8, 8}, {"bed_depth_steel_sweep.yaml", 2 * 3, 2 * 3},
                {"bed_width_steel_sweep.yaml", 2 * 3, 2 * 3}, {"bed_size_glass_sweep.yaml", 2 * 8, 2 * 8, 8},
                {"bed_size_levelled_glass_sweep.yaml", 2 * 8, 2 * 8, 8},
                {"bed_size_levelled_split_glass_sweep.yaml", 3 * 3, 3 * 3},
                {"bed_width_levelled_glass_sweep.yaml", 2 * 5, 2 * 5, 5},
                {"bed_width_wider_levelled_glass_sweep.yaml", 2 * 17, 2 * 17, 18, 14},
                {"bed_width_study_widest_levelled_glass_sweep.yaml", 2 * 17, 2 * 17, 18, 14},
                {"wall_friction_levelled_glass_sweep.yaml", 2 * 8, 2 * 8, 8},
                {"perturbation_steel_sweep.yaml", 2 * 3, 3},  // the start moves, the bed does not
                {"spin_stiffness_sweep.yaml", 2 * 2 * 3, 2 * 3}, {"spin_time_step_sweep.yaml", 2 * 2 * 3, 2 * 3},
                {"spin_perturbation_sweep.yaml", 2 * 2 * 3, 3}};
  for (const auto& f : kFiles) {
    const RunPlan plan = buildRunPlan(readSweep(kScenes + "/reproduction/convergence/" + f.file));
    EXPECT_EQ(plan.runs.size(), f.runs) << f.file;
    EXPECT_EQ(firstRunOfEachBed(plan, allRuns(plan)).size(), f.beds) << f.file;
    EXPECT_EQ(plan.def.plot.kind, "convergence") << f.file;
    std::map<std::string, std::set<std::uint64_t>> seeds;  // set-up -> its bed seeds
    for (const PlannedRun& run : plan.runs) seeds[run.labels.front()].insert(run.scene.bed.seed);
    std::set<std::uint64_t> expected;
    for (std::uint64_t seed = 1; seed <= f.seeds; ++seed) {
      if (seed != f.skipped) expected.insert(seed);
    }
    for (const auto& [setup, s] : seeds) EXPECT_EQ(s, expected) << f.file << " " << setup;
  }
}

// The study box against the widest one reuses the runs of the rows it joins: its 18 D runs of
// seeds 1-8 are the levelled bed-size row's study box, its 60.75 D runs the wider width row's.
TEST(SweepPlan, StudyAgainstWidestReusesTheRunsOfItsRows) {
  const std::string dir = kScenes + "/reproduction/convergence/";
  const RunPlan joined = buildRunPlan(readSweep(dir + "bed_width_study_widest_levelled_glass_sweep.yaml"));
  std::vector<SceneDef> sources;
  for (const char* file : {"bed_size_levelled_glass_sweep.yaml", "bed_width_wider_levelled_glass_sweep.yaml"}) {
    for (const PlannedRun& run : buildRunPlan(readSweep(dir + file)).runs) sources.push_back(run.scene);
  }
  std::size_t reused = 0;
  for (const PlannedRun& run : joined.runs) {
    const bool found = std::find(sources.begin(), sources.end(), run.scene) != sources.end();
    const bool expected = run.labels.front() == "60.75D" || run.scene.bed.seed <= 8;
    EXPECT_EQ(found, expected) << run.name;
    reused += found;
  }
  EXPECT_EQ(reused, 17u + 8u);
}

// The wide penetration study: the 12 mm disk at 13 speeds on five 40.5 D levelled beds. Its
// 65 m/s runs are the 27 D against 40.5 D width row's 40.5 D runs, scene for scene, and its
// other runs differ from those only in the speed.
TEST(SweepPlan, WidePenetrationStudyReusesTheWidthRowsBeds) {
  const RunPlan wide = buildRunPlan(readSweep(kScenes + "/reproduction/penetration_wide_sweep.yaml"));
  const RunPlan row = buildRunPlan(readSweep(kScenes + "/reproduction/convergence/bed_width_levelled_glass_sweep.yaml"));
  ASSERT_EQ(wide.runs.size(), 13u * 5u);
  EXPECT_EQ(firstRunOfEachBed(wide, allRuns(wide)).size(), 5u);
  std::size_t reused = 0;
  for (const PlannedRun& run : wide.runs) {
    const bool fast = run.scene.projectiles.at(0).velocity[1] == -65.0;
    for (const PlannedRun& other : row.runs) {
      if (other.labels.front() != "40.5D" || other.scene.bed.seed != run.scene.bed.seed) continue;
      SceneDef at_row_speed = run.scene;
      at_row_speed.projectiles.at(0).velocity = other.scene.projectiles.at(0).velocity;
      EXPECT_EQ(at_row_speed, other.scene) << run.name;
      reused += fast && run.scene == other.scene;
    }
  }
  EXPECT_EQ(reused, 5u);
}

// The density study: glass and steel 6 mm disks meet the same five primary beds (the bed
// does not depend on the projectile), at the penetration study's set-up.
TEST(SweepPlan, DensitySweepPairsBothDensitiesOnTheSameBeds) {
  const RunPlan plan = buildRunPlan(readSweep(kScenes + "/reproduction/density_sweep.yaml"));
  const RunPlan pen = buildRunPlan(readSweep(kScenes + "/reproduction/penetration_sweep.yaml"));
  ASSERT_EQ(plan.runs.size(), 5u * 3u * 2u);
  EXPECT_EQ(firstRunOfEachBed(plan, allRuns(plan)).size(), 5u);
  std::set<double> densities;
  for (const PlannedRun& run : plan.runs) {
    densities.insert(run.scene.projectiles.at(0).density);
    EXPECT_EQ(run.scene.projectiles.at(0).diameter, 6.0e-3);
    EXPECT_EQ(run.scene.bed.size, uniformSize(1.35e-3, 1.65e-3));
    EXPECT_EQ(run.scene.contact.kn, pen.runs.front().scene.contact.kn);
    EXPECT_EQ(run.scene.time.dt_fraction, pen.runs.front().scene.time.dt_fraction);
  }
  EXPECT_EQ(densities, (std::set<double>{2500.0, 7800.0}));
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
  // ... and the axis (or set entry) in the sweep file it came from.
  EXPECT_EQ(bad.rfind("s.yaml:2:8: vary[0]: run restitution=2: --set contact.restitution", 0), 0u) << bad;
  const std::string set = errorOf("scene: default.yaml\nset:\n  time.ned: 0.01\nvary: [{key: bed.seed, values: [1]}]\n");
  EXPECT_EQ(set.rfind("s.yaml:3:3: set: run seed=1: --set time.ned: unknown key 'time.ned'", 0), 0u) << set;
  EXPECT_NE(errorOf("scene: default.yaml\nvary: [{key: projectile.velocity, values: [[0, -5]]}]\n")
                .find("'labels' is required"),
            std::string::npos);
  EXPECT_NE(errorOf("scene: default.yaml\nvary: [{key: bed.seed, values: [1]}]\nplot: {x: speed}\n")
                .find("must be one of the swept columns"),
            std::string::npos);
}

}  // namespace
}  // namespace crater
