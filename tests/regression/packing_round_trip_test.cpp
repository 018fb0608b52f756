// Crater -> file -> Crater through the program: a run's prepared bed, exported by
// `crater export --state start --grains` in each format and given to a second run as
// bed.file, starts that run with the same grains bit for bit, and the second run is the
// first one (same state hash); the given bed writes nothing to the bed cache.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "io/packing_file.hpp"
#include "io/state_store.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

using test::runCrater;
using test::writeFile;

/// A 40-grain bed in a 20 x 30 mm box and a slow projectile; 1e-4 s, states every 5e-5 s.
std::string sceneText(const std::string& bed) {
  return "name: trip\ndomain: {width: 0.02, height: 0.03}\n" + bed +
         "projectile: {diameter: 4e-3, velocity: [0, -1]}\n"
         "time: {end: 1.0e-4}\noutput: {interval: 5.0e-5}\n";
}

nlohmann::json summaryOf(const std::filesystem::path& run) {
  return nlohmann::json::parse(test::readFile(run / "summary.json"));
}

std::size_t filesIn(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) n += entry.is_regular_file();
  return n;
}

TEST(PackingRoundTrip, ExportedBedStartsTheNextRunWithTheSameGrains) {
  const auto dir = test::freshDirectory("packing-round-trip");
  const auto cache = dir / "cache";
  ::setenv("CRATER_CACHE_DIR", cache.c_str(), 1);
  writeFile(dir / "a.yaml",
            sceneText("bed: {size: {kind: uniform, min: 1.2e-3, max: 1.8e-3}, count: 40, seed: 3}\n"));
  const auto a = runCrater("run a.yaml --quiet --out run-a", dir);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(filesIn(cache), 1u);
  const Snapshot start = readState(statePath(dir / "run-a", 0));
  for (const char* format : {"csv", "lammps-data", "lammps-dump"}) {
    SCOPED_TRACE(format);
    const std::string file = std::string("bed.") + format;
    const auto exported = runCrater(std::string("export run-a --state start --grains --format ") +
                                        format + " --out " + file, dir);
    ASSERT_EQ(exported.exit_code, 0) << exported.output;
    writeFile(dir / "b.yaml", sceneText(std::string("bed: {file: ") + file + ", format: " + format + "}\n"));
    std::filesystem::remove_all(dir / "run-b");
    const auto b = runCrater("run b.yaml --quiet --out run-b", dir);
    ASSERT_EQ(b.exit_code, 0) << b.output;
    EXPECT_EQ(filesIn(cache), 1u) << "a given bed is not cached";
    const Snapshot again = readState(statePath(dir / "run-b", 0));
    ASSERT_EQ(again.size(), start.size());
    int grains = 0;
    for (std::size_t k = 0; k < start.size(); ++k) {
      if (start.kind[k] != BodyKind::kGrain) continue;
      ++grains;
      EXPECT_EQ(again.id[k], start.id[k]);
      EXPECT_EQ(again.x[k], start.x[k]) << "grain " << start.id[k];
      EXPECT_EQ(again.y[k], start.y[k]) << "grain " << start.id[k];
      EXPECT_EQ(again.vx[k], start.vx[k]) << "grain " << start.id[k];
      EXPECT_EQ(again.vy[k], start.vy[k]) << "grain " << start.id[k];
      EXPECT_EQ(again.omega[k], start.omega[k]) << "grain " << start.id[k];
      EXPECT_EQ(again.radius[k], start.radius[k]) << "grain " << start.id[k];
    }
    EXPECT_EQ(grains, 40);
    // --state start is the run's start in full precision, so the second run is the first
    // one, bit for bit.
    EXPECT_EQ(summaryOf(dir / "run-b")["state_hash"], summaryOf(dir / "run-a")["state_hash"]);
    EXPECT_EQ(test::readFile(dir / "run-b" / "final_state.csv"),
              test::readFile(dir / "run-a" / "final_state.csv"));
  }
  ::unsetenv("CRATER_CACHE_DIR");
}

// --state picks a stored state by its time; a time no state is near is refused, and so is
// an export without --format.
TEST(PackingRoundTrip, ExportPicksTheStateByTime) {
  const auto dir = test::freshDirectory("packing-export-state");
  writeFile(dir / "a.yaml",
            "name: pair\nbodies:\n  - {x: 0, y: 0, radius: 1e-3, vx: 1}\n  - {x: 3e-3, y: 0, radius: 1e-3}\n"
            "gravity: [0, 0]\ntime: {end: 1.0e-3}\noutput: {interval: 5.0e-4}\n");
  ASSERT_EQ(runCrater("run a.yaml --quiet --out run", dir).exit_code, 0);
  const auto picked = runCrater("export run --state 5e-4 --format csv --out mid.csv", dir);
  ASSERT_EQ(picked.exit_code, 0) << picked.output;
  // Body 0 moves at 1 m/s and meets nothing before x = 1e-3 m: x = 5e-4 m at t = 5e-4 s,
  // to within the step (the state is taken at the step nearest 5e-4 s, dt < 1e-7 s).
  const auto bodies = parsePacking(test::readFile(dir / "mid.csv"), PackingFormat::kCsv, "mid.csv");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].kind, BodyKind::kBody);
  EXPECT_NEAR(bodies[0].x, 5.0e-4, 1.0e-7);
  EXPECT_EQ(bodies[0].vx, 1.0);
  const auto help = runCrater("export --help", dir);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--format csv|lammps-data|lammps-dump"), std::string::npos) << help.output;
  const auto no_format = runCrater("export run", dir);
  EXPECT_EQ(no_format.exit_code, 2);
  EXPECT_NE(no_format.output.find("needs --format"), std::string::npos) << no_format.output;
  const auto far = runCrater("export run --state 0.3 --format csv", dir);
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_NE(far.output.find("--state 0.3: no stored state within 0.00025 s"), std::string::npos)
      << far.output;
}

// --state start rebuilds the start from scene.yaml; when that is no longer the run's (its
// bed file was edited since), it says so instead of exporting another bed.
TEST(PackingRoundTrip, StartThatNoLongerMatchesTheRunIsRefused) {
  const auto dir = test::freshDirectory("packing-export-stale");
  writeFile(dir / "bed.csv", "x,y,radius\n0.002,0.001,0.001\n0.004,0.001,0.001\n");
  writeFile(dir / "a.yaml", sceneText("bed: {file: bed.csv}\n"));
  ASSERT_EQ(runCrater("run a.yaml --quiet --out run", dir).exit_code, 0);
  EXPECT_EQ(runCrater("export run --state start --format csv --out s.csv", dir).exit_code, 0);
  writeFile(dir / "bed.csv", "x,y,radius\n0.002,0.001,0.001\n0.0045,0.001,0.001\n");
  const auto stale = runCrater("export run --state start --format csv --out s.csv", dir);
  EXPECT_EQ(stale.exit_code, 2);
  EXPECT_NE(stale.output.find("is not the run's stored first state"), std::string::npos) << stale.output;
  EXPECT_EQ(runCrater("export run --state 0 --format csv --out s.csv", dir).exit_code, 0);
}

}  // namespace
}  // namespace crater
