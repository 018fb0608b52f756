// crater sweep end to end, on tiny beds and short runs: the table and the plots, each bed
// prepared once just before its first run, resuming a killed sweep, continuing an
// interrupted run from its checkpoint, and MPI against threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/test_support.hpp"

namespace crater {
namespace {

using test::csvRows;
using test::readFile;
using test::writeFile;

// 150 grains in a 3 cm box, a 6 mm disk; end_at_stop off so each run lasts time.end.
void writeTinySweep(const std::filesystem::path& dir, double end_time) {
  writeFile(dir / "tiny.yaml", R"(name: tiny
domain: {width: 0.03, height: 0.06}
bed: {size: {kind: mono, diameter: 1.5e-3}, count: 150, seed: 1}
projectile: {diameter: 6.0e-3, velocity: [0, -5], end_at_stop: false}
time: {end: )" + std::to_string(end_time) + R"(, dt_fraction: 0.05}
output: {interval: 2.5e-4, states: false}
)");
  writeFile(dir / "tiny_sweep.yaml", R"(name: tiny-sweep
scene: tiny.yaml
vary:
  - {key: projectile.velocity, column: speed, range: {from: 5, to: 10, step: 5}, template: "[0, -{}]"}
  - {key: bed.seed, column: seed, values: [1, 2]}
plot: {kind: generic, x: speed, ensemble: seed}
)");
}

/// DIR/NAME_sweep.yaml: a sweep named NAME of tiny.yaml over one axis (`axis`, one `vary`
/// entry), without plots.
void writeOneAxisSweep(const std::filesystem::path& dir, const std::string& name, const std::string& axis) {
  writeFile(dir / (name + "_sweep.yaml"),
            "name: " + name + "\nscene: tiny.yaml\nvary:\n  - " + axis + "\nplot: {kind: none}\n");
}

/// "cd DIR && CRATER_CACHE_DIR=DIR/cache crater ARGS 2>&1"
test::ProgramResult sweepIn(const std::filesystem::path& dir, const std::string& args,
                            const std::string& launcher = "") {
  const std::string command = "cd '" + dir.string() + "' && CRATER_CACHE_DIR='" + (dir / "cache").string() +
                              "' " + launcher + "'" + CRATER_BINARY + "' " + args + " 2>&1";
  test::ProgramResult result;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  std::size_t got = 0;
  while ((got = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, got);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// The table without the columns that change from one identical sweep to the next.
std::string withoutTimings(const std::string& table) {
  std::string out;
  for (auto& row : csvRows(table)) {
    row.resize(row.size() - 2);  // wall_time_s, particle_steps_per_s (run_record.hpp)
    for (const auto& c : row) out += c + ",";
    out += "\n";
  }
  return out;
}

std::filesystem::file_time_type mtime(const std::filesystem::path& p) {
  return std::filesystem::last_write_time(p);
}

/// Starts `crater sweep SWEEP --jobs 1 --out out` in DIR in the background, its output in
/// DIR/first.log; returns crater's own pid (in braces, so that $! is not a shell's and a
/// signal hits the sweep).
pid_t startSweep(const std::filesystem::path& dir, const std::string& sweep = "tiny_sweep.yaml") {
  const std::string start = "cd '" + dir.string() + "' && { CRATER_CACHE_DIR='" + (dir / "cache").string() +
                            "' '" + CRATER_BINARY + "' sweep " + sweep + " --jobs 1 --out out > first.log 2>&1 & "
                            "echo $! > pid; }";
  EXPECT_EQ(std::system(start.c_str()), 0);
  return std::stoi(readFile(dir / "pid"));
}

/// The folders under RUNS whose summary.json has the given status.
std::vector<std::filesystem::path> runsWithStatus(const std::filesystem::path& runs, const std::string& status) {
  std::vector<std::filesystem::path> found;
  if (!std::filesystem::exists(runs)) return found;
  for (const auto& e : std::filesystem::directory_iterator(runs)) {
    const auto summary = e.path() / "summary.json";
    if (std::filesystem::exists(summary) &&
        readFile(summary).find("\"status\": \"" + status + "\"") != std::string::npos) {
      found.push_back(e.path());
    }
  }
  return found;
}

/// Waits (at most two minutes) until `ready` holds.
template <typename Ready>
void waitFor(Ready ready) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!ready() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

TEST(Sweep, TwoByTwoWritesTheTableAndPlotsWithEachBedPreparedOnce) {
  const auto dir = test::freshDirectory("sweep-2x2");
  writeTinySweep(dir, 0.004);
  const auto r = sweepIn(dir, "sweep tiny_sweep.yaml --jobs 2 --out out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = csvRows(readFile(dir / "out" / "sweep.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0][0], "run");
  EXPECT_EQ(rows[0][1], "speed");
  EXPECT_EQ(rows[0][2], "seed");
  EXPECT_EQ(rows[0][3], "status");
  EXPECT_EQ(rows[0][4], "max_depth");
  auto column = [&](const std::string& name) {
    const auto at = std::find(rows[0].begin(), rows[0].end(), name);
    EXPECT_NE(at, rows[0].end()) << name;
    return static_cast<std::size_t>(at - rows[0].begin());
  };
  const std::size_t speed = column("impact_speed"), at_1ms = column("depth_at_0.001"),
                    at_5ms = column("depth_at_0.005");
  std::map<std::string, int> seen;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    EXPECT_EQ(row[3], "done") << row[0];
    ++seen[row[1] + "/" + row[2]];
    // The table holds the run's own summary (a second path to the same figure).
    const auto s = nlohmann::json::parse(readFile(dir / "out" / "runs" / row[0] / "summary.json"));
    EXPECT_DOUBLE_EQ(std::stod(row[4]), s["projectile"]["max_depth"].get<double>()) << row[0];
    EXPECT_DOUBLE_EQ(std::stod(s["projectile"]["impact_speed"].dump()), std::stod(row[speed])) << row[0];
    EXPECT_NEAR(std::stod(row[speed]), std::stod(row[1]), 0.01) << "the swept speed reached the run";
    // projectile.depth_at: 1 ms after impact is inside the 4 ms run, 5 ms is not (empty).
    EXPECT_DOUBLE_EQ(std::stod(row[at_1ms]), s["projectile"]["depth_at"]["0.001"].get<double>()) << row[0];
    EXPECT_TRUE(s["projectile"]["depth_at"]["0.005"].is_null()) << row[0];
    EXPECT_EQ(row[at_5ms], "") << row[0];
    // The bed's structure, measured before the first step, reaches the table.
    const auto& structure = s["bed"]["structure"];
    EXPECT_EQ(structure["neighbour_rule"], "radical-voronoi");
    for (const char* key : {"packing_fraction", "coordination", "rattler_fraction", "psi6",
                            "crystalline_fraction", "surface_roughness"}) {
      const std::size_t at_key = column(key);
      EXPECT_DOUBLE_EQ(std::stod(row[at_key]), structure[key].get<double>()) << key << " " << row[0];
    }
    EXPECT_GT(structure["packing_fraction"].get<double>(), 0.5);
    EXPECT_LT(structure["packing_fraction"].get<double>(), 0.91);
    // Each bed was made before the first run that needs it, so every run found it cached.
    EXPECT_TRUE(s["bed"]["from_cache"].get<bool>()) << row[0];
  }
  EXPECT_EQ(seen, (std::map<std::string, int>{{"10/1", 1}, {"10/2", 1}, {"5/1", 1}, {"5/2", 1}}));
  EXPECT_NE(r.output.find("bed 2/2 ready"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("bed 3/"), std::string::npos) << r.output;
  const std::string png = readFile(dir / "out" / "plots" / "depth.png");
  ASSERT_GT(png.size(), 5000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(readFile(dir / "out" / "plots" / "analysis.md").find("4 of 4 runs done"), std::string::npos);
}

/// Where `text` first appears in `output`, failing the test if it does not.
std::size_t positionOf(const std::string& output, const std::string& text) {
  const std::size_t at = output.find(text);
  EXPECT_NE(at, std::string::npos) << "no '" << text << "' in:\n" << output;
  return at;
}

// One job: the second bed is made after the first bed's run, so a sweep stopped there keeps
// that run rather than a bed no run has used.
TEST(Sweep, EachBedIsPreparedJustBeforeTheFirstRunThatNeedsIt) {
  const auto dir = test::freshDirectory("sweep-bed-order");
  writeTinySweep(dir, 0.004);
  const auto r = sweepIn(dir, "sweep tiny_sweep.yaml --jobs 1 --out out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::size_t first_note = positionOf(r.output, "bed of speed=5_seed=1 (seed 1): settling, t = ");
  const std::size_t first_bed = positionOf(r.output, "bed 1/2 ready (150 grains, seed 1, prepared in");
  EXPECT_LT(first_note, first_bed) << "no note while the bed settled:\n" << r.output;
  const std::size_t first_run = positionOf(r.output, "| speed=5_seed=1 done");
  const std::size_t second_bed = positionOf(r.output, "bed 2/2 ready (150 grains, seed 2, prepared in");
  const std::size_t second_run = positionOf(r.output, "| speed=5_seed=2 done");
  EXPECT_LT(first_bed, first_run);
  EXPECT_LT(first_run, second_bed) << r.output;
  EXPECT_LT(second_bed, second_run);
  EXPECT_EQ(r.output.find("bed 3/"), std::string::npos) << r.output;
}

// Two jobs start two runs on the same bed: one prepares it while the other waits, then
// loads it from the cache.
TEST(Sweep, RunsOnOneBedWaitForItsOnePreparation) {
  const auto dir = test::freshDirectory("sweep-bed-shared");
  writeTinySweep(dir, 0.004);
  writeOneAxisSweep(dir, "speeds",
                    R"({key: projectile.velocity, column: speed, values: ["[0, -5]", "[0, -10]"], labels: [5, 10]})");
  const auto r = sweepIn(dir, "sweep speeds_sweep.yaml --jobs 2 --out out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  positionOf(r.output, "bed 1/1 ready (150 grains, seed 1, prepared in");
  EXPECT_EQ(r.output.find("bed 2/"), std::string::npos) << "the bed was prepared twice:\n" << r.output;
  // A settling note at the start, the next a minute later: one for a bed of seconds.
  const std::size_t note = positionOf(r.output, ": settling, t = ");
  EXPECT_EQ(r.output.find(": settling, t = ", note + 1), std::string::npos) << r.output;
  for (const char* run : {"speed=5", "speed=10"}) {
    const auto s = nlohmann::json::parse(readFile(dir / "out" / "runs" / run / "summary.json"));
    EXPECT_EQ(s["status"], "done") << run;
    EXPECT_TRUE(s["bed"]["from_cache"].get<bool>()) << run;
  }
}

// A bed that only its preparation can refuse (levelled above its own surface) fails its
// run, with the reason in its summary; the sweep runs the others and exits 3.
TEST(Sweep, ABedThatCannotBePreparedFailsItsRunsAndTheSweepGoesOn) {
  const auto dir = test::freshDirectory("sweep-bed-fails");
  writeTinySweep(dir, 0.004);
  writeOneAxisSweep(dir, "levels", R"({key: bed.level, column: level, values: [0.05, 0.006]})");
  const auto r = sweepIn(dir, "sweep levels_sweep.yaml --jobs 1 --out out");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const auto failed = nlohmann::json::parse(readFile(dir / "out" / "runs" / "level=0.05" / "summary.json"));
  EXPECT_EQ(failed["status"], "failed");
  EXPECT_NE(failed["message"].get<std::string>().find("its bed could not be prepared: bed.level = 0.05 m lies above"),
            std::string::npos) << failed.dump();
  const auto rows = csvRows(readFile(dir / "out" / "sweep.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][2], "failed");
  EXPECT_EQ(rows[2][2], "done");
}

// A tiny convergence sweep end to end: two time steps on the same three bed seeds; the
// report's paired relative difference of max_depth is the mean of (fine - coarse) / coarse
// over the seeds, recomputed here from sweep.csv.
TEST(Sweep, ConvergenceReportPairsTheRunsBySeed) {
  const auto dir = test::freshDirectory("sweep-convergence");
  writeTinySweep(dir, 0.003);
  writeFile(dir / "conv.yaml", R"(name: conv
scene: tiny.yaml
vary:
  - {key: time.dt_fraction, column: dt_fraction, values: [0.05, 0.02]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: dt_fraction, ensemble: seed}
)");
  const auto r = sweepIn(dir, "sweep conv.yaml --jobs 2 --out out --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = csvRows(readFile(dir / "out" / "sweep.csv"));
  ASSERT_EQ(rows.size(), 7u);
  const std::size_t depth = static_cast<std::size_t>(
      std::find(rows[0].begin(), rows[0].end(), "max_depth") - rows[0].begin());
  std::map<std::string, std::map<std::string, double>> at;  // dt_fraction -> seed -> depth
  for (std::size_t i = 1; i < rows.size(); ++i) at[rows[i][1]][rows[i][2]] = std::stod(rows[i][depth]);
  double sum = 0.0;
  for (const char* seed : {"1", "2", "3"}) sum += (at["0.02"][seed] - at["0.05"][seed]) / at["0.05"][seed];
  const auto fits = nlohmann::json::parse(readFile(dir / "out" / "plots" / "fits.json"));
  EXPECT_EQ(fits["reference"], "0.05");
  const auto& paired = fits["paired"]["None"]["0.02"]["max_depth"];
  EXPECT_EQ(paired["n"], 3);
  EXPECT_NEAR(paired["mean"].get<double>(), sum / 3.0, 1e-12);
  EXPECT_GT(paired["ci"].get<double>(), 0.0);
  EXPECT_NE(readFile(dir / "out" / "plots" / "analysis.md").find("Paired relative differences"),
            std::string::npos);
}

TEST(Sweep, AKilledSweepResumesWithoutRerunningCompletedRuns) {
  const auto dir = test::freshDirectory("sweep-resume");
  writeTinySweep(dir, 0.02);  // about a second per run
  const pid_t pid = startSweep(dir);
  const auto runs = dir / "out" / "runs";
  auto completed = [&] {
    std::vector<std::filesystem::path> done;
    for (const auto& run : runsWithStatus(runs, "done")) done.push_back(run / "summary.json");
    return done;
  };
  const auto table = dir / "out" / "sweep.csv";
  auto tableRowsDone = [&] {
    std::vector<std::string> done;
    if (!std::filesystem::exists(table)) return done;
    const auto rows = csvRows(readFile(table));
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (rows[i][3] == "done") done.push_back(rows[i][0]);
    }
    return done;
  };
  waitFor([&] { return !tableRowsDone().empty(); });  // the table follows each finished run
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto before = completed();
  ASSERT_GE(before.size(), 1u);
  ASSERT_LT(before.size(), 4u) << "every run ended before the kill; the test needs longer runs";
  ASSERT_EQ(csvRows(readFile(table)).size(), 5u) << "the table lists every planned run";
  for (const std::string& name : tableRowsDone()) {
    EXPECT_TRUE(std::filesystem::exists(runs / name / "summary.json")) << name << " is done in the table only";
  }
  std::map<std::filesystem::path, std::filesystem::file_time_type> times;
  for (const auto& p : before) times[p] = mtime(p);

  const auto r = sweepIn(dir, "sweep tiny_sweep.yaml --jobs 2 --out out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(before.size()) + " complete already"), std::string::npos) << r.output;
  for (const auto& [path, time] : times) EXPECT_EQ(mtime(path), time) << path << " was run again";
  EXPECT_EQ(completed().size(), 4u);
  const auto rows = csvRows(readFile(dir / "out" / "sweep.csv"));
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][3], "done");
  // A third call runs nothing.
  const auto again = sweepIn(dir, "sweep tiny_sweep.yaml --out out");
  EXPECT_NE(again.output.find("4 complete already"), std::string::npos) << again.output;
}

// Ctrl-C stops the run in flight after its step and checkpoints it, and the progress line
// and sweep.json count it as interrupted, not failed, and the run after it as not run; the
// next call continues that run from its checkpoint, without its bed, and the table is the
// one of a sweep never stopped.
TEST(Sweep, AnInterruptedRunContinuesFromItsCheckpointBitForBit) {
  const auto dir = test::freshDirectory("sweep-continue");
  writeTinySweep(dir, 0.2);  // a few seconds per run
  writeOneAxisSweep(dir, "seeds", R"({key: bed.seed, column: seed, values: [1, 2, 3]})");
  const auto reference = sweepIn(dir, "sweep seeds_sweep.yaml --jobs 1 --out reference");
  ASSERT_EQ(reference.exit_code, 0) << reference.output;

  const pid_t pid = startSweep(dir, "seeds_sweep.yaml");
  const auto runs = dir / "out" / "runs";
  // The last run's first checkpoint is written as its stepping starts.
  waitFor([&] { return std::filesystem::exists(runs / "seed=2" / "checkpoint.bin"); });
  ASSERT_EQ(kill(pid, SIGINT), 0);
  waitFor([&] { return readFile(dir / "first.log").find("sweep interrupted") != std::string::npos; });
  const auto stopped = runsWithStatus(runs, "interrupted");
  ASSERT_EQ(stopped.size(), 1u) << readFile(dir / "first.log");
  ASSERT_TRUE(std::filesystem::exists(stopped.front() / "checkpoint.bin"));
  // The stopped run is still to do, not a failure.
  EXPECT_NE(readFile(dir / "first.log").find("1/3 runs done (0 skipped, 0 failed, 1 interrupted)"), std::string::npos)
      << readFile(dir / "first.log");
  const auto facts = nlohmann::json::parse(readFile(dir / "out" / "sweep.json"));
  EXPECT_EQ(facts["ran_on_rank0"], 2) << facts.dump();  // seed 3 never started
  EXPECT_EQ(facts["interrupted_on_rank0"], 1) << facts.dump();
  EXPECT_EQ(facts["failed_on_rank0"], 0) << facts.dump();
  EXPECT_EQ(facts["exit_code"], 130) << facts.dump();
  std::filesystem::remove_all(dir / "cache");  // the checkpoint holds the bed

  const auto r = sweepIn(dir, "sweep seeds_sweep.yaml --jobs 1 --out out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Only the bed of the run that never started is prepared.
  EXPECT_NE(r.output.find("bed 1/1 ready"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("seed 2, "), std::string::npos) << "the resumed run's bed was prepared:\n" << r.output;
  EXPECT_NE(r.output.find("(1 from their checkpoints)"), std::string::npos) << r.output;
  const auto summary = nlohmann::json::parse(readFile(stopped.front() / "summary.json"));
  EXPECT_EQ(summary.value("resumes", 0), 1) << "the run started again instead of continuing";
  const auto same_run = dir / "reference" / "runs" / stopped.front().filename() / "summary.json";
  EXPECT_EQ(summary["state_hash"], nlohmann::json::parse(readFile(same_run))["state_hash"]);
  EXPECT_FALSE(std::filesystem::exists(stopped.front() / "checkpoint.bin")) << "a done run keeps none";
  EXPECT_EQ(withoutTimings(readFile(dir / "out" / "sweep.csv")),
            withoutTimings(readFile(dir / "reference" / "sweep.csv")));
}

// A folder with the planned scene.yaml but a checkpoint that does not decode (another
// build's, a damaged file) is cleared and its run starts again, to the same result.
TEST(Sweep, ACheckpointThatDoesNotReadIsRunAgainFromTheStart) {
  const auto dir = test::freshDirectory("sweep-bad-checkpoint");
  writeTinySweep(dir, 0.004);
  const auto reference = sweepIn(dir, "sweep tiny_sweep.yaml --jobs 2 --out reference");
  ASSERT_EQ(reference.exit_code, 0) << reference.output;
  const std::string name = "speed=5_seed=2";
  const auto run = dir / "out" / "runs" / name;
  std::filesystem::create_directories(run);
  std::filesystem::copy_file(dir / "reference" / "runs" / name / "scene.yaml", run / "scene.yaml");
  writeFile(run / "checkpoint.bin", "not a checkpoint");

  const auto r = sweepIn(dir, "sweep tiny_sweep.yaml --jobs 2 --out out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("(1 from their checkpoints)"), std::string::npos) << r.output;
  const auto summary = nlohmann::json::parse(readFile(run / "summary.json"));
  EXPECT_EQ(summary.value("status", ""), "done");
  EXPECT_EQ(summary.value("resumes", -1), 0);
  EXPECT_EQ(withoutTimings(readFile(dir / "out" / "sweep.csv")),
            withoutTimings(readFile(dir / "reference" / "sweep.csv")));
}

#if defined(CRATER_MPI_SWITCHED_OFF)
#define CRATER_NEEDS_MPI() \
  GTEST_SKIP() << "MPI is switched off in this build (CMAKE_DISABLE_FIND_PACKAGE_MPI, as scripts/sanitize.sh does)"
#elif !defined(CRATER_HAVE_MPI)
#define CRATER_NEEDS_MPI() CRATER_NEEDS(false, "crater was built without MPI (Debian: libopenmpi-dev openmpi-bin)")
#else
#define CRATER_NEEDS_MPI() (void)0
#endif

/// The launcher of a two-rank sweep (as root, oversubscribed on a one-core machine).
const char* const kTwoRanks =
    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 mpirun -np 2 ";

TEST(Sweep, MpiWithTwoRanksGivesTheSameTableAsTwoJobs) {
  CRATER_NEEDS_MPI();
  const auto dir = test::freshDirectory("sweep-mpi");
  writeTinySweep(dir, 0.004);
  const auto threads = sweepIn(dir, "sweep tiny_sweep.yaml --jobs 2 --out threads");
  ASSERT_EQ(threads.exit_code, 0) << threads.output;
  const auto mpi = sweepIn(dir, "sweep tiny_sweep.yaml --out mpi", kTwoRanks);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  EXPECT_NE(mpi.output.find("[rank 1/2]"), std::string::npos) << "rank 1 ran nothing:\n" << mpi.output;
  EXPECT_NE(mpi.output.find("[rank 0/2]"), std::string::npos) << mpi.output;
  const std::string a = readFile(dir / "threads" / "sweep.csv");
  const std::string b = readFile(dir / "mpi" / "sweep.csv");
  EXPECT_EQ(csvRows(b).size(), 5u);
  EXPECT_EQ(withoutTimings(a), withoutTimings(b));
  EXPECT_NE(a, b) << "the wall-time columns should differ; is the comparison looking at anything?";
}

// Under MPI each rank prepares its share of the beds before any run. Rank 0's bed (level
// 0.05 m, above the surface) cannot be made: rank 0's run on it fails with the bed's
// error, rank 1's run on it fails as it tries the bed itself, and both runs on rank 1's bed
// are done.
TEST(Sweep, UnderMpiABedThatCannotBePreparedFailsItsRunsOnEveryRank) {
  CRATER_NEEDS_MPI();
  const auto dir = test::freshDirectory("sweep-mpi-bed-fails");
  writeTinySweep(dir, 0.004);
  writeFile(dir / "levels_sweep.yaml", R"(name: levels
scene: tiny.yaml
vary:
  - {key: bed.level, column: level, values: [0.05, 0.006]}
  - {key: projectile.velocity, column: speed, values: [5, 10], template: "[0, -{}]"}
plot: {kind: none}
)");
  const auto r = sweepIn(dir, "sweep levels_sweep.yaml --out out", kTwoRanks);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  for (const char* run : {"level=0.05_speed=5", "level=0.05_speed=10"}) {
    const auto summary = nlohmann::json::parse(readFile(dir / "out" / "runs" / run / "summary.json"));
    EXPECT_EQ(summary["status"], "failed") << run;
    EXPECT_NE(summary["message"].get<std::string>().find("its bed could not be prepared: bed.level = 0.05 m"),
              std::string::npos) << run << ": " << summary.dump();
  }
  const auto rows = csvRows(readFile(dir / "out" / "sweep.csv"));
  ASSERT_EQ(rows.size(), 5u) << r.output;
  EXPECT_EQ(rows[3][3], "done") << r.output;
  EXPECT_EQ(rows[4][3], "done") << r.output;
}

}  // namespace
}  // namespace crater
