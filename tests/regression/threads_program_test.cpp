// `crater run --threads N`: the run folder's tables are the same bytes for any N, and a
// bad thread count is refused with exit 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

#include "support/test_support.hpp"

namespace crater {
namespace {

using test::readFile;
using test::runCrater;
using test::writeFile;

// 2,400 disks laid by hand in a walled box and an 8 mm steel disk hitting them at 20 m/s:
// enough pairs and bodies for every threaded loop to split its work.
std::string bodiesScene() {
  std::ostringstream s;
  s << "name: threads\n"
       "domain: {width: 0.052, height: 0.1}\n"
       "walls: {left: true, right: true, bottom: true, top: false}\n"
       "contact: {kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}\n"
       "projectile: {diameter: 8.0e-3, density: 7800, velocity: [0, -20], omega: 200, y: 0.0527}\n"
       "time: {end: 3.0e-4}\n"
       "output: {interval: 2.5e-5}\n"
       "bodies:\n";
  std::uint64_t state = 99;
  auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  char line[160];
  for (int row = 0; row < 48; ++row) {
    for (int col = 0; col < 50; ++col) {
      std::snprintf(line, sizeof line, "  - {x: %.6e, y: %.6e, radius: %.6e, vx: %.4f, vy: %.4f}\n",
                    1e-3 + col * 1e-3, 0.6e-3 + row * 1e-3, 0.43e-3 + 0.069e-3 * uniform(),
                    uniform() - 0.5, uniform() - 0.5);
      s << line;
    }
  }
  return s.str();
}

TEST(ThreadsProgram, RunFolderIsTheSameBytesOnOneAndTwoThreads) {
  CRATER_NEEDS_OPENMP();
  const auto dir = test::freshDirectory("threads-run");
  writeFile(dir / "scene.yaml", bodiesScene());
  const auto one = runCrater("run scene.yaml --quiet --out one --threads 1", dir);
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = runCrater("run scene.yaml --quiet --out two --threads 2", dir);
  ASSERT_EQ(two.exit_code, 0) << two.output;
  for (const char* name : {"trajectory.csv", "energy.csv", "final_state.csv"}) {
    const std::string a = readFile(dir / "one" / name);
    EXPECT_GT(a.size(), 1000u) << name;
    EXPECT_EQ(readFile(dir / "two" / name), a) << name << " differs";
  }
  EXPECT_NE(readFile(dir / "one" / "summary.json").find("\"impacted\": true"), std::string::npos);
  // Two threads ran the second run's pair loop: the bytes compared are one thread's and two's.
  EXPECT_NE(readFile(dir / "one" / "summary.json").find("\"pair_threads\": 1,"), std::string::npos);
  EXPECT_NE(readFile(dir / "two" / "summary.json").find("\"pair_threads\": 2,"), std::string::npos);
}

TEST(ThreadsProgram, BadThreadCountsAreRefused) {
  const std::string scene = std::string(CRATER_SOURCE_DIR) + "/scenes/two_disks.yaml";
  const auto dir = test::freshDirectory("threads-bad");
  for (const char* bad : {"0", "-2", "two", "1.5", ""}) {
    const auto r = runCrater("run " + scene + " --quiet --out out --threads '" + bad + "'", dir);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace crater
