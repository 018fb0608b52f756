// Visscher-Bolsterli deposition: hand-made piles with known answers, then random mono and
// polydisperse piles checked brute force for overlaps, containment and support.
#include "bed/ballistic_deposition.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <numbers>
#include <cmath>
#include <string>
#include <vector>

#include "bed/size_distribution.hpp"
#include "core/errors.hpp"

namespace crater {
namespace {

constexpr double kOverlapTolerance = 1e-12;  ///< relative to r_i + r_j
constexpr double kContactTolerance = 1e-9;   ///< relative, for "touching"

/// Largest (r_i + r_j - |x_i - x_j|) / (r_i + r_j) over all pairs, O(N^2).
double worstOverlap(const std::vector<PlacedDisk>& disks) {
  double worst = -1.0;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    for (std::size_t j = i + 1; j < disks.size(); ++j) {
      const double sum = disks[i].r + disks[j].r;
      const double dist = std::hypot(disks[i].x - disks[j].x, disks[i].y - disks[j].y);
      worst = std::max(worst, (sum - dist) / sum);
    }
  }
  return worst;
}

void expectInsideBox(const std::vector<PlacedDisk>& disks, double width) {
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const PlacedDisk& d = disks[i];
    const double tol = kOverlapTolerance * d.r;
    EXPECT_GE(d.x - d.r, -tol) << "disk " << i;
    EXPECT_LE(d.x + d.r, width + tol) << "disk " << i;
    EXPECT_GE(d.y - d.r, -tol) << "disk " << i;
  }
}

/// Supported: on the floor; or two contacts (disks at r_i + r_j within 1e-9 relative, or
/// walls) whose contact points straddle x_i, at least one of them a disk below the centre
/// (a wall alone holds nothing up). Brute force over all disks.
void expectAllSupported(const std::vector<PlacedDisk>& disks, double width) {
  int unsupported = 0;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const PlacedDisk& d = disks[i];
    const double tol = kContactTolerance * d.r;
    if (std::abs(d.y - d.r) <= tol) continue;  // floor
    bool left = std::abs(d.x - d.r) <= tol;               // wall contact at x = 0
    bool right = std::abs(width - d.r - d.x) <= tol;      // wall contact at x = width
    bool left_below = false, right_below = false;
    for (std::size_t j = 0; j < disks.size(); ++j) {
      if (j == i) continue;
      const PlacedDisk& e = disks[j];
      const double sum = d.r + e.r;
      const double dist = std::hypot(d.x - e.x, d.y - e.y);
      if (std::abs(dist - sum) > kContactTolerance * sum) continue;
      const double cx = d.x + d.r * (e.x - d.x) / dist;  // contact point
      const double cy = d.y + d.r * (e.y - d.y) / dist;
      const bool below = cy < d.y;
      if (cx <= d.x + tol) {
        left = true;
        left_below = left_below || below;
      }
      if (cx >= d.x - tol) {
        right = true;
        right_below = right_below || below;
      }
    }
    if (!(left && right && (left_below || right_below))) {
      if (++unsupported <= 5) ADD_FAILURE() << "disk " << i << " at (" << d.x << ", " << d.y
                                            << ") r " << d.r << " is not supported";
    }
  }
  EXPECT_EQ(unsupported, 0);
}

void expectValidPile(const std::vector<PlacedDisk>& disks, double width) {
  EXPECT_LE(worstOverlap(disks), kOverlapTolerance);
  expectInsideBox(disks, width);
  expectAllSupported(disks, width);
}

std::vector<double> radiiOf(const SizeDistributionDef& size, std::int64_t count, Rng& rng) {
  std::vector<double> radii = sampleDiameters(size, count, rng);
  for (double& r : radii) r *= 0.5;
  return radii;
}

TEST(BallisticDeposition, LandsOnTheFloor) {
  const auto p = depositBallisticAt({1.0, 1.0}, {2.0, 6.0}, 10.0);
  EXPECT_DOUBLE_EQ(p[0].x, 2.0);
  EXPECT_DOUBLE_EQ(p[0].y, 1.0);
  EXPECT_DOUBLE_EQ(p[1].x, 6.0);
  EXPECT_DOUBLE_EQ(p[1].y, 1.0);
}

