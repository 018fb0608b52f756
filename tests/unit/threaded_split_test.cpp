// ThreadedPairForces: wherever the borders between the threads' ranges of pairs lie (the
// split follows the threads' measured speeds), the forces, torques, contact forces, the
// pairs' history and the statistics are the bits of the serial loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "core/parallel_chunks.hpp"
#include "core/threaded_pair_forces.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

// side x side polydisperse grains packed with overlaps and random velocities and spins,
// stepped a little so that contacts are loaded, sliding, opening and closing.
std::unique_ptr<World> makeBed(int side = 60) {
  WorldConfig config = test::makeConfig(test::makeLaw(0.5, 0.5), 0.02, /*gravity=*/true);
  const double scale = side / 60.0;
  config.walls = test::boxWalls(0.066 * scale, 0.09 * scale, true, true, true, true);
  auto world = std::make_unique<World>(config);
  test::addJitteredGrid(*world, {.rows = side, .cols = side, .seed = 99});
  world->start();
  for (int k = 0; k < 40; ++k) world->step();
  return world;
}

// What the serial loop gives a bed's body pairs, from zeroed sums: the reference.
struct SerialForces {
  Particles bodies;
  PairList pairs;
  ForceStats stats;
};
SerialForces serialForces(const World& world) {
  SerialForces serial{world.particles(), world.neighbours().bodyPairs(), {}};
  std::fill(serial.bodies.sums.begin(), serial.bodies.sums.end(), ContactSums{});
  addPairForces(serial.bodies, serial.pairs, world.config().body_law, world.dt(), serial.stats);
  return serial;
}

// The threaded loop on a copy of the bed's bodies and pairs, its split set to `shares`;
// `own_bodies(bodies, first, end)`, if set, sees each run of bodies handed over.
struct ThreadedRun {
  Particles bodies;
  PairList pairs;
  ForceStats stats;
  std::vector<std::size_t> borders;  ///< bodyBorders of the call
  int threads_ran = 0;                ///< the team that ran the call
};
ThreadedRun runSplit(const World& world, const std::vector<double>& shares,
                     const std::function<void(const Particles&, std::size_t, std::size_t)>& own_bodies = {}) {
  ThreadedRun run{world.particles(), world.neighbours().bodyPairs(), {}, {}};
  ThreadedPairForces forces;
  forces.setShares(shares);
  std::function<void(std::size_t, std::size_t)> hand_over;
  if (own_bodies) hand_over = [&](std::size_t first, std::size_t end) { own_bodies(run.bodies, first, end); };
  forces.setForces(run.bodies, run.pairs, world.config().body_law, world.dt(), run.stats,
                   /*list_generation=*/1, static_cast<int>(shares.size()), /*sums_zero=*/false, hand_over);
  run.borders = forces.bodyBorders();
  run.threads_ran = forces.threadsRan();
  return run;
}

// Forces, torques and contact forces, the pairs' history and the statistics, bit for bit.
void expectSerialBits(const Particles& threaded, const PairList& threaded_pairs, const ForceStats& stats,
                      const SerialForces& serial) {
  EXPECT_EQ(threaded.sums, serial.bodies.sums);
  EXPECT_EQ(threaded_pairs.xi, serial.pairs.xi);
  EXPECT_EQ(threaded_pairs.touching, serial.pairs.touching);
  EXPECT_EQ(stats.normal_dissipation, serial.stats.normal_dissipation);
  EXPECT_EQ(stats.slip_dissipation, serial.stats.slip_dissipation);
  EXPECT_EQ(stats.contacts, serial.stats.contacts);
  EXPECT_EQ(stats.max_overlap_ratio, serial.stats.max_overlap_ratio);
  EXPECT_EQ(stats.worst_i, serial.stats.worst_i);
  EXPECT_EQ(stats.worst_j, serial.stats.worst_j);
}

TEST(ThreadedSplit, AnyBordersGiveTheSerialBits) {
  CRATER_NEEDS_OPENMP();
  const auto world = makeBed();
  ASSERT_GE(world->neighbours().bodyPairs().size(), 6 * kPairBlock);  // room for skewed borders
  const SerialForces serial = serialForces(*world);

  const std::vector<std::vector<double>> splits = {
      {0.5, 0.5}, {0.05, 0.95}, {0.95, 0.05}, {0.2, 0.3, 0.5}, {0.6, 0.1, 0.3}};
  for (const std::vector<double>& shares : splits) {
    SCOPED_TRACE(testing::Message() << shares.size() << " threads, first share " << shares[0]);
    const ThreadedRun run = runSplit(*world, shares);
    // The split asked for is the split made: skewed shares give skewed body ranges.
    ASSERT_EQ(run.borders.size(), shares.size() + 1);
    EXPECT_EQ(run.threads_ran, static_cast<int>(shares.size()));  // a thread a range ran
    const double first = static_cast<double>(run.borders[1]) / static_cast<double>(run.bodies.size());
    EXPECT_NEAR(first, shares[0], 0.1);
    expectSerialBits(run.bodies, run.pairs, run.stats, serial);
  }
}

