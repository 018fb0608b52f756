// Packing files: every format reads back what it wrote bit for bit; hand-written LAMMPS
// files read to the values they hold; bad rows are refused naming the file and line.
#include "io/packing_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace crater {
namespace {

/// Disks whose numbers need all 17 digits: 0.1-like fractions, sub-normal-free tiny
/// velocities, negative spins, radii that are not short decimals.
std::vector<PackedBody> awkwardBodies(bool grains_only) {
  std::vector<PackedBody> bodies;
  for (int k = 0; k < 12; ++k) {
    PackedBody b;
    b.id = 3 * k + 7;
    b.kind = grains_only ? BodyKind::kGrain : static_cast<BodyKind>(k % 3);
    b.radius = 1.0e-3 / 3.0 * (1.0 + k / 7.0);
    b.x = 0.1 + k * (std::numbers::pi * 1e-3);
    b.y = std::nextafter(0.2, 1.0) + k / 3.0 * 1e-3;
    b.vx = -1.0 / 7.0 * k;
    b.vy = 1e-13 / 3.0 * (k + 1);
    b.omega = -std::numbers::e * 100.0 * k;
    bodies.push_back(b);
  }
  return bodies;
}

void expectSameBodies(const std::vector<PackedBody>& read, const std::vector<PackedBody>& written) {
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t k = 0; k < read.size(); ++k) {
    EXPECT_TRUE(read[k].sameBody(written[k])) << "body " << k << ": x " << read[k].x << " vs "
                                              << written[k].x << ", r " << read[k].radius << " vs "
                                              << written[k].radius;
  }
}

// Mutation: %.15g instead of %.17g in packing_write.cpp fails all three.
TEST(PackingFile, CsvRoundTripIsBitForBitWithKinds) {
  const auto bodies = awkwardBodies(false);
  const std::string text = formatPacking(bodies, PackingFormat::kCsv, {});
  expectSameBodies(parsePacking(text, PackingFormat::kCsv, "a.csv"), bodies);
}

TEST(PackingFile, LammpsDataRoundTripIsBitForBit) {
  const auto bodies = awkwardBodies(true);
  const std::string text = formatPacking(bodies, PackingFormat::kLammpsData, {.width = 0.2, .height = 0.3});
  expectSameBodies(parsePacking(text, PackingFormat::kLammpsData, "a.data"), bodies);
}

TEST(PackingFile, LammpsDumpRoundTripIsBitForBit) {
  const auto bodies = awkwardBodies(true);
  const std::string text = formatPacking(bodies, PackingFormat::kLammpsDump, {.width = 0.2, .height = 0.3});
  expectSameBodies(parsePacking(text, PackingFormat::kLammpsDump, "a.dump"), bodies);
}

// A sphere of density rho_s has m = rho_s 4/3 pi r^3; Crater's disk m = rho pi r^2 t. For
// r = 1 mm, rho = 2500, t = 1.5 mm: rho_s = 3 rho t / (4 r) = 2812.5 kg/m^3.
TEST(PackingFile, LammpsDataDensityGivesTheDiskMass) {
  PackedBody b;
  b.radius = 1.0e-3;
  const std::string text = formatPacking({b}, PackingFormat::kLammpsData,
                                         {.width = 0.01, .height = 0.01, .thickness = 1.5e-3, .density = 2500});
  // Crater's id 0 is LAMMPS's 1 (read_data refuses id 0).
  EXPECT_NE(text.find("\n1 1 0.002 2812.5 0 0 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n-0.001 0.001 zlo zhi\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Atoms # sphere"), std::string::npos);
}

TEST(PackingFile, ReadsAHandWrittenLammpsDataFile) {
  // As LAMMPS's write_data lays it out: comments, a Masses-free header, image flags.
  const std::string text =
      "LAMMPS data file via write_data, version 2 Aug 2023, timestep = 5000\n\n"
      "2 atoms\n1 atom types\n\n0 0.1 xlo xhi\n0 0.1 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
      "Atoms # sphere\n\n"
      "2 1 0.003 2000 0.05 0.0015 0 0 0 0\n"
      "1 1 0.002 2000 0.02 0.001 0 0 0 0  # a comment\n\n"
      "Velocities\n\n1 0.5 -0.25 0 0 0 12\n2 0 0 0 0 0 0\n";
  const auto bodies = parsePacking(text, PackingFormat::kLammpsData, "a.data");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[1].id, 0);  // LAMMPS's id 1: Crater's ids start at 0
  EXPECT_EQ(bodies[1].radius, 0.001);
  EXPECT_EQ(bodies[1].x, 0.02);
  EXPECT_EQ(bodies[1].vx, 0.5);
  EXPECT_EQ(bodies[1].vy, -0.25);
  EXPECT_EQ(bodies[1].omega, 12.0);
  EXPECT_EQ(bodies[1].line, 13);
  EXPECT_EQ(bodies[0].radius, 0.0015);
}

