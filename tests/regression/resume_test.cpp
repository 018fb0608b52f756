// Checkpoints and --resume through the program: a run stopped by SIGINT or killed with
// SIGKILL and resumed ends in the very state of a run never stopped (same state hash, same
// tables and stored states, byte for byte); damaged checkpoints are refused with exit 2;
// a full disk ends the run with a message and a checkpoint that still resumes exactly.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/test_support.hpp"

namespace crater {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runCrater;
using test::writeFile;

// A bed of 150 grains and a spinning projectile: about a second of stepping, with
// contacts, friction history, neighbour rebuilds and a stop-free end time.
constexpr const char* kScene = R"(name: resume
domain: {width: 0.03, height: 0.1}
bed: {count: 150, seed: 11}
projectile: {diameter: 6.0e-3, density: 7800, velocity: [0, -8], omega: 300}
time: {end: 0.016}
output:
  interval: 1.0e-4
  checkpoint: {interval: 4.0e-3}
)";

nlohmann::json summaryOf(const fs::path& run) {
  return nlohmann::json::parse(readFile(run / "summary.json"));
}

// The same bytes in every table, stored state and final state.
void expectSameOutputs(const fs::path& a, const fs::path& b) {
  for (const char* name : {"trajectory.csv", "energy.csv", "final_state.csv"}) {
    EXPECT_EQ(readFile(a / name), readFile(b / name)) << name << " differs";
  }
  std::size_t states = 0;
  for (const auto& entry : fs::directory_iterator(a / "states")) {
    const fs::path other = b / "states" / entry.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(readFile(entry.path()), readFile(other)) << entry.path().filename();
    ++states;
  }
  EXPECT_GT(states, 100u);
  EXPECT_EQ(summaryOf(a)["state_hash"], summaryOf(b)["state_hash"]);
  // The tracker's figures too: depths at fixed times, rest criterion, stop time.
  EXPECT_EQ(summaryOf(a)["projectile"], summaryOf(b)["projectile"]);
}

// Waits until the run has flushed rows past the first half of its table (the tables are
// flushed every 50 rows), so a signal lands in the middle of the stepping.
void waitUntilHalfway(const fs::path& run) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    const auto size = fs::file_size(run / "energy.csv.part", ec);
    if (!ec && size > 80 * 120) return;  // > 80 rows of ~120 bytes
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  FAIL() << "the run never got halfway";
}

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::freshDirectory("resume");
    writeFile(dir_ / "scene.yaml", kScene);
    // The uninterrupted reference (it also prepares and caches the bed).
    const auto r = runCrater("run scene.yaml --quiet --out whole", dir_);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  fs::path dir_;
};

TEST_F(Resume, SigintWritesACheckpointAndResumeIsBitIdentical) {
  const int pid = test::startCrater("run scene.yaml --quiet --out cut", dir_, dir_ / "cut.log");
  waitUntilHalfway(dir_ / "cut");
  ::kill(pid, SIGINT);
  ASSERT_EQ(test::waitCrater(pid), 130) << readFile(dir_ / "cut.log");
  const auto stopped = summaryOf(dir_ / "cut");
  EXPECT_EQ(stopped["status"], "interrupted");
  const double t_stop = stopped["sim_time"].get<double>();
  EXPECT_GT(t_stop, 0.004);
  EXPECT_LT(t_stop, 0.016);
  EXPECT_TRUE(fs::exists(dir_ / "cut" / "checkpoint.bin"));
  // The interrupted run's tables are complete files, ending at the interruption.
  EXPECT_FALSE(fs::exists(dir_ / "cut" / "energy.csv.part"));
  EXPECT_TRUE(fs::exists(dir_ / "cut" / "trajectory.csv"));

  const auto r = runCrater("run --resume cut --quiet", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto resumed = summaryOf(dir_ / "cut");
  EXPECT_EQ(resumed["status"], "done");
  EXPECT_EQ(resumed["resumes"], 1);
  EXPECT_EQ(resumed["steps"], summaryOf(dir_ / "whole")["steps"]);
  expectSameOutputs(dir_ / "whole", dir_ / "cut");
  EXPECT_FALSE(fs::exists(dir_ / "cut" / "checkpoint.bin")) << "a finished run keeps no checkpoint";
  // Once done, --resume has nothing to do.
  const auto again = runCrater("run --resume cut", dir_);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("already done"), std::string::npos) << again.output;
}

TEST_F(Resume, KillNineThenResumeFromTheLastCheckpointIsBitIdentical) {
  const int pid = test::startCrater("run scene.yaml --quiet --out killed", dir_, dir_ / "k.log");
  waitUntilHalfway(dir_ / "killed");
  ::kill(pid, SIGKILL);
  ASSERT_EQ(test::waitCrater(pid), 128 + SIGKILL);
  EXPECT_FALSE(fs::exists(dir_ / "killed" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "killed" / "energy.csv")) << "a table is complete or absent";
  // Rows past the checkpoint are in the .part file; the resume drops and redoes them.
  const auto r = runCrater("run --resume killed --quiet", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summaryOf(dir_ / "killed")["resumes"], 1);
  expectSameOutputs(dir_ / "whole", dir_ / "killed");
}

