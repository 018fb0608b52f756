// crater check on a scene of many bodies: one line per group of like bodies (kind, size,
// density, motion, material) with its count, not one line per body, and past 12 groups one
// line a kind and material; a given bed's structure is its file's, not a cached deposited
// bed's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "support/test_support.hpp"

namespace crater {
namespace {

TEST(CheckSummary, LikeBodiesArePrintedAsOneLineWithTheirCount) {
  const auto dir = test::freshDirectory("check-summary");
  // 300 disks of r = 1 mm on a 3 mm grid, and 2 heavier ones above them.
  std::string scene = "name: many\ndomain: {width: 0.1, height: 0.05}\nbodies:\n";
  for (int k = 0; k < 300; ++k) {
    scene += "  - {x: " + std::to_string(0.002 + 0.003 * (k % 30)) +
             ", y: " + std::to_string(0.002 + 0.003 * (k / 30)) + ", radius: 1e-3}\n";
  }
  scene += "  - {x: 0.01, y: 0.045, radius: 1e-3, density: 7800}\n"
           "  - {x: 0.02, y: 0.045, radius: 1e-3, density: 7800}\n";
  test::writeFile(dir / "many.yaml", scene);
  const auto check = test::runCrater("check many.yaml", dir);
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("bodies: 302\n"), std::string::npos) << check.output;
  // m = 2500 kg/m^3 pi (1e-3 m)^2 1.5e-3 m = 1.178e-5 kg; 7800: 3.676e-5 kg.
  EXPECT_NE(check.output.find("  300 x body     r = 0.001 m, m = 1.178e-05 kg"), std::string::npos)
      << check.output;
  EXPECT_NE(check.output.find("  2 x body       r = 0.001 m, m = 3.676e-05 kg"), std::string::npos)
      << check.output;
  EXPECT_LT(std::count(check.output.begin(), check.output.end(), '\n'), 12) << check.output;
}

TEST(CheckSummary, ManySizesAreSummarisedByKindAndMaterial) {
  const auto dir = test::freshDirectory("check-materials");
  // 40 disks of 40 radii, every fourth steel, and the table of the two materials' pairs.
  std::string scene =
      "name: mixed\ndomain: {width: 0.2, height: 0.05}\n"
      "materials: [{name: glass, density: 2500}, {name: steel, density: 7800, restitution: 0.9, friction: 0.2}]\n"
      "contacts: [{pair: [steel, glass], restitution: 0.6}]\nbodies:\n";
  for (int k = 0; k < 40; ++k) {
    scene += "  - {x: " + std::to_string(0.003 + 0.004 * k) + ", y: 0.01, radius: " +
             std::to_string(1.0e-3 + 1.0e-5 * k) + ", material: " + (k % 4 == 0 ? "steel" : "glass") + "}\n";
  }
  test::writeFile(dir / "mixed.yaml", scene);
  const auto check = test::runCrater("check mixed.yaml", dir);
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("  10 x body [steel] in 10 sizes: r = 0.001 to 0.00136 m"), std::string::npos)
      << check.output;
  EXPECT_NE(check.output.find("  30 x body [glass] in 30 sizes: r = 0.00101 to 0.00139 m"), std::string::npos)
      << check.output;
  EXPECT_NE(check.output.find("glass - steel            0.6 (entry)      0.2 (mixed)"), std::string::npos)
      << check.output;
  EXPECT_NE(check.output.find("steel - steel            0.9 (own)        0.2 (own)"), std::string::npos)
      << check.output;
  EXPECT_LT(std::count(check.output.begin(), check.output.end(), '\n'), 14) << check.output;
}

TEST(CheckSummary, GivenBedStructureIsMeasuredOnItsFile) {
  const auto dir = test::freshDirectory("check-given-bed");
  // The cache holds nothing: the structure must come from the file, 20 x 30 touching disks
  // of r = 1 mm on a 2 mm square grid.
  ::setenv("CRATER_CACHE_DIR", (dir / "cache").c_str(), 1);
  std::string bed = "x,y,radius\n";
  for (int k = 0; k < 600; ++k) {
    bed += std::to_string(0.001 + 0.002 * (k % 30)) + ',' + std::to_string(0.001 + 0.002 * (k / 30)) + ",1e-3\n";
  }
  test::writeFile(dir / "bed.csv", bed);
  test::writeFile(dir / "given.yaml", "name: given\ndomain: {width: 0.06, height: 0.1}\nbed: {file: bed.csv}\n");
  const auto check = test::runCrater("check given.yaml", dir);
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("bed: 600 grains from"), std::string::npos) << check.output;
  const auto at = check.output.find("bed structure (given bed; bulk ");
  ASSERT_NE(at, std::string::npos) << check.output;
  EXPECT_LT(std::stoi(check.output.substr(at + 31)), 600) << "the bulk is part of the file's 600 grains";
}

}  // namespace
}  // namespace crater