TEST(BallisticDeposition, WedgesBetweenTwoDisks) {
  // Lands on the disk at x = 2, rolls right into the gap: rests at x = 3.5, touching both,
  // y = 1 + sqrt(2^2 - 1.5^2).
  const auto p = depositBallisticAt({1.0, 1.0, 1.0}, {2.0, 5.0, 3.4}, 10.0);
  EXPECT_NEAR(p[2].x, 3.5, 1e-12);
  EXPECT_NEAR(p[2].y, 1.0 + std::sqrt(4.0 - 2.25), 1e-12);
}

TEST(BallisticDeposition, RollsOffToTheFloor) {
  // Equal disks: rolling on a floor disk meets the floor level with its centre, at x + 2.
  const auto p = depositBallisticAt({1.0, 1.0}, {2.0, 2.5}, 10.0);
  EXPECT_NEAR(p[1].x, 4.0, 1e-12);
  EXPECT_NEAR(p[1].y, 1.0, 1e-12);
}

TEST(BallisticDeposition, RestsAgainstAWall) {
  // Rolls left over the disk at 2.5 into the wall: x = 1, y = 1 + sqrt(4 - 1.5^2).
  const auto p = depositBallisticAt({1.0, 1.0}, {2.5, 1.2}, 10.0);
  EXPECT_NEAR(p[1].x, 1.0, 1e-12);
  EXPECT_NEAR(p[1].y, 1.0 + std::sqrt(4.0 - 2.25), 1e-12);
}

TEST(BallisticDeposition, FallsOffTheSideOfABigDisk) {
  // A small disk rolls over a big one down to its centre's height (x = 16, y = 5), then
  // drops to the floor.
  const auto p = depositBallisticAt({5.0, 1.0}, {10.0, 11.0}, 30.0);
  EXPECT_NEAR(p[1].x, 16.0, 1e-12);
  EXPECT_NEAR(p[1].y, 1.0, 1e-12);
}

TEST(BallisticDeposition, PivotsOntoTheDiskItMeets) {
  // Rolling right over the big disk 0 (r = 2 at (3, 2)), disk 2 meets the small disk 1
  // (r = 0.6 at (5.9, 0.6)) just before level with 0's centre, with 1's centre also on its
  // left: no wedge, so it rolls on about disk 1 down to the floor at
  // x = 5.9 + sqrt(1.6^2 - 0.4^2).
  const auto p = depositBallisticAt({2.0, 0.6, 1.0}, {3.0, 5.9, 3.5}, 12.0);
  expectValidPile(p, 12.0);
  EXPECT_NEAR(p[1].y, 0.6, 1e-12);
  EXPECT_NEAR(p[2].x, 5.9 + std::sqrt(2.4), 1e-12);
  EXPECT_NEAR(p[2].y, 1.0, 1e-12);
}

TEST(BallisticDeposition, ColumnAsWideAsTheBoxStacks) {
  const auto p = depositBallisticAt({1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, 2.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(p[i].x, 1.0);
    EXPECT_NEAR(p[i].y, 1.0 + 2.0 * i, 1e-12);
  }
}

TEST(BallisticDeposition, MonoPileIsValid) {
  Rng rng(1);
  const std::vector<double> radii(2000, 0.75e-3);
  const double width = 40 * 1.5e-3;
  const auto p = depositBallistic(radii, width, rng);
  ASSERT_EQ(p.size(), radii.size());
  expectValidPile(p, width);
}

TEST(BallisticDeposition, UniformPolydispersePileIsValid) {
  SizeDistributionDef size;
  size.kind = SizeKind::kUniform;
  size.min = 1.0e-3;
  size.max = 2.0e-3;
  Rng rng(2);
  const auto radii = radiiOf(size, 2000, rng);
  const double width = 0.06;
  const auto p = depositBallistic(radii, width, rng);
  for (std::size_t i = 0; i < p.size(); ++i) ASSERT_EQ(p[i].r, radii[i]);
  expectValidPile(p, width);
}

TEST(BallisticDeposition, SizeRatioTwentyPileIsValid) {
  // 0.5 mm and 10 mm disks, 3 % big by number (about 90 % of the area).
  Rng rng(3);
  const SizeDistributionDef size = [] {
    SizeDistributionDef s;
    s.kind = SizeKind::kDiscrete;
    s.diameters = {0.5e-3, 10.0e-3};
    s.fractions = {0.97, 0.03};
    return s;
  }();
  const auto radii = radiiOf(size, 2000, rng);
  const double width = 0.05;
  const auto p = depositBallistic(radii, width, rng);
  expectValidPile(p, width);
}

TEST(BallisticDeposition, SameSeedSamePileOtherSeedOtherPile) {
  const std::vector<double> radii(1500, 0.75e-3);
  Rng a(17), b(17), c(18);
  const auto pa = depositBallistic(radii, 0.05, a);
  const auto pb = depositBallistic(radii, 0.05, b);
  const auto pc = depositBallistic(radii, 0.05, c);
  bool all_equal = true, any_different = false;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    all_equal = all_equal && pa[i].x == pb[i].x && pa[i].y == pb[i].y;
    any_different = any_different || pa[i].x != pc[i].x || pa[i].y != pc[i].y;
  }
  EXPECT_TRUE(all_equal);
  EXPECT_TRUE(any_different);
  EXPECT_EQ(a.stateHash(), b.stateHash());  // one draw per disk on both
}

