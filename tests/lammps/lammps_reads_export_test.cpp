// LAMMPS opens what Crater exports: a lammps-data file read by Debian's LAMMPS (read_data,
// 2D, atom_style sphere) and written back by its write_dump with 17 digits reads into
// Crater as the same disks bit for bit, and LAMMPS's masses are Crater's disk masses.
// Skips with a message where `lmp` is absent, except under CI=true, where it must run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "io/packing_file.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

bool haveLammps() { return std::system("command -v lmp >/dev/null 2>&1") == 0; }

TEST(LammpsReadsExport, DataFileThroughLammpsComesBackBitForBit) {
  if (!haveLammps()) {
    const char* ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") FAIL() << "CI=true but Debian's lmp is not installed";
    GTEST_SKIP() << "lmp (Debian's lammps) is not installed; scripts/setup.sh installs it";
  }
  const auto dir = test::freshDirectory("lammps-reads-export");
  // 30 grains of awkward sizes and speeds on a grid, none touching.
  std::vector<PackedBody> bodies;
  double mass = 0.0;
  const double density = 2500.0, thickness = 1.5e-3;
  for (int k = 0; k < 30; ++k) {
    PackedBody b;
    b.id = k;
    b.radius = 1.0e-3 / 3.0 * (1.0 + k / 31.0);
    b.x = 0.002 + 0.003 * (k % 10) + 1e-4 / 7.0 * k;
    b.y = 0.002 + 0.003 * (k / 10) + std::numbers::pi * 1e-6;
    b.vx = -1.0 / 7.0 * k;
    b.vy = 1e-3 / 3.0 * (k + 1);
    b.omega = -std::numbers::e * 10.0 * k;
    bodies.push_back(b);
    mass += density * std::numbers::pi * b.radius * b.radius * thickness;
  }
  test::writeFile(dir / "bed.data",
                  formatPacking(bodies, PackingFormat::kLammpsData,
                                {.width = 0.04, .height = 0.02, .thickness = thickness, .density = density}));
  test::writeFile(dir / "in.read",
                  "units si\ndimension 2\natom_style sphere\nboundary f f p\nread_data bed.data\n"
                  "variable mtot equal mass(all)\nprint \"MASS $(v_mtot:%.17g)\"\n"
                  "write_dump all custom back.dump id type x y z radius vx vy omegaz "
                  "modify format float %.17g\n");
  const std::string command = "cd '" + dir.string() + "' && lmp -in in.read -log none > lmp.out 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << test::readFile(dir / "lmp.out");
  const std::vector<PackedBody> back =
      readPacking(dir / "back.dump", PackingFormat::kLammpsDump);
  ASSERT_EQ(back.size(), bodies.size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_TRUE(back[k].sameBody(bodies[k])) << "disk " << k << ": x " << back[k].x << " vs "
                                             << bodies[k].x;
  }
  // Sum of rho pi r^2 t over the disks, to rounding.
  const std::string log = test::readFile(dir / "lmp.out");
  const auto at = log.find("MASS ");
  ASSERT_NE(at, std::string::npos) << log;
  EXPECT_NEAR(std::stod(log.substr(at + 5)), mass, 1e-14 * mass) << log;
}

}  // namespace
}  // namespace crater