// The bodies are handed to own_bodies (where the wall pairs' forces are added) each once,
// and only when their sums hold every pair's addition: the serial loop's final bits. A body
// handed over early, before the kept additions of the band at a range's start, would have
// its wall forces added out of the serial order.
TEST(ThreadedSplit, EachBodyIsHandedOverOnceWithAllItsPairsAdded) {
  CRATER_NEEDS_OPENMP();
  const auto world = makeBed(120);
  ASSERT_GE(world->neighbours().bodyPairs().size(), 24 * kPairBlock);
  const SerialForces serial = serialForces(*world);
  const std::size_t n = serial.bodies.size();

  const std::vector<std::vector<double>> splits = {
      {0.5, 0.5}, {0.97, 0.03}, {0.03, 0.97}, {0.2, 0.3, 0.5}, {0.45, 0.1, 0.45}};
  for (const std::vector<double>& shares : splits) {
    SCOPED_TRACE(testing::Message() << shares.size() << " threads, first share " << shares[0]);
    std::vector<std::atomic<int>> handed(n);
    std::vector<ContactSums> seen(n);
    const ThreadedRun run = runSplit(*world, shares, [&](const Particles& bodies, std::size_t first, std::size_t end) {
      ASSERT_LE(first, end);
      ASSERT_LE(end, n);
      for (std::size_t b = first; b < end; ++b) {
        handed[b].fetch_add(1, std::memory_order_relaxed);
        seen[b] = bodies.sums[b];
      }
    });
    std::size_t wrong_count = 0, early = 0;
    for (std::size_t b = 0; b < n; ++b) {
      wrong_count += handed[b].load() != 1;
      early += !(seen[b] == serial.bodies.sums[b]);
    }
    EXPECT_EQ(wrong_count, 0u) << "bodies not handed over exactly once";
    EXPECT_EQ(early, 0u) << "bodies handed over before all their pairs were added";
    EXPECT_EQ(run.threads_ran, static_cast<int>(shares.size()));
    // Handing over changes nothing else.
    expectSerialBits(run.bodies, run.pairs, run.stats, serial);
  }
}

// With two threads, the one done first computes the other range's last blocks and their
// owner adds them: skewed shares make the short range's thread help the long one (up to a
// quarter of its blocks), and the results must still be the serial bits, call after call.
TEST(ThreadedSplit, TheThreadDoneFirstHelpsAndTheBitsStay) {
  CRATER_NEEDS_OPENMP();
  const auto world = makeBed(120);
  const ContactLaw& law = world->config().body_law;
  const double dt = world->dt();
  const PairList& list = world->neighbours().bodyPairs();
  ASSERT_GE(list.size(), 24 * kPairBlock);  // room for more than one helped block

  const SerialForces serial = serialForces(*world);

  ThreadedPairForces forces;
  std::size_t helped = 0, most = 0;
  for (int call = 0; call < 20; ++call) {
    SCOPED_TRACE(testing::Message() << "call " << call);
    forces.setShares(call % 2 == 0 ? std::vector<double>{0.97, 0.03} : std::vector<double>{0.03, 0.97});
    Particles threaded = world->particles();
    PairList threaded_pairs = list;
    ForceStats stats;
    forces.setForces(threaded, threaded_pairs, law, dt, stats, /*list_generation=*/1, 2);
    EXPECT_EQ(forces.threadsRan(), 2);  // only a team of two helps
    helped += forces.helpedBlocks();
    most = std::max(most, forces.helpedBlocks());
    expectSerialBits(threaded, threaded_pairs, stats, serial);
    // Never more than a quarter of the long range.
    EXPECT_LE(forces.helpedBlocks(), std::max<std::size_t>(1, chunkCount(list.size(), kPairBlock) / 4));
  }
  EXPECT_GT(helped, 0u) << "no call had a thread help the other";
  RecordProperty("helped_blocks", static_cast<int>(helped));
  RecordProperty("most_in_one_call", static_cast<int>(most));
}

}  // namespace
}  // namespace crater