TEST(BallisticDeposition, MonoBulkPackingFraction) {
  // The default scene's bed: 16000 disks of 1.5 mm in a 0.24 m box. Bulk band: ten
  // diameters clear of the floor and of the rough top.
  const double d = 1.5e-3, width = 0.24;
  Rng rng(1);
  const auto start = std::chrono::steady_clock::now();
  const auto p = depositBallistic(std::vector<double>(16000, 0.5 * d), width, rng);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double top = pileTop(p);
  const double phi = packingFraction(p, width, 10 * d, top - 10 * d);
  RecordProperty("packing_fraction", std::to_string(phi));
  RecordProperty("seconds", std::to_string(seconds));
  std::printf("mono VB bulk packing fraction %.4f, pile top %.4f m, 16000 disks in %.3f s\n",
              phi, top, seconds);
  EXPECT_GT(phi, 0.78);
  EXPECT_LT(phi, 0.85);
  // The whole pile, floor to top, is looser than the bulk.
  EXPECT_LT(packingFraction(p, width, top), phi);
}

TEST(BallisticDeposition, PackingFractionOfKnownLayouts) {
  // One disk of radius 1 centred in a 2 x 2 band: pi / 4.
  const std::vector<PlacedDisk> one = {{1.0, 1.0, 1.0}};
  EXPECT_NEAR(packingFraction(one, 2.0, 2.0), std::numbers::pi / 4.0, 1e-15);
  // Its upper half in [1, 2]: (pi / 2) / 2.
  EXPECT_NEAR(packingFraction(one, 2.0, 1.0, 2.0), std::numbers::pi / 4.0, 1e-15);
  // A band below the centre by half a radius: segment r^2 (t sqrt(1 - t^2) + asin t +
  // pi/2) at t = -0.5, over 2 x 0.5.
  const double below = -0.5 * std::sqrt(0.75) + std::asin(-0.5) + std::numbers::pi / 2;
  EXPECT_NEAR(packingFraction(one, 2.0, 0.0, 0.5), below / 1.0, 1e-15);
  EXPECT_EQ(pileTop(one), 2.0);
  EXPECT_EQ(pileTop({}), 0.0);
  EXPECT_THROW(packingFraction(one, 2.0, 1.0, 1.0), InputError);
}

TEST(BallisticDeposition, InvalidInputIsAnInputError) {
  Rng rng;
  EXPECT_THROW(depositBallistic({1.0}, 0.0, rng), InputError);
  EXPECT_THROW(depositBallistic({1.5}, 2.0, rng), InputError);
  EXPECT_THROW(depositBallistic({-1.0}, 2.0, rng), InputError);
  EXPECT_THROW(depositBallisticAt({1.0}, {0.5}, 4.0), InputError);
  EXPECT_THROW(depositBallisticAt({1.0}, {}, 4.0), InputError);
  EXPECT_TRUE(depositBallistic({}, 1.0, rng).empty());
}

}  // namespace
}  // namespace crater
