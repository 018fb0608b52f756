// The structure measures on packings whose answers are known by hand: a perfect triangular
// lattice (|psi_6| = 1, Z = 6, packing pi / (2 sqrt 3)), a square lattice (psi_6 = 0, Z = 4),
// rattlers placed by hand, and a random deposit, on which the radical-tessellation rule and a
// contacts-only rule part ways.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "analysis/bed_structure.hpp"
#include "analysis/bond_order.hpp"
#include "analysis/contact_network.hpp"
#include "analysis/free_surface.hpp"
#include "analysis/radical_tessellation.hpp"
#include "bed/ballistic_deposition.hpp"
#include "bed/random.hpp"

namespace crater {
namespace {

constexpr double kD = 1.5e-3;  // grain diameter [m]

// Touching disks of diameter kD on a triangular lattice, columns x rows, the lowest row
// on the floor y = kD / 2, every odd row shifted by kD / 2.
DiskSet triangularLattice(int columns, int rows) {
  DiskSet d;
  const double h = kD * std::sqrt(3.0) / 2.0;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) d.add(kD * (0.5 + i + 0.5 * (j % 2)), 0.5 * kD + h * j, 0.5 * kD);
  }
  return d;
}

DiskSet squareLattice(int columns, int rows) {
  DiskSet d;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) d.add(kD * (0.5 + i), kD * (0.5 + j), 0.5 * kD);
  }
  return d;
}

// A site over the whole lattice: no walls, the surface at its top.
BedSite latticeSite(const DiskSet& d, double width) {
  double top = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) top = std::max(top, d.y[k] + d.r[k]);
  return {.walls = {.width = width}, .surface_y = top, .impact_x = 0.5 * width,
          .roughness_half_width = 5 * kD};
}

TEST(BedStructure, TriangularLatticeIsCrystallineWithSixContacts) {
  const DiskSet d = triangularLattice(30, 30);
  const BedStructure s = measureBedStructure(d, latticeSite(d, 30.5 * kD));
  ASSERT_GT(s.bulk_grains, 100);
  EXPECT_NEAR(s.psi6, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.crystalline_fraction, 1.0);
  EXPECT_DOUBLE_EQ(s.coordination, 6.0);
  EXPECT_DOUBLE_EQ(s.rattler_fraction, 0.0);
  EXPECT_EQ(s.neighbour_rule, "radical-voronoi");
}

TEST(BedStructure, TriangularPackingFractionIsTheClosedForm) {
  // A window of whole rectangular cells (kD wide, kD sqrt 3 high, two disks each) holds
  // exactly their area, wherever it is put inside the lattice: pi / (2 sqrt 3).
  const DiskSet d = triangularLattice(30, 30);
  const double cell_h = kD * std::sqrt(3.0);
  const Window w{5.3 * kD, 5.3 * kD + 12 * kD, 4.1 * kD, 4.1 * kD + 8 * cell_h};
  EXPECT_NEAR(packingFraction(d, w), std::numbers::pi / (2.0 * std::sqrt(3.0)), 1e-12);
}

TEST(BedStructure, SquareLatticeHasNoHexaticOrderAndFourContacts) {
  const DiskSet d = squareLattice(30, 30);
  const BedStructure s = measureBedStructure(d, latticeSite(d, 30 * kD));
  ASSERT_GT(s.bulk_grains, 100);
  EXPECT_LT(s.psi6, 1e-9);
  EXPECT_DOUBLE_EQ(s.crystalline_fraction, 0.0);
  EXPECT_DOUBLE_EQ(s.coordination, 4.0);
  // Every cell is a square of side kD: pi / 4 in any window of whole cells.
  EXPECT_NEAR(packingFraction(d, Window{7.3 * kD, 17.3 * kD, 3.2 * kD, 9.2 * kD}), std::numbers::pi / 4.0, 1e-12);
}

