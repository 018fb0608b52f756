// The crater program end to end: run folders, exit codes, messages.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace crater {
namespace {

using test::readFile;
using test::runCrater;
using test::writeFile;

const std::string kSource = CRATER_SOURCE_DIR;

nlohmann::json summaryOf(const std::filesystem::path& run) {
  return nlohmann::json::parse(readFile(run / "summary.json"));
}

TEST(Program, VersionAndHelp) {
  EXPECT_EQ(runCrater("--version").exit_code, 0);
  const auto help = runCrater("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("crater run SCENE.yaml"), std::string::npos);
  EXPECT_EQ(runCrater("frobnicate").exit_code, 2);
}

TEST(Program, CheckPrintsDerivedQuantities) {
  const auto r = runCrater("check " + kSource + "/scenes/two_disks.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("contact time t_c"), std::string::npos);
  EXPECT_NE(r.output.find("stability limit"), std::string::npos);
}

TEST(Program, CheckPrintsTheBedStructureOnceTheBedIsPrepared) {
  const auto dir = test::freshDirectory("check-structure");
  writeFile(dir / "tiny.yaml", R"(name: tiny
domain: {width: 0.03, height: 0.06}
bed: {size: {kind: mono, diameter: 1.5e-3}, count: 150, seed: 1}
projectile: {diameter: 6.0e-3, velocity: [0, -5]}
)");
  ::setenv("CRATER_CACHE_DIR", (dir / "cache").c_str(), 1);
  const auto before = runCrater("check tiny.yaml", dir);
  const auto prepared = runCrater("check tiny.yaml --bed", dir);
  const auto cached = runCrater("check tiny.yaml", dir);
  ::unsetenv("CRATER_CACHE_DIR");
  ASSERT_EQ(before.exit_code, 0) << before.output;
  EXPECT_NE(before.output.find("bed is not prepared yet"), std::string::npos) << before.output;
  ASSERT_EQ(prepared.exit_code, 0) << prepared.output;
  EXPECT_NE(prepared.output.find("prepared bed"), std::string::npos) << prepared.output;
  ASSERT_EQ(cached.exit_code, 0) << cached.output;
  EXPECT_NE(cached.output.find("cached bed"), std::string::npos) << cached.output;
  EXPECT_NE(cached.output.find("crystalline fraction"), std::string::npos) << cached.output;
  // The same bed, so the same figures.
  EXPECT_EQ(cached.output.substr(cached.output.find("packing fraction")),
            prepared.output.substr(prepared.output.find("packing fraction")));
}

// Every shipped scene is valid (the README and the benchmarks rely on them).
TEST(Program, EveryShippedSceneChecks) {
  int checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kSource + "/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    if (entry.path().stem().string().ends_with("_sweep")) continue;  // sweep files: sweep_test.cpp
    const auto r = runCrater("check " + entry.path().string());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(Program, TwoDiskRunWritesTheRunFolder) {
  const auto dir = test::freshDirectory("two-disks");
  const auto r = runCrater("run " + kSource + "/scenes/two_disks.yaml --quiet --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"scene.yaml", "summary.json", "energy.csv", "final_state.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "energy.csv.part"));
  EXPECT_FALSE(std::filesystem::is_empty(dir / "states"));
  const auto s = summaryOf(dir);
  EXPECT_EQ(s["status"], "done");
  EXPECT_EQ(s["n_particles"], 2);
  EXPECT_LT(s["energy_balance_residual"].get<double>(), 1e-2);
  // The resolved scene runs again to the same final state.
  const auto dir2 = test::freshDirectory("two-disks-again");
  ASSERT_EQ(runCrater("run " + (dir / "scene.yaml").string() + " --quiet --out " + dir2.string()).exit_code, 0);
  EXPECT_EQ(summaryOf(dir2)["state_hash"], s["state_hash"]);
  EXPECT_EQ(readFile(dir2 / "final_state.csv"), readFile(dir / "final_state.csv"));
}

TEST(Program, BadInputExitsTwoNamingTheKey) {
  const auto dir = test::freshDirectory("bad-input");
  writeFile(dir / "typo.yaml", "name: t\ncontct: {kn: 1e6}\n");
  auto r = runCrater("run typo.yaml", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("typo.yaml:2:1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'contact'"), std::string::npos) << r.output;
  r = runCrater("run " + kSource + "/scenes/two_disks.yaml --set contact.restitution=1.5", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("contact.restitution"), std::string::npos) << r.output;
  r = runCrater("run " + kSource + "/scenes/two_disks.yaml --set projectle.x=1", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("did you mean 'projectile'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "runs")) << "bad input must write nothing";
}

TEST(Program, TimeStepAboveTheLimitIsRefusedWithTheLimit) {
  const auto dir = test::freshDirectory("dt-limit");
  const auto r = runCrater("run " + kSource + "/scenes/two_disks.yaml --set time.dt=1e-5 --out out", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("above the stability limit"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("use dt <="), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // An automatic step is held to the same limit: a dt_fraction past it is refused too.
  const auto a = runCrater("run " + kSource + "/scenes/two_disks.yaml --set time.dt_fraction=0.3 --out out", dir);
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_NE(a.output.find("above the stability limit"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("use dt_fraction <="), std::string::npos) << a.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// Soft contacts hit hard: the overlap passes half a radius and the run stops with exit 3,
// naming the pair, with every output written so far complete.
TEST(Program, ExcessiveOverlapStopsWithExitThree) {
  const auto dir = test::freshDirectory("blow-up");
  const auto r = runCrater("run " + kSource + "/scenes/two_disks.yaml --quiet --out out "
                           "--set contact.kn=1e3 --set bodies.0.vx=20 --set bodies.1.vx=-20",
                           dir);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("overlap between body 0 and body 1"), std::string::npos) << r.output;
  const auto s = summaryOf(dir / "out");
  EXPECT_EQ(s["status"], "failed");
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "energy.csv"));
  EXPECT_EQ(readFile(dir / "out" / "energy.csv").find("nan"), std::string::npos);
}

// A small bed, prepared and cached, and a projectile shot into it: the summary's
// projectile block is filled in, and a second run reuses the cached bed.
TEST(Program, SmallImpactFillsTheProjectileBlockAndReusesTheBed) {
  const auto dir = test::freshDirectory("small-impact");
  writeFile(dir / "impact.yaml", R"(name: small-impact
domain: {width: 0.04, height: 0.1}
bed: {count: 400, size: {kind: uniform, min: 1.2e-3, max: 1.8e-3}, seed: 4}
projectile: {diameter: 6.0e-3, velocity: [0, -5]}
time: {end: 0.02}
output: {interval: 5.0e-4}
)");
  const std::string env = "CRATER_CACHE_DIR=" + (dir / "cache").string() + " ";
  const std::string cmd = "run impact.yaml --quiet --out ";
  ASSERT_EQ(std::system(("cd " + dir.string() + " && " + env + CRATER_BINARY + " " + cmd + "a").c_str()), 0);
  const auto a = summaryOf(dir / "a");
  EXPECT_EQ(a["status"], "done");
  EXPECT_FALSE(a["bed"]["from_cache"].get<bool>());
  const auto& p = a["projectile"];
  EXPECT_TRUE(p["impacted"].get<bool>());
  EXPECT_GT(p["max_depth"].get<double>(), 1e-3);
  EXPECT_LE(p["final_depth"].get<double>(), p["max_depth"].get<double>() + 1e-9);
  EXPECT_NEAR(p["impact_x"].get<double>(), 0.02, 1e-3);
  EXPECT_GT(p["surface_y"].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "a" / "trajectory.csv"));
  ASSERT_EQ(std::system(("cd " + dir.string() + " && " + env + CRATER_BINARY + " " + cmd + "b").c_str()), 0);
  const auto b = summaryOf(dir / "b");
  EXPECT_TRUE(b["bed"]["from_cache"].get<bool>());
  EXPECT_EQ(b["state_hash"], a["state_hash"]) << "a cached bed must give the same run";
  // A body placed inside the prepared bed is bad input (exit 2), caught before any step.
  const std::string inside = "cd " + dir.string() + " && " + env + CRATER_BINARY + " " + cmd +
                             "inside '--set=bodies=[{x: 0.02, y: 0.004, radius: 1.0e-3}]' 2>&1";
  FILE* pipe = popen(inside.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string said;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) said += buffer;
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 2) << said;
  EXPECT_NE(said.find("overlaps a grain of the prepared bed"), std::string::npos) << said;
  EXPECT_FALSE(std::filesystem::exists(dir / "inside"));
  // A damaged cache file is refused with exit 2, naming it, and the run writes nothing.
  const std::filesystem::path cached = b["bed"]["cache_file"].get<std::string>();
  const std::string bytes = readFile(cached);
  writeFile(cached, bytes.substr(0, bytes.size() - 100));
  const std::string c = "cd " + dir.string() + " && " + env + CRATER_BINARY + " " + cmd + "c 2>&1 | grep -q 'bed file is truncated'";
  EXPECT_EQ(std::system(c.c_str()), 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

// The same disks with a step far too long for their speed: they would pass through each
// other between two force evaluations; the run stops instead of tunnelling.
TEST(Program, TunnellingIsStoppedWithExitThree) {
  const auto dir = test::freshDirectory("tunnel");
  const auto r = runCrater("run " + kSource + "/scenes/two_disks.yaml --quiet --out out "
                           "--set contact.kn=10 --set bodies.0.vx=50 --set bodies.1.vx=-50",
                           dir);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("tunnelling"), std::string::npos) << r.output;
  EXPECT_EQ(summaryOf(dir / "out")["status"], "failed");
}

// SIGTERM while the bed settles ends the run at once with exit 130, writing nothing. The
// signal is sent once the process has installed its SIGTERM handler (bit 15 of SigCgt in
// /proc/PID/status, mask 0x4000), which it does just before the bed is prepared; a fixed
// sleep instead kills a process still loading on a busy machine, by default action.
TEST(Program, SigtermDuringBedPreparationExits130) {
  const auto dir = test::freshDirectory("sigterm-bed");
  writeFile(dir / "bed.yaml", "name: b\ndomain: {width: 0.1, height: 0.3}\nbed: {count: 5000, cache: false}\n");
  const std::string wait_for_handler =
      "n=0; until [ $(( 0x$(awk '/^SigCgt/ {print $2}' /proc/$p/status) & 0x4000 )) -ne 0 ] ||"
      " [ $n -ge 400 ]; do sleep 0.05; n=$((n + 1)); done; sleep 0.3; ";
  const std::string script = "cd " + dir.string() + " && (" + CRATER_BINARY + " run bed.yaml --quiet --out out & p=$!; " +
                             wait_for_handler + "kill -TERM $p; wait $p; echo exit=$?)";
  const auto r = runCrater("--version");  // the binary exists
  ASSERT_EQ(r.exit_code, 0);
  FILE* pipe = popen(script.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[256] = {};
  std::string out;
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  EXPECT_NE(out.find("exit=130"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace crater
