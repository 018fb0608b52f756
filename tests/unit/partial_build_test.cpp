// NeighbourSettings::partial_builds: a bed hit by a projectile, stepped with the partial
// builds of the neighbour lists and with full builds only, gives the same bits at every
// comparison (forces, velocities, positions, energies and every touching pair's history;
// the dissipation totals to 1e-13, see below). Which apart pairs a list holds must
// not change a run: this is what makes the partial build safe to use (and a missed contact
// would show here as a different state).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/pair_kernel.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

// 3,000 grains of 0.49-0.5 mm in a hexagonal packing resting on the floor of a closed box,
// pressed 0.1 % together so that their contacts are loaded, under gravity, and a 5 mm disk
// hitting them at 30 m/s: the grains near it move, the rest barely do.
std::unique_ptr<World> makeBed(double friction, bool partial, int threads) {
  WorldConfig config = test::makeConfig(test::makeLaw(0.5, friction), 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(0.066, 0.09, true, true, true, true);
  config.neighbours.partial_builds = partial;
  config.threads = threads;
  auto world = std::make_unique<World>(config);
  const double r = 0.5e-3, dx = 0.999 * 2.0 * r, dy = 0.999 * std::sqrt(3.0) * r;
  std::uint64_t state = 2024;
  auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  for (int row = 0; row < 50; ++row) {
    for (int col = 0; col < 60; ++col) {
      world->add({.x = 1e-3 + col * dx + (row % 2) * r, .y = r + row * dy,
                  .vx = 0.01 * (uniform() - 0.5), .vy = 0.01 * (uniform() - 0.5),
                  .radius = r * (1.0 - 0.02 * uniform())});
    }
  }
  world->add({.x = 0.033, .y = r + 49 * dy + r + 5.05e-3, .vy = -30.0, .radius = 5e-3,
              .density = 7800, .kind = BodyKind::kProjectile});
  world->start();
  return world;
}

// The touching pairs of a list and their history, as (key, xi, state): the part of a list
// that the forces depend on.
struct Touching {
  std::uint64_t key;
  double xi;
  std::uint8_t state;
  bool operator==(const Touching&) const = default;
};
std::vector<Touching> touchingPairs(const PairList& list) {
  std::vector<Touching> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (list.touching[k] != kPairApart || list.history(k) != 0.0) {
      out.push_back({PairList::key(list.i[k], list.j[k]), list.history(k), list.touching[k]});
    }
  }
  return out;
}

void expectSameRun(const World& full, const World& partial) {
  SCOPED_TRACE(testing::Message() << "step " << full.steps());
  EXPECT_EQ(partial.stateHash(), full.stateHash());
  const Particles& a = full.particles();
  const Particles& b = partial.particles();
  EXPECT_EQ(b.x, a.x);
  EXPECT_EQ(b.vx, a.vx);
  EXPECT_EQ(b.omega, a.omega);
  EXPECT_EQ(b.sums, a.sums);
  const EnergyReport ea = full.energy(), eb = partial.energy();
  EXPECT_EQ(eb.kinetic, ea.kinetic);
  EXPECT_EQ(eb.elastic, ea.elastic);
  // The dissipation totals are summed block by block of kPairBlock list entries, and the
  // apart pairs a list holds move the blocks' borders: the same terms, grouped otherwise,
  // so the totals may differ in their last bits (nothing else reads them).
  EXPECT_NEAR(eb.dissipated_normal, ea.dissipated_normal, 1e-13 * std::abs(ea.dissipated_normal));
  EXPECT_NEAR(eb.dissipated_friction, ea.dissipated_friction, 1e-13 * std::abs(ea.dissipated_friction));
  EXPECT_EQ(partial.lastForces().contacts, full.lastForces().contacts);
  EXPECT_EQ(touchingPairs(partial.neighbours().bodyPairs()), touchingPairs(full.neighbours().bodyPairs()));
  EXPECT_EQ(touchingPairs(partial.neighbours().smallWallPairs()),
            touchingPairs(full.neighbours().smallWallPairs()));
}