TEST(BedStructure, LoneGrainInAHoleIsARattler) {
  // One lattice disk replaced by a disk of half its size at the same centre: it touches
  // nothing and its six former neighbours keep five contacts each.
  DiskSet d = triangularLattice(30, 30);
  const std::size_t hole = 15 * 30 + 15;
  d.r[hole] = 0.25 * kD;
  const ContactNetwork net = contactNetwork(d, {});
  EXPECT_TRUE(net.rattler[hole]);
  const BedStructure s = measureBedStructure(d, latticeSite(d, 30.5 * kD));
  const auto n = static_cast<double>(s.bulk_grains);
  EXPECT_DOUBLE_EQ(s.rattler_fraction, 1.0 / n);
  EXPECT_DOUBLE_EQ(s.coordination, (6.0 * (n - 7.0) + 5.0 * 6.0) / (n - 1.0));
}

TEST(BedStructure, RattlersAreRemovedUntilEveryGrainBearsTwoContacts) {
  // B rests on the floor with C on top of it, and nothing else: C has one contact, and with C
  // gone B has only the floor. A third disk E touches the floor and the left wall: it stays.
  DiskSet d;
  d.add(0.01, 0.5 * kD, 0.5 * kD);       // B
  d.add(0.01, 1.5 * kD, 0.5 * kD);       // C
  d.add(0.5 * kD, 0.5 * kD, 0.5 * kD);   // E
  const ContactNetwork net = contactNetwork(d, {.width = 0.02, .left = true, .right = true, .bottom = true});
  EXPECT_EQ(net.contacts[0].size(), 1u);
  EXPECT_EQ(net.wall_contacts[0], 1);
  EXPECT_TRUE(net.rattler[1]);
  EXPECT_TRUE(net.rattler[0]);
  EXPECT_FALSE(net.rattler[2]);
  EXPECT_EQ(net.load_bearing_contacts[2], 2);
}

TEST(BedStructure, ContactsCountOverlapsAndExactTouchingButNotGaps) {
  DiskSet d;
  d.add(0.0, 0.0, 0.5 * kD);
  d.add(kD - 1e-9, 0.0, 0.5 * kD);        // overlapping by 1e-9 m, as in a settled bed
  d.add(0.0, kD, 0.5 * kD);               // touching exactly
  d.add(-kD - 1e-9, 0.0, 0.5 * kD);       // 1e-9 m apart: no contact
  const ContactNetwork net = contactNetwork(d, {});
  EXPECT_EQ(net.contacts[0].size(), 2u);
  EXPECT_TRUE(net.contacts[3].empty());
}

TEST(BedStructure, DiskAreaInWindowMatchesClosedForms) {
  const double r = 1.0, pi = std::numbers::pi;
  EXPECT_NEAR(diskAreaInWindow(0, 0, r, {-2, 2, -2, 2}), pi, 1e-14);
  EXPECT_NEAR(diskAreaInWindow(0, 0, r, {0, 2, -2, 2}), pi / 2, 1e-14);
  EXPECT_NEAR(diskAreaInWindow(0, 0, r, {0, 2, 0, 2}), pi / 4, 1e-14);
  EXPECT_NEAR(diskAreaInWindow(0, 0, r, {-2, 2, 3, 4}), 0.0, 1e-14);
  // A cap above y = 0.5: r^2 acos(h / r) - h sqrt(r^2 - h^2), h = 0.5.
  EXPECT_NEAR(diskAreaInWindow(0, 0, r, {-2, 2, 0.5, 2}), std::acos(0.5) - 0.5 * std::sqrt(0.75), 1e-14);
  // A band |y| < 0.5 is the disk less two such caps.
  EXPECT_NEAR(diskAreaInWindow(0, 0, r, {-2, 2, -0.5, 0.5}),
              pi - 2 * (std::acos(0.5) - 0.5 * std::sqrt(0.75)), 1e-14);
}

