// crater study: both subcommands end to end on tiny grids, so the tables and the summary
// they promise exist and say what the docs say they say.
#include <gtest/gtest.h>

#include <sstream>

#include "support/test_support.hpp"

namespace crater {
namespace {

const std::string kSource = CRATER_SOURCE_DIR;

int countLinesWith(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.find(what) != std::string::npos;
  return n;
}

TEST(StudyCommand, ConvergenceWritesTablesAndOrders) {
  const auto dir = test::freshDirectory("study-convergence");
  const auto r = test::runCrater("study convergence " + kSource +
                                     "/scenes/two_disks.yaml --ladder 0.04,0.02,0.01 --phases 2 "
                                     "--out out --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string table = test::readFile(dir / "out/collisions.csv");
  // 2 integrators x onset on/off x 3 steps, and a header.
  EXPECT_EQ(countLinesWith(table, "_"), 1 + 12) << table;
  const std::string orders = test::readFile(dir / "out/collision_orders.csv");
  EXPECT_EQ(countLinesWith(orders, "velocity_verlet,on,restitution,"), 1) << orders;
  EXPECT_NE(r.output.find("order"), std::string::npos) << r.output;
  EXPECT_TRUE(r.output.find("plots written") != std::string::npos ||
              r.output.find("plots skipped") != std::string::npos) << r.output;
}

TEST(StudyCommand, StabilityMapsStableAndUnstableSteps) {
  const auto dir = test::freshDirectory("study-stability");
  const auto r = test::runCrater("study stability " + kSource +
                                     "/scenes/two_disks.yaml --kn 1e6 --speeds 1,300 "
                                     "--fractions 0.02,0.6 --max-steps 20000 --out out --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string table = test::readFile(dir / "out/stability.csv");
  EXPECT_EQ(countLinesWith(table, ",0.02,stable,"), 1) << table;   // 1 m/s at t_c/50
  EXPECT_EQ(countLinesWith(table, ",blow-up,"), 3) << table;       // 300 m/s, and dt = 0.6 t_c
  EXPECT_NE(r.output.find("core refusal limit"), std::string::npos) << r.output;
}

TEST(StudyCommand, BadOptionsAreRefused) {
  const auto dir = test::freshDirectory("study-bad");
  auto r = test::runCrater("study convergence " + kSource + "/scenes/two_disks.yaml --ladder 0.1,x", dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--ladder"), std::string::npos) << r.output;
  r = test::runCrater("study sideways " + kSource + "/scenes/two_disks.yaml", dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace crater