void compareRuns(double friction, int threads) {
  const auto full = makeBed(friction, false, threads);
  const auto partial = makeBed(friction, true, threads);
  for (int round = 0; round < 6; ++round) {
    for (int k = 0; k < 300; ++k) {
      full->step();
      partial->step();
    }
    expectSameRun(*full, *partial);
  }
  EXPECT_EQ(full->pairThreads(), threads);  // the threads asked for are the threads that ran
  EXPECT_EQ(partial->pairThreads(), threads);
  const NeighbourStats& f = full->neighbours().stats();
  const NeighbourStats& p = partial->neighbours().stats();
  EXPECT_EQ(f.partial_builds, 0);
  EXPECT_GT(f.small_builds, 5);
  // Partial builds were done (the impact's wave moves many grains of this stiff packing, so
  // full ones too); the rule C < skin / 8 held throughout.
  EXPECT_GT(p.partial_builds, 5);
  EXPECT_GT(p.small_builds, 1);
  EXPECT_LT(partial->neighbours().carriedDrift(), NeighbourSearch::kMoverShare * partial->neighbours().skin());
}

TEST(PartialBuild, SameBitsAsFullBuildsWithFriction) { compareRuns(0.5, 1); }
TEST(PartialBuild, SameBitsAsFullBuildsWithoutFriction) { compareRuns(0.0, 1); }
TEST(PartialBuild, SameBitsAsFullBuildsOnTwoThreads) {
  CRATER_NEEDS_OPENMP();
  compareRuns(0.5, 2);
}

void expectSameList(const PairList& a, const PairList& b) {
  EXPECT_EQ(b.i, a.i);
  EXPECT_EQ(b.j, a.j);
  EXPECT_EQ(b.gamma, a.gamma);
  EXPECT_EQ(b.xi, a.xi);
  EXPECT_EQ(b.touching, a.touching);
}

TEST(PartialBuild, TwoThreadsBuildTheSameListsAsOne) {
  CRATER_NEEDS_OPENMP();
  // The threaded partial build (movers found by chunks, the list merged in pieces) gives
  // the one thread's lists entry for entry, apart pairs included.
  const auto one = makeBed(0.5, true, 1);
  const auto two = makeBed(0.5, true, 2);
  // Long enough for the merge to be split between the threads (kThreadedMergeMin, 4,096).
  ASSERT_GT(one->neighbours().bodyPairs().size(), 4096u);
  for (int round = 0; round < 4; ++round) {
    for (int k = 0; k < 400; ++k) {
      one->step();
      two->step();
    }
    const NeighbourSearch& a = one->neighbours();
    const NeighbourSearch& b = two->neighbours();
    expectSameList(a.bodyPairs(), b.bodyPairs());
    expectSameList(a.smallWallPairs(), b.smallWallPairs());
  }
  EXPECT_EQ(two->pairThreads(), 2);  // an OpenMP team of two stepped it
  EXPECT_GT(two->neighbours().stats().partial_builds, 5);
  EXPECT_EQ(two->neighbours().stats().partial_builds, one->neighbours().stats().partial_builds);
}

TEST(PartialBuild, ContinuesTheSameAfterACheckpoint) {
  // The carried drift C travels with the state: a restored world rebuilds when the
  // original does, and stays the same bits.
  const auto original = makeBed(0.5, true, 1);
  for (int k = 0; k < 700; ++k) original->step();
  ASSERT_GT(original->neighbours().stats().partial_builds, 0);
  World copy(original->config());
  copy.restore(original->exportState());
  EXPECT_EQ(copy.neighbours().carriedDrift(), original->neighbours().carriedDrift());
  for (int k = 0; k < 500; ++k) {
    original->step();
    copy.step();
  }
  EXPECT_EQ(copy.stateHash(), original->stateHash());
  EXPECT_EQ(copy.neighbours().stats().partial_builds, original->neighbours().stats().partial_builds);
  EXPECT_EQ(copy.neighbours().stats().small_builds, original->neighbours().stats().small_builds);
}

}  // namespace
}  // namespace crater