TEST(BedStructure, SurfaceRoughnessIsTheRmsOfColumnTops) {
  // Four columns one diameter wide, tops alternating 10 mm and 10.2 mm: rms 0.1 mm.
  const double top[] = {10e-3, 10.2e-3, 10e-3, 10.2e-3};
  std::vector<double> x, y, r;
  for (int c = 0; c < 4; ++c) {
    x.push_back((0.5 + c) * 1e-3);
    y.push_back(top[c] - 0.5e-3);
    r.push_back(0.5e-3);
  }
  EXPECT_NEAR(surfaceRoughness(x, y, r, 2e-3, 2e-3), 0.1e-3, 1e-15);
  EXPECT_TRUE(std::isnan(surfaceRoughness(x, y, r, 1.0, 1e-3)));
}

TEST(BedStructure, RandomAnglesRateAQuarterOfThreeNeighbourDisksCrystalline) {
  // The reason not to use contacts: |psi_6| over three neighbours at random angles exceeds
  // 0.7 for about a quarter of disks (0.268 by a 1e5-sample estimate; here 4,000 samples).
  Rng rng(7);
  int high = 0;
  const int samples = 4000;
  for (int k = 0; k < samples; ++k) {
    DiskSet d;
    d.add(0, 0, 0.5);
    std::vector<CellNeighbour> n;
    for (std::uint32_t m = 1; m <= 3; ++m) {
      const double a = rng.uniform(0, 2 * std::numbers::pi);
      d.add(std::cos(a), std::sin(a), 0.5);
      n.push_back({m, 1.0});
    }
    high += std::abs(localPsi6(d, 0, n)) > kCrystallineOrder;
  }
  EXPECT_NEAR(static_cast<double>(high) / samples, 0.268, 0.03);
}

TEST(BedStructure, RandomDepositIsBetweenTheLatticesAndNotCrystalline) {
  // A ballistic deposit of 3,000 disks uniform in [0.8 d, 1.2 d] in a box 60 d wide.
  Rng rng(3);
  std::vector<double> radii;
  for (int k = 0; k < 3000; ++k) radii.push_back(0.5 * kD * rng.uniform(0.8, 1.2));
  const double width = 60 * kD;
  DiskSet d;
  for (const PlacedDisk& p : depositBallistic(radii, width, rng)) d.add(p.x, p.y, p.r);
  BedSite site{.walls = {.width = width, .left = true, .right = true, .bottom = true},
               .surface_y = freeSurfaceHeight(d.x, d.y, d.r, 0.5 * width, 0.5 * width - kD),
               .impact_x = 0.5 * width, .roughness_half_width = 10 * kD};
  const BedStructure s = measureBedStructure(d, site);
  ASSERT_GT(s.bulk_grains, 1000);
  EXPECT_GT(s.psi6, 0.0);
  EXPECT_LT(s.psi6, 0.5);
  EXPECT_GT(s.coordination, 3.0);
  EXPECT_LT(s.coordination, 5.0);
  EXPECT_GT(s.packing_fraction, 0.6);
  EXPECT_LT(s.packing_fraction, std::numbers::pi / (2.0 * std::sqrt(3.0)));
  // The bed's rule (shell-averaged, radical tessellation) rates few of its grains
  // crystalline; local |psi_6| over contacts only rates a fifth of them so.
  const ContactNetwork net = contactNetwork(d, site.walls);
  std::size_t bulk = 0, high = 0;
  for (std::size_t j = 0; j < d.size(); ++j) {
    if (!s.bulk.holds(d.x[j], d.y[j])) continue;
    std::vector<CellNeighbour> by_contact;
    for (std::uint32_t k : net.contacts[j]) by_contact.push_back({k, 1.0});
    ++bulk;
    high += std::abs(localPsi6(d, j, by_contact)) > kCrystallineOrder;
  }
  const double contacts_only = static_cast<double>(high) / static_cast<double>(bulk);
  EXPECT_LT(s.crystalline_fraction, 0.03);
  EXPECT_GT(contacts_only, 0.15);
}

}  // namespace
}  // namespace crater
