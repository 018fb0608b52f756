// World::start orders the bodies in space: strips one grain wide across the bed's shorter
// side, then along the strip. So a pair reaches only about a strip's worth of bodies down
// the list (what the force loop's cache, and the band two threads share, depend on), in a
// bed wider than deep as in one deeper than wide. The grids are added row by row, so a wide
// bed left in its creation order fails both tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "support/test_support.hpp"

namespace crater {
namespace {

std::unique_ptr<World> startedGrid(int rows, int cols) {
  auto world = std::make_unique<World>(test::makeConfig(test::makeLaw(0.5, 0.5)));
  // Spacing 1.05 mm: most side-by-side grains are within the skin, some touch.
  test::addJitteredGrid(*world, {.rows = rows, .cols = cols, .seed = 7, .spacing = 1.05e-3});
  world->start();
  return world;
}

// The largest j - i of the body pairs.
std::uint32_t longestReach(const World& world) {
  const PairList& pairs = world.neighbours().bodyPairs();
  std::uint32_t reach = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) reach = std::max(reach, pairs.j[k] - pairs.i[k]);
  return reach;
}

// Along the body list, the strip (of `across`, two median radii wide) never goes back, and
// within a strip `along` never does.
void expectStrips(const Particles& p, const AlignedVector<double>& across, const AlignedVector<double>& along) {
  const double low = *std::min_element(across.begin(), across.end());
  std::vector<double> radii(p.radius.begin(), p.radius.end());
  std::nth_element(radii.begin(), radii.begin() + static_cast<long>(radii.size() / 2), radii.end());
  const double width = 2.0 * radii[radii.size() / 2];
  auto strip = [&](std::size_t k) { return std::floor((across[k] - low) / width); };
  std::size_t backwards = 0;
  for (std::size_t k = 1; k < across.size(); ++k) {
    const bool same = strip(k) == strip(k - 1);
    backwards += strip(k) < strip(k - 1) || (same && along[k] < along[k - 1]);
  }
  EXPECT_EQ(backwards, 0u);
}

TEST(SpatialOrder, AWideBedIsOrderedColumnByColumn) {
  const int rows = 8, cols = 60;
  const auto world = startedGrid(rows, cols);
  const Particles& p = world->particles();
  ASSERT_EQ(p.size(), static_cast<std::size_t>(rows * cols));
  expectStrips(p, p.x, p.y);
  // A pair reaches about a column and a half down the list, not a row (60 bodies).
  EXPECT_LE(longestReach(*world), static_cast<std::uint32_t>(3 * rows));
  EXPECT_GT(world->neighbours().bodyPairs().size(), p.size());  // the test has pairs
}

TEST(SpatialOrder, ADeepBedIsOrderedRowByRow) {
  const int rows = 60, cols = 8;
  const auto world = startedGrid(rows, cols);
  const Particles& p = world->particles();
  expectStrips(p, p.y, p.x);
  EXPECT_LE(longestReach(*world), static_cast<std::uint32_t>(3 * cols));
  EXPECT_GT(world->neighbours().bodyPairs().size(), p.size());
}

}  // namespace
}  // namespace crater
