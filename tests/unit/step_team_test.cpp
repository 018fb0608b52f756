// The step's team of workers (WorldConfig::threads): a bed impact stepped by a team of 1, 2,
// 3, 4 and 8 workers gives the same bits at every comparison, whether or not the machine has
// that many cores (8 on fewer cores is oversubscribed: the workers that wait must let the
// others run). Worker count 1 is the serial case the others are compared with.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/pair_kernel.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

constexpr int kWorkerCounts[] = {1, 2, 3, 4, 8};

// 4,800 polydisperse grains packed with overlaps and random velocities in a closed box under
// gravity, its right wall pressed into the last column, and a steel disk striking the top
// row at 20 m/s: more than eight blocks of pairs (a range for each of 8 workers), list
// rebuilds, wall contacts, the large body's contacts.
std::unique_ptr<World> makeImpact(int workers) {
  WorldConfig config = test::makeConfig(test::makeLaw(0.5, 0.5), 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(0.0805, 0.08, true, true, true, true);
  config.threads = workers;
  auto world = std::make_unique<World>(config);
  test::addJitteredGrid(*world, {.rows = 60, .cols = 80, .seed = 32});
  world->add({.x = 0.041, .y = 0.06555, .vy = -20.0, .radius = 5e-3, .density = 7800,
              .kind = BodyKind::kProjectile});
  world->start();
  return world;
}

void expectSameState(const World& one, const World& team, int workers) {
  SCOPED_TRACE(testing::Message() << workers << " workers, step " << one.steps());
  EXPECT_EQ(team.stateHash(), one.stateHash());
  const Particles& p = one.particles();
  const Particles& q = team.particles();
  EXPECT_EQ(q.x, p.x);
  EXPECT_EQ(q.y, p.y);
  EXPECT_EQ(q.vx, p.vx);
  EXPECT_EQ(q.vy, p.vy);
  EXPECT_EQ(q.omega, p.omega);
  EXPECT_EQ(q.sums, p.sums);
  const EnergyReport a = one.energy(), b = team.energy();
  EXPECT_EQ(b.elastic, a.elastic);
  EXPECT_EQ(b.dissipated_normal, a.dissipated_normal);
  EXPECT_EQ(b.dissipated_friction, a.dissipated_friction);
  EXPECT_EQ(b.external_work, a.external_work);
  EXPECT_EQ(team.lastForces().contacts, one.lastForces().contacts);
  EXPECT_EQ(team.lastForces().max_overlap_ratio, one.lastForces().max_overlap_ratio);
}

std::int64_t touchingPairs(const PairList& list) {
  std::int64_t touching = 0;
  for (std::uint8_t t : list.touching) touching += t != kPairApart;
  return touching;
}

TEST(StepTeam, ABedImpactIsTheSameBitsForOneToEightWorkers) {
  CRATER_NEEDS_OPENMP();
  std::vector<std::unique_ptr<World>> worlds;
  for (int workers : kWorkerCounts) worlds.push_back(makeImpact(workers));
  const World& one = *worlds[0];
  ASSERT_GT(one.neighbours().bodyPairs().size(), 8 * kPairBlock);  // a range for each of 8
  const std::int64_t builds_at_start = one.neighbours().stats().smallGeneration();
  std::int64_t most_wall_contacts = 0, most_large_contacts = 0;
  for (int step = 0; step < 400; ++step) {
    for (auto& w : worlds) w->step();
    if (step % 50 == 49) {
      for (std::size_t k = 1; k < worlds.size(); ++k) expectSameState(one, *worlds[k], kWorkerCounts[k]);
    }
    most_wall_contacts = std::max(most_wall_contacts, touchingPairs(one.neighbours().smallWallPairs()));
    most_large_contacts = std::max(most_large_contacts, touchingPairs(one.neighbours().largePairs()));
  }
  // The team was the size asked for, so that the comparison is of teams, not of serial runs.
  for (std::size_t k = 0; k < worlds.size(); ++k) EXPECT_EQ(worlds[k]->pairThreads(), kWorkerCounts[k]);
  // What the comparison covered: rebuilt lists, the large body's contacts, the walls'.
  EXPECT_GT(one.neighbours().stats().smallGeneration() - builds_at_start, 2);
  EXPECT_GT(most_large_contacts, 2);
  EXPECT_GT(one.lastForces().contacts, 1000);
  EXPECT_GT(most_wall_contacts, 30);
  EXPECT_GT(one.energy().dissipated_friction, 0.0);
  RecordProperty("most_wall_contacts", static_cast<int>(most_wall_contacts));
  RecordProperty("most_large_contacts", static_cast<int>(most_large_contacts));
}

}  // namespace
}  // namespace crater
