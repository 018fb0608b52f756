// ThreadedPairForces: wherever the borders between the threads' ranges of pairs lie (the
// split follows the threads' measured speeds), the forces, torques, contact forces, the
// pairs' history and the statistics are the bits of the serial loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "core/threaded_pair_forces.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

// 3,600 polydisperse grains packed with overlaps and random velocities and spins, stepped
// a little so that contacts are loaded, sliding, opening and closing.
std::unique_ptr<World> makeBed() {
  WorldConfig config = test::makeConfig(test::makeLaw(0.5, 0.5), 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(0.066, 0.09, true, true, true, true);
  auto world = std::make_unique<World>(config);
  test::addJitteredGrid(*world, {.rows = 60, .cols = 60, .seed = 99});
  world->start();
  for (int k = 0; k < 40; ++k) world->step();
  return world;
}

TEST(ThreadedSplit, AnyBordersGiveTheSerialBits) {
  const auto world = makeBed();
  const ContactLaw& law = world->config().body_law;
  const double dt = world->dt();
  const PairList& list = world->neighbours().bodyPairs();
  ASSERT_GE(list.size(), 6 * kPairBlock);  // room for skewed borders

  Particles serial = world->particles();
  PairList serial_pairs = list;
  ForceStats serial_stats;
  std::fill(serial.sums.begin(), serial.sums.end(), ContactSums{});
  addPairForces(serial, serial_pairs, law, dt, serial_stats);

  const std::vector<std::vector<double>> splits = {
      {0.5, 0.5}, {0.05, 0.95}, {0.95, 0.05}, {0.2, 0.3, 0.5}, {0.6, 0.1, 0.3}};
  for (const std::vector<double>& shares : splits) {
    SCOPED_TRACE(testing::Message() << shares.size() << " threads, first share " << shares[0]);
    Particles threaded = world->particles();
    PairList threaded_pairs = list;
    ForceStats stats;
    ThreadedPairForces forces;
    forces.setShares(shares);
    forces.setForces(threaded, threaded_pairs, law, dt, stats, /*list_generation=*/1,
                     static_cast<int>(shares.size()));
    // The split asked for is the split made: skewed shares give skewed body ranges.
    const std::vector<std::size_t>& borders = forces.bodyBorders();
    ASSERT_EQ(borders.size(), shares.size() + 1);
    const double first = static_cast<double>(borders[1]) / static_cast<double>(threaded.size());
    EXPECT_NEAR(first, shares[0], 0.1);
    EXPECT_EQ(threaded.sums, serial.sums);  // forces, torques and contact forces
    EXPECT_EQ(threaded_pairs.xi, serial_pairs.xi);
    EXPECT_EQ(threaded_pairs.touching, serial_pairs.touching);
    EXPECT_EQ(stats.normal_dissipation, serial_stats.normal_dissipation);
    EXPECT_EQ(stats.slip_dissipation, serial_stats.slip_dissipation);
    EXPECT_EQ(stats.contacts, serial_stats.contacts);
    EXPECT_EQ(stats.max_overlap_ratio, serial_stats.max_overlap_ratio);
    EXPECT_EQ(stats.worst_i, serial_stats.worst_i);
    EXPECT_EQ(stats.worst_j, serial_stats.worst_j);
  }
}

}  // namespace
}  // namespace crater