TEST_F(Resume, ResumeKeepsItsOwnSceneAndFolder) {
  const int pid = test::startCrater("run scene.yaml --quiet --out cut", dir_, dir_ / "cut.log");
  waitUntilHalfway(dir_ / "cut");
  ::kill(pid, SIGTERM);
  ASSERT_EQ(test::waitCrater(pid), 130);
  auto r = runCrater("run --resume cut --set bed.seed=2", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--set and --out are not allowed"), std::string::npos) << r.output;
  // The scene file with another value is another scene: refused, naming the checkpoint.
  r = runCrater("run scene.yaml --out cut --resume --set time.end=0.02", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("written for another scene"), std::string::npos) << r.output;
  // The same scene file and folder is the same run.
  r = runCrater("run scene.yaml --out cut --resume --quiet", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expectSameOutputs(dir_ / "whole", dir_ / "cut");
  r = runCrater("run --resume nowhere", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

// Each damage is named, exit 2, and the run folder is left as it was.
TEST_F(Resume, DamagedCheckpointsAreRefusedAndNothingIsLost) {
  const int pid = test::startCrater("run scene.yaml --quiet --out cut", dir_, dir_ / "cut.log");
  waitUntilHalfway(dir_ / "cut");
  ::kill(pid, SIGINT);
  ASSERT_EQ(test::waitCrater(pid), 130);
  const fs::path file = dir_ / "cut" / "checkpoint.bin";
  const std::string good = readFile(file);
  const std::string trajectory = readFile(dir_ / "cut" / "trajectory.csv");
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x40);
  std::string other_version = good;
  other_version[8] = 9;  // the version follows the 8-byte magic
  const struct {
    std::string bytes;
    const char* expected;
  } cases[] = {
      {good.substr(0, good.size() / 3), "checkpoint is truncated"},
      {flipped, "checkpoint is corrupt (checksum)"},
      {other_version, "checkpoint version 9"},
      {"CRSTATE1 and then some bytes of another kind of file", "not a Crater checkpoint"},
      {"", "not a Crater checkpoint"},
  };
  for (const auto& c : cases) {
    writeFile(file, c.bytes);
    const auto r = runCrater("run --resume cut", dir_);
    EXPECT_EQ(r.exit_code, 2) << c.expected;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("checkpoint.bin"), std::string::npos) << r.output;
    EXPECT_EQ(readFile(dir_ / "cut" / "trajectory.csv"), trajectory) << "outputs must stay as they were";
    EXPECT_EQ(summaryOf(dir_ / "cut")["status"], "interrupted");
  }
  writeFile(file, good);
  const auto r = runCrater("run --resume cut --quiet", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expectSameOutputs(dir_ / "whole", dir_ / "cut");
}

// A disk that fills up mid-run (a 400 kB tmpfs; needs root, as on the CI machine): the run
// ends with exit 2 and a message naming the file and the checkpoint kept; that checkpoint,
// copied to a disk with room, resumes to the state of a run never stopped.
TEST_F(Resume, FullDiskEndsTheRunAndTheLastCheckpointResumes) {
  const fs::path mount_point = dir_ / "small-disk";
  fs::create_directories(mount_point);
  if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=400k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here (not root?): " << std::strerror(errno);
  }
  const auto r = runCrater("run scene.yaml --quiet --out " + (mount_point / "run").string(), dir_);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("last good checkpoint"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("crater run --resume"), std::string::npos) << r.output;
  // Nothing half-written under a final name: every state file present reads back whole.
  for (const auto& entry : fs::directory_iterator(mount_point / "run" / "states")) {
    EXPECT_EQ(entry.path().extension(), ".bin") << entry.path();
    EXPECT_EQ(readFile(entry.path()), readFile(dir_ / "whole" / "states" / entry.path().filename()));
  }
  fs::copy(mount_point / "run", dir_ / "rescued", fs::copy_options::recursive);
  ::umount2(mount_point.c_str(), MNT_DETACH);
  const auto resumed = runCrater("run --resume rescued --quiet", dir_);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expectSameOutputs(dir_ / "whole", dir_ / "rescued");
}

// A blow-up stops the run with exit 3 and keeps the last good checkpoint, which decodes
// (resuming it meets the same blow-up at the same step, as determinism demands).
TEST(ResumeFailure, BlowUpKeepsTheLastGoodCheckpoint) {
  const auto dir = test::freshDirectory("resume-blow-up");
  const std::string source = CRATER_SOURCE_DIR;
  const std::string args = "run " + source + "/scenes/two_disks.yaml --quiet --out out "
                           "--set contact.kn=1e3 --set bodies.0.vx=20 --set bodies.1.vx=-20";
  const auto r = runCrater(args, dir);
  ASSERT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("last good checkpoint"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(dir / "out" / "checkpoint.bin"));
  const auto first = summaryOf(dir / "out");
  const auto again = runCrater("run --resume out --quiet", dir);
  EXPECT_EQ(again.exit_code, 3) << again.output;
  EXPECT_EQ(summaryOf(dir / "out")["steps"], first["steps"]);
  EXPECT_EQ(summaryOf(dir / "out")["state_hash"], first["state_hash"]);
}

}  // namespace
}  // namespace crater
