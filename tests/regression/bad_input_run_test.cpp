// Bad input through the program: `crater check` and `crater run` exit 2 with the message,
// and a run refused for bad input leaves an existing run folder exactly as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "support/test_support.hpp"

namespace crater {
namespace {

using test::readFile;
using test::runCrater;
using test::writeFile;

const std::string kSource = CRATER_SOURCE_DIR;

/// Every file under `dir` (relative path -> bytes), so any change shows.
std::map<std::string, std::string> contentsOf(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = std::filesystem::relative(entry.path(), dir).string();
    files[name] = entry.is_regular_file() ? readFile(entry.path()) : std::string("<folder>");
  }
  return files;
}

struct BadRun {
  const char* label;
  std::string scene;  ///< scene text; empty: scenes/two_disks.yaml
  std::string sets;   ///< extra --set options
  std::string expected;
  std::string packing = {};  ///< text of bed.csv beside the scene (bed.file rows); empty: none
};

/// A scene whose bed is the CSV packing beside it: a 10 x 20 mm box, 1 mm disks.
const std::string kGivenBed =
    "name: x\ndomain: {width: 0.01, height: 0.02}\nbed: {file: bed.csv}\n"
    "projectile: {diameter: 2e-3, velocity: [0, -1]}\ntime: {end: 1e-4}\n";

// Cases caught by the reader, by the cross-field checks, and at run time before a step
// (the time-step limit); each must leave the old run folder untouched.
const BadRun kBadRuns[] = {
    {"syntax error", "name: x\nbodies: [\n", "", "YAML syntax error"},
    {"stray comma (fuzz find)", ",Up\n", "", "unexpected ','"},
    {"out of range by --set", "", "--set contact.restitution=1.5", "contact.restitution"},
    {"bodies overlap", "", "--set bodies.1.x=-0.5e-3", "bodies[1]: overlaps bodies[0]"},
    {"binary garbage", std::string("\x89PNG\r\n\x1a\n\0\0", 10), "", "not a YAML text file"},
    {"absurd grain count",
     "name: x\ndomain: {width: 0.1, height: 0.1}\nbed: {count: 1e12}\n", "",
     "bed.count: must be an integer in [1, 100000000], got 1e12"},
    {"bed larger than the box",
     "name: x\ndomain: {width: 0.08, height: 0.02}\nbed: {size: {kind: mono, diameter: 1.5e-3}, "
     "count: 2000}\n", "", "can hold even at the densest packing"},
    {"dropped projectile above the box",
     "name: x\ndomain: {width: 0.08, height: 0.2}\nprojectile: {diameter: 8e-3, gap: 0.5}\n", "",
     "above domain.height = 0.2 m"},
    {"time step above the limit", "", "--set time.dt=1e-5", "above the stability limit"},
    // Beds that cannot be deposited, refused before any grain is placed.
    {"polydispersity w >= 1 (non-positive smallest diameter)",
     "name: x\ndomain: {width: 0.08, height: 0.1}\nbed: {size: {kind: uniform, min: -3.0e-4, "
     "max: 3.3e-3}, count: 100}\n", "", "bed.size.min: must be > 0, got -3.0e-4"},
    {"size mix whose fractions do not sum to 1",
     "name: x\ndomain: {width: 0.08, height: 0.1}\nbed: {size: {kind: discrete, diameters: "
     "[1.0e-3, 1.4e-3], fractions: [0.5, 0.4]}, count: 100}\n", "", "must sum to 1 (within 1e-6), got a sum of 0.9"},
    {"grain wider than the box",
     "name: x\ndomain: {width: 0.08, height: 0.1}\nbed: {size: {kind: discrete, diameters: "
     "[1.0e-3, 0.09], fractions: [0.5, 0.5]}, count: 2}\n", "",
     "bed.size: its largest grain (0.09 m across) does not fit in the domain (0.08 x 0.1 m)"},
    // 330 grains of 1.5 mm cover 5.832e-4 m^2: at least 5.832e-4 / (0.9069 * 0.02) = 0.03215 m
    // deep, so a 20 mm projectile 0.5 mm above it reaches 0.05265 m, above the 0.05 m box.
    {"bed too deep for the dropped projectile",
     "name: x\ndomain: {width: 0.02, height: 0.05}\nbed: {size: {kind: mono, diameter: 1.5e-3}, "
     "count: 330}\nprojectile: {diameter: 0.02}\n", "",
     "lies at least 0.03215 m up (330 grains at the densest packing, 0.907), so its top is at "
     "least at 0.05265 m, above domain.height = 0.05 m"},
    // bed.file: the default overlap_tolerance 1e-3 of r = 1 mm allows 1e-6 m; these overlap
    // by 1e-5 m.
    {"given bed: overlap", kGivenBed, "",
     "bed.csv:3: disk 1 overlaps disk 0 (line 2) by 1e-05 m, more than bed.overlap_tolerance",
     "id,x,y,radius\n0,0.001,0.001,0.001\n1,0.00299,0.001,0.001\n"},
    {"given bed: outside the box", kGivenBed, "",
     "bed.csv:3: the disk at (0.0095, 0.001) m with r = 0.001 m reaches outside the box [0, 0.01]",
     "x,y,radius\n0.001,0.001,0.001\n0.0095,0.001,0.001\n"},
    {"given bed: NaN", kGivenBed, "", "bed.csv:2: x is NaN", "x,y,radius\nnan,0.001,0.001\n"},
    {"given bed: missing column", kGivenBed, "", "bed.csv:1: missing column 'radius'",
     "id,x,y\n0,0.001,0.001\n"},
    {"given bed: duplicate id", kGivenBed, "", "bed.csv:3: duplicate id 5 (first on line 2)",
     "id,x,y,radius\n5,0.001,0.001,0.001\n5,0.003,0.001,0.001\n"},
    {"given bed: overlap within the tolerance, then a disk outside", kGivenBed,
     "--set bed.overlap_tolerance=0.02", "bed.csv:4: the disk at (0.001, 0.0195)",
     "id,x,y,radius\n0,0.001,0.001,0.001\n1,0.00299,0.001,0.001\n2,0.001,0.0195,0.001\n"},
};

TEST(BadInputRun, CheckAndRunExitTwoAndLeaveTheRunFolderAlone) {
  const auto dir = test::freshDirectory("bad-input-run");
  const std::string out = (dir / "run").string();
  ASSERT_EQ(runCrater("run " + kSource + "/scenes/two_disks.yaml --quiet --out " + out).exit_code,
            0);
  const auto before = contentsOf(out);
  ASSERT_TRUE(before.contains("summary.json"));
  for (const BadRun& c : kBadRuns) {
    std::string scene = kSource + "/scenes/two_disks.yaml";
    if (!c.scene.empty()) {
      scene = (dir / "bad.yaml").string();
      writeFile(scene, c.scene);
    }
    if (!c.packing.empty()) writeFile(dir / "bed.csv", c.packing);
    const auto check = runCrater("check " + scene + " " + c.sets);
    // The time-step limit is a run-time check that `crater check` reports as well.
    EXPECT_EQ(check.exit_code, 2) << c.label << "\n" << check.output;
    EXPECT_NE(check.output.find(c.expected), std::string::npos) << c.label << "\n" << check.output;
    const auto run = runCrater("run " + scene + " --quiet --out " + out + " " + c.sets);
    EXPECT_EQ(run.exit_code, 2) << c.label << "\n" << run.output;
    EXPECT_NE(run.output.find(c.expected), std::string::npos) << c.label << "\n" << run.output;
    EXPECT_EQ(contentsOf(out), before) << c.label << ": the old run folder changed";
  }
}

// A convergence sweep naming an unknown key fails with the sweep file's line and column,
// the key and the allowed keys, before any run starts (no run folder is made).
TEST(BadInputRun, ASweepWithAnUnknownKeyStopsBeforeAnyRun) {
  const auto dir = test::freshDirectory("bad-input-sweep");
  writeFile(dir / "conv.yaml", "name: conv\nscene: " + kSource + "/scenes/reproduction/penetration.yaml\n"
            "vary:\n  - {key: bed.seed, column: seed, values: [1, 2, 3]}\n"
            "  - {key: domain.widht, column: width, values: [0.144, 0.216]}\n");
  const auto r = runCrater("sweep conv.yaml --out out --quiet", dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("conv.yaml:5:5: vary[1]: run seed=1_width=0.144: --set domain.widht: "
                          "unknown key 'domain.widht'"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("allowed in domain: width, height"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "runs")) << "a run started";
}

}  // namespace
}  // namespace crater
