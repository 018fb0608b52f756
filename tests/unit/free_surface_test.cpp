// freeSurfaceHeight on hand-built piles with hand-computed answers, from its definition:
// the window [x0 - w, x0 + w] is cut into floor(2w / d_mean) equal columns (d_mean the
// mean diameter of the grains centred in the window), each column's top is its highest
// grain top y + r, and the surface is the median of the filled columns' tops (for an even
// count, the upper of the two middle ones). Then the projectile's depth measured from it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/free_surface.hpp"
#include "analysis/projectile_tracker.hpp"

namespace crater {
namespace {

struct Pile {
  std::vector<double> x, y, r;
  void add(double xc, double yc, double rc) {
    x.push_back(xc);
    y.push_back(yc);
    r.push_back(rc);
  }
  double surface(double x0, double half_width) const { return freeSurfaceHeight(x, y, r, x0, half_width); }
};

constexpr double kR = 0.5e-3;  // 1 mm grains

// One row of 1 mm grains resting on y = 0, centres at 0.5, 1.5, ... mm: tops at 1 mm.
Pile flatRow(int n) {
  Pile p;
  for (int i = 0; i < n; ++i) p.add((i + 0.5) * 1.0e-3, kR, kR);
  return p;
}

TEST(FreeSurface, AFlatRowIsItsGrainTops) {
  // Window 0.2 .. 9.8 mm: 9.6 grain diameters, so 9 columns of 1.0667 mm.
  EXPECT_NEAR(flatRow(10).surface(5.0e-3, 4.8e-3), 1.0e-3, 1e-15);
}

TEST(FreeSurface, ALoneGrainOnTopDoesNotRaiseTheSurface) {
  Pile p = flatRow(10);
  p.add(5.5e-3, 1.5e-3, kR);  // resting on the sixth grain: top at 2 mm
  // Its column's top is 2 mm; the other eight are 1 mm: the median is 1 mm. (The mean
  // diameter stays 1 mm, so the columns do not change.)
  EXPECT_NEAR(p.surface(5.0e-3, 4.8e-3), 1.0e-3, 1e-15);
  // Seen alone (a window narrower than two grains: one column) it is the top.
  EXPECT_NEAR(p.surface(5.5e-3, 0.6e-3), 2.0e-3, 1e-15);
}

// Nine columns 1.0222 mm wide (window half width 4.6 mm about x0 = 4.6 mm: 9.2 diameters),
// each a stack: a grain at the bottom and one on top whose top is tops[c].
Pile wavy(const std::vector<double>& tops, double* width) {
  *width = 9.2e-3 / 9.0;
  Pile p;
  for (std::size_t c = 0; c < tops.size(); ++c) {
    const double xc = (static_cast<double>(c) + 0.5) * *width;
    p.add(xc, kR, kR);
    p.add(xc, tops[c] - kR, kR);
  }
  return p;
}

TEST(FreeSurface, AWavySurfaceGivesTheMedianColumnTop) {
  // Tops in mm: sorted 1.2 1.3 1.45 1.5 [1.6] 1.7 2.0 2.1 2.4; mean 1.694, max 2.4.
  const std::vector<double> tops = {1.5e-3, 1.7e-3, 2.0e-3, 2.4e-3, 2.1e-3,
                                    1.6e-3, 1.3e-3, 1.2e-3, 1.45e-3};
  double width = 0.0;
  const Pile p = wavy(tops, &width);
  EXPECT_NEAR(p.surface(4.6e-3, 4.6e-3), 1.6e-3, 1e-15);
}

TEST(FreeSurface, AnEvenCountOfColumnsGivesTheUpperMiddleTop) {
  // Four columns (half width 2.1 mm: 4.2 diameters) with tops 1, 1.2, 1.4, 1.8 mm: the
  // two middle ones are 1.2 and 1.4 mm; the function returns 1.4 mm.
  Pile p;
  const double width = 4.2e-3 / 4.0;
  const std::vector<double> tops = {1.8e-3, 1.0e-3, 1.4e-3, 1.2e-3};
  for (std::size_t c = 0; c < tops.size(); ++c) p.add((static_cast<double>(c) + 0.5) * width, tops[c] - kR, kR);
  EXPECT_NEAR(p.surface(2.1e-3, 2.1e-3), 1.4e-3, 1e-15);
}

TEST(FreeSurface, EmptyColumnsAreLeftOutOfTheMedian) {
  // Only the first two of nine columns hold grains (tops 1 and 3 mm), the rest is empty:
  // the median of the two filled tops is the upper one, 3 mm; the empty columns do not
  // count (as a top at 0 they would give 0).
  double width = 0.0;
  Pile p = wavy({1.0e-3, 3.0e-3}, &width);  // columns 0 and 1
  EXPECT_NEAR(p.surface(4.6e-3, 4.6e-3), 3.0e-3, 1e-15);
}

TEST(FreeSurface, ColumnsAreOneMeanDiameterOfTheWindowsGrainsWide) {
  // 1 mm grains over [0, 8] mm, low (top 1 mm) at x = 0.5, 2.5, 3.5, 5.5, 6.5 mm and tall
  // (top 3 mm) at 1.5, 4.5, 7.5 mm, and a buried 5 mm grain at 4 mm: mean diameter
  // 13/9 mm, floor(8 / (13/9)) = 5 columns of 1.6 mm. Column tops: [0, 1.6) 3 (0.5 and
  // 1.5 mm); [1.6, 3.2) 1; [3.2, 4.8) 3 (3.5, 4 and 4.5 mm); [4.8, 6.4) 1; [6.4, 8] 3
  // (6.5 and 7.5 mm). Sorted 1 1 [3] 3 3: 3 mm. Columns one small grain wide would give
  // tops 1 3 1 1 3 1 1 3 and 1 mm.
  Pile p;
  for (double x : {0.5e-3, 2.5e-3, 3.5e-3, 5.5e-3, 6.5e-3}) p.add(x, kR, kR);
  for (double x : {1.5e-3, 4.5e-3, 7.5e-3}) p.add(x, 3.0e-3 - kR, kR);
  p.add(4.0e-3, -10.0e-3, 2.5e-3);
  EXPECT_NEAR(p.surface(4.0e-3, 4.0e-3), 3.0e-3, 1e-15);
}

TEST(FreeSurface, OnlyGrainsCentredInTheWindowCount) {
  // In units of u = 2^-10 m (so that the edges below are exact): grains of diameter u
  // at 0.5u, 1.5u, 2.5u (tops u) and one of diameter 2u at 4u (top 5.5u).
  constexpr double u = 1.0 / 1024.0;
  Pile p;
  for (double x : {0.5 * u, 1.5 * u, 2.5 * u}) p.add(x, 0.5 * u, 0.5 * u);
  p.add(4.0 * u, 4.5 * u, u);
  // Window [0, 3u]: the big grain overlaps it (from 3u) but its centre is outside.
  EXPECT_DOUBLE_EQ(p.surface(1.5 * u, 1.5 * u), u);
  // Window [u, 4u]: a centre on the edge (4u) counts. Mean diameter 4u/3, so
  // floor(3u / (4u/3)) = 2 columns of 1.5u: [u, 2.5u) holds 1.5u (top u), [2.5u, 4u]
  // holds 2.5u (top u) and 4u (top 5.5u): tops u, 5.5u, the upper middle 5.5u.
  EXPECT_DOUBLE_EQ(p.surface(2.5 * u, 1.5 * u), 5.5 * u);
}

TEST(FreeSurface, AnEmptyWindowIsNaN) {
  const Pile p = flatRow(5);  // centres up to 4.5 mm
  EXPECT_TRUE(std::isnan(p.surface(20.0e-3, 5.0e-3)));
  EXPECT_TRUE(std::isnan(Pile{}.surface(0.0, 1.0e-3)));
}

TEST(FreeSurface, TheDepthIsMeasuredFromTheMedianSurface) {
  // The flat row with a lone grain on top: surface 1 mm. A 4 mm projectile whose lowest
  // point touches the row then sinks to 0.5 mm below it: depth 0.5 mm, not 1.5 mm as
  // from the lone grain's top.
  Pile p = flatRow(10);
  p.add(5.5e-3, 1.5e-3, kR);
  const double surface = p.surface(5.0e-3, 4.8e-3);
  ProjectileTracker tracker(4.0e-3, surface, RestCriteria{});
  tracker.observe(0.0, 5.0e-3, 1.0e-3 + 2.0e-3, 0.0, -1.0, true);     // lowest point at 1 mm
  tracker.observe(1.0e-3, 5.0e-3, 0.5e-3 + 2.0e-3, 0.0, -0.1, true);  // at 0.5 mm
  const ProjectileOutcome o = tracker.finish(1.0e-3, 5.2e-3, 0.5e-3 + 2.0e-3);
  EXPECT_NEAR(o.surface_y, 1.0e-3, 1e-15);
  EXPECT_NEAR(o.max_depth, 0.5e-3, 1e-15);
  EXPECT_NEAR(o.final_depth, 0.5e-3, 1e-15);
  EXPECT_NEAR(o.final_x_offset, 0.2e-3, 1e-15);
  EXPECT_NEAR(o.impact_speed, 1.0, 1e-15);
  EXPECT_NEAR(o.depth_at[0], 0.5e-3, 1e-15);  // 1 ms after impact is the second step
}

}  // namespace
}  // namespace crater