TEST(PackingFile, ReadsTheLastFrameOfADumpWithColumnsInAnyOrder) {
  const std::string frame0 =
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff pp\n0 1\n0 1\n-1 1\n"
      "ITEM: ATOMS id x y z diameter\n1 0.5 0.5 0 0.01\n";
  const std::string frame1 =
      "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff pp\n0 1\n0 1\n-1 1\n"
      "ITEM: ATOMS omegaz vy vx diameter z y x id type\n-3 2 1 0.004 0.25 0.3 0.2 9 1\n";
  const auto bodies = parsePacking(frame0 + frame1, PackingFormat::kLammpsDump, "a.dump");
  ASSERT_EQ(bodies.size(), 1u);
  EXPECT_EQ(bodies[0].id, 8);  // LAMMPS's id 9
  EXPECT_EQ(bodies[0].x, 0.2);
  EXPECT_EQ(bodies[0].y, 0.3);
  EXPECT_EQ(bodies[0].radius, 0.002);
  EXPECT_EQ(bodies[0].vx, 1.0);
  EXPECT_EQ(bodies[0].vy, 2.0);
  EXPECT_EQ(bodies[0].omega, -3.0);
  EXPECT_EQ(bodies[0].line, 20);
}

TEST(PackingFile, CsvNeedsOnlyXYAndRadius) {
  const auto bodies = parsePacking("radius,y,x\n0.001,0.002,0.003\n\n0.002,0.004,0.006\n",
                                   PackingFormat::kCsv, "a.csv");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[1].id, 1);
  EXPECT_EQ(bodies[1].kind, BodyKind::kGrain);
  EXPECT_EQ(bodies[1].x, 0.006);
  EXPECT_EQ(bodies[1].y, 0.004);
  EXPECT_EQ(bodies[1].radius, 0.002);
  EXPECT_EQ(bodies[1].line, 4);
}

struct BadPacking {
  const char* label;
  PackingFormat format;
  std::string text;
  std::vector<std::string> expected;  ///< substrings of the message
};

const std::string kDumpHead = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n"
                              "0 1\n0 1\n-1 1\n";

const std::vector<BadPacking> kBadPackings = {
    {"csv: missing column", PackingFormat::kCsv, "id,x,y\n0,1,2\n",
     {"p:1: missing column 'radius' (the header has id, x, y)"}},
    {"csv: NaN", PackingFormat::kCsv, "x,y,radius\n0.1,0.1,0.001\n0.2,nan,0.001\n", {"p:3: y is NaN"}},
    {"csv: not a number", PackingFormat::kCsv, "x,y,radius\n0.1,0.1x,0.001\n", {"p:2: y: '0.1x' is not a number"}},
    {"csv: duplicate id", PackingFormat::kCsv, "id,x,y,radius\n4,0.1,0.1,0.001\n4,0.2,0.1,0.001\n",
     {"p:3: duplicate id 4 (first on line 2)"}},
    {"csv: short row", PackingFormat::kCsv, "x,y,radius\n0.1,0.1\n", {"p:2: has 2 fields, the header (line 1) has 3"}},
    {"csv: bad kind", PackingFormat::kCsv, "x,y,radius,kind\n0.1,0.1,0.001,rock\n",
     {"p:2: kind must be grain, projectile or body, got 'rock'"}},
    {"csv: zero radius", PackingFormat::kCsv, "x,y,radius\n0.1,0.1,0\n", {"p:2: radius must be > 0"}},
    {"dump: z differs", PackingFormat::kLammpsDump,
     kDumpHead + "ITEM: ATOMS id x y z radius\n1 0.1 0.1 0 0.01\n2 0.3 0.1 0.02 0.01\n",
     {"p:11: z = 0.02", "on line 10", "Crater is 2D"}},
    {"dump: no radius", PackingFormat::kLammpsDump, kDumpHead + "ITEM: ATOMS id x y z\n",
     {"p:9: missing column 'radius' or 'diameter'"}},
    {"dump: cut short", PackingFormat::kLammpsDump, kDumpHead + "ITEM: ATOMS id x y radius\n1 0.1 0.1 0.01\n",
     {"ends after 1 of the 2 atoms"}},
    {"dump: motion out of the plane", PackingFormat::kLammpsDump,
     kDumpHead + "ITEM: ATOMS id x y radius vz\n1 0.1 0.1 0.01 0\n2 0.3 0.1 0.01 1\n",
     {"p:11: vz, wx and wy must be 0"}},
    {"data: other atom style", PackingFormat::kLammpsData, "t\n\n1 atoms\n\nAtoms # atomic\n\n1 1 0 0 0\n",
     {"p:5: Atoms # atomic: Crater reads atom_style sphere"}},
    {"data: count differs", PackingFormat::kLammpsData, "t\n\n2 atoms\n\nAtoms # sphere\n\n1 1 0.002 2500 0.1 0.1 0\n",
     {"p:5: the header gives 2 atoms, the Atoms section has 1"}},
    {"data: infinite", PackingFormat::kLammpsData, "t\n\n1 atoms\n\nAtoms\n\n1 1 0.002 2500 inf 0.1 0\n",
     {"p:7: x is infinite"}},
    {"data: velocity of no atom", PackingFormat::kLammpsData,
     "t\n\n1 atoms\n\nAtoms\n\n1 1 0.002 2500 0.1 0.1 0\n\nVelocities\n\n2 0 0 0 0 0 0\n",
     {"p:11: velocity of id 2, which no Atoms row has"}},
};

TEST(PackingFile, BadRowsNameTheFileAndLine) {
  for (const BadPacking& c : kBadPackings) {
    std::string message = "<no error>";
    try {
      parsePacking(c.text, c.format, "p");
    } catch (const InputError& e) {
      message = e.what();
    }
    for (const std::string& part : c.expected) {
      EXPECT_NE(message.find(part), std::string::npos)
          << c.label << ": message\n  " << message << "\nlacks\n  " << part;
    }
  }
}

}  // namespace
}  // namespace crater
