// The cell-list/Verlet neighbour search against brute force: identical touching pairs, and
// every pair within the skin listed, on random polydisperse sets, including a body 20x
// larger than the grains, as the bodies move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "bed/random.hpp"
#include "core/neighbour_search.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

/// Every pair within distance r_i + r_j + skin, by brute force O(N^2), sorted by (i, j).
std::vector<std::uint64_t> bruteForcePairs(const Particles& p, double skin) {
  std::vector<std::uint64_t> keys;
  for (std::uint32_t a = 0; a < p.size(); ++a) {
    for (std::uint32_t b = a + 1; b < p.size(); ++b) {
      const double dx = p.x[b] - p.x[a];
      const double dy = p.y[b] - p.y[a];
      const double cut = p.radius[a] + p.radius[b] + skin;
      if (dx * dx + dy * dy < cut * cut) keys.push_back(PairList::key(a, b));
    }
  }
  return keys;
}

std::set<std::uint64_t> listed(const NeighbourSearch& search) {
  std::set<std::uint64_t> keys;
  for (const PairList* list : {&search.bodyPairs(), &search.largePairs()}) {
    for (std::size_t k = 0; k < list->size(); ++k) keys.insert(PairList::key(list->i[k], list->j[k]));
  }
  return keys;
}

Particles randomSet(Rng& rng, int count, double box, bool with_large) {
  Particles p;
  for (int k = 0; k < count; ++k) {
    BodySpec s;
    s.radius = rng.uniform(0.3e-3, 1.0e-3);
    s.x = rng.uniform(0, box);
    s.y = rng.uniform(0, box);
    p.add(s, 1e-3);
  }
  if (with_large) {
    BodySpec big;
    big.radius = 10e-3;
    big.x = box / 2;
    big.y = box / 2;
    big.kind = BodyKind::kProjectile;
    p.add(big, 1e-3);
  }
  return p;
}

void checkAgainstBruteForce(const Particles& p, const NeighbourSearch& search) {
  const std::set<std::uint64_t> fast = listed(search);
  // Every touching pair is listed...
  for (std::uint64_t key : bruteForcePairs(p, 0.0)) {
    ASSERT_TRUE(fast.count(key)) << "missed touching pair " << (key >> 32) << "-" << (key & 0xffffffff);
  }
  // ...and the lists hold nothing but pairs within their reach (no duplicates either).
  const auto within = bruteForcePairs(p, 2.0 * search.largeSkin() + 2.0 * search.skin());
  const std::set<std::uint64_t> reachable(within.begin(), within.end());
  std::size_t total = search.bodyPairs().size() + search.largePairs().size();
  EXPECT_EQ(total, fast.size()) << "a pair is listed twice";
  for (std::uint64_t key : fast) EXPECT_TRUE(reachable.count(key));
}

class NeighbourSearchTest : public ::testing::TestWithParam<bool> {};

TEST_P(NeighbourSearchTest, MatchesBruteForceAsBodiesMove) {
  Rng rng(42);
  Particles p = randomSet(rng, 1500, 0.05, GetParam());
  NeighbourSearch search;
  const ContactLaw law = test::makeLaw(0.5, 0.5);
  search.start(p, Walls{}, law, law, NeighbourSettings{});
  checkAgainstBruteForce(p, search);
  // Move bodies in small random steps; update() must keep the lists complete.
  for (int round = 0; round < 60; ++round) {
    for (std::size_t k = 0; k < p.size(); ++k) {
      const double step = p.kind[k] == BodyKind::kProjectile ? 0.2e-3 : 0.03e-3;
      p.x[k] += rng.uniform(-step, step);
      p.y[k] += rng.uniform(-step, step);
    }
    search.update(p);
    checkAgainstBruteForce(p, search);
  }
  EXPECT_GT(search.stats().small_builds, 1);
  if (GetParam()) {
    EXPECT_EQ(search.largeBodies().size(), 1u);
    EXPECT_GT(search.stats().large_builds, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutLargeBody, NeighbourSearchTest, ::testing::Bool());

// An impact's motion: 40 grains fly in straight lines (some out of the box, through the
// walls' reach) while the rest creep, so that most rebuilds are partial ones (only the
// movers searched again). The lists must stay complete, wall pairs included, and hold
// only pairs within reach.
TEST(NeighbourSearch, PartialBuildsKeepTheListsComplete) {
  Rng rng(7);
  const double box = 0.05;
  Particles p = randomSet(rng, 1500, box, true);
  const Walls walls = test::boxWalls(box, box, true, true, true, false);
  NeighbourSearch search;
  const ContactLaw law = test::makeLaw(0.5, 0.5);
  search.start(p, walls, law, law, NeighbourSettings{});
  std::vector<double> ux(p.size(), 0.0), uy(p.size(), 0.0);
  for (std::size_t k = 0; k < 40; ++k) {
    ux[k] = rng.uniform(-0.1e-3, 0.1e-3);
    uy[k] = rng.uniform(-0.1e-3, 0.1e-3);
  }
  for (int round = 0; round < 120; ++round) {
    for (std::size_t k = 0; k < p.size(); ++k) {
      p.x[k] += ux[k] + rng.uniform(-2e-6, 2e-6);
      p.y[k] += uy[k] + rng.uniform(-2e-6, 2e-6);
    }
    search.update(p);
    checkAgainstBruteForce(p, search);
    // Every body within reach of a wall has its wall pair.
    std::set<std::uint64_t> wall_keys;
    const PairList& w = search.smallWallPairs();
    for (std::size_t k = 0; k < w.size(); ++k) wall_keys.insert(PairList::key(w.i[k], w.j[k]));
    EXPECT_EQ(wall_keys.size(), w.size()) << "a wall pair is listed twice";
    for (std::uint32_t b = 0; b < p.size(); ++b) {
      if (p.kind[b] == BodyKind::kProjectile) continue;
      for (int side = 0; side < 3; ++side) {
        if (walls.distance(side, p.x[b], p.y[b]) < p.radius[b]) {
          ASSERT_TRUE(wall_keys.count(PairList::key(b, side))) << "missed wall contact of " << b;
        }
      }
    }
    EXPECT_LT(search.carriedDrift(), NeighbourSearch::kMoverShare * search.skin());
  }
  EXPECT_GT(search.stats().partial_builds, 2 * search.stats().small_builds);
}

// The partial builds merge into a second list and swap the two. Both have their room from
// the start, so a list that grows a little (here a few grains drift into the crowd) neither
// moves its arrays nor asks for memory while the run steps.
TEST(NeighbourSearch, PartialBuildsGrowIntoRoomGivenAtTheStart) {
  Rng rng(11);
  const double box = 0.05;
  Particles p = randomSet(rng, 1500, box, false);
  NeighbourSearch search;
  const ContactLaw law = test::makeLaw(0.5, 0.5);
  search.start(p, test::boxWalls(box, box, true, true, true, false), law, law, NeighbourSettings{});
  const std::size_t start_pairs = search.bodyPairs().size();
  const std::size_t buffer = search.mergeBufferBytes();
  EXPECT_GE(buffer, start_pairs * (2 * sizeof(std::uint32_t) + 2 * sizeof(double) + 1)) << "no room given";
  std::set<const std::uint32_t*> seen = {search.bodyPairs().i.data()};
  for (int round = 0; round < 60; ++round) {
    for (std::size_t k = 0; k < 30; ++k) {  // drift towards the middle
      p.x[k] += 0.02e-3 * (box / 2 > p.x[k] ? 1.0 : -1.0);
      p.y[k] += 0.02e-3 * (box / 2 > p.y[k] ? 1.0 : -1.0);
    }
    search.update(p);
    seen.insert(search.bodyPairs().i.data());
  }
  ASSERT_GT(search.stats().partial_builds, 10);
  EXPECT_EQ(search.stats().small_builds, 1);
  EXPECT_GT(search.bodyPairs().size(), start_pairs) << "the list was meant to grow";
  EXPECT_EQ(seen.size(), 2u) << "the two lists' arrays moved";
}

TEST(NeighbourSearch, HistoryOfTouchingPairsSurvivesRebuilds) {
  Particles p;
  p.add({.x = 0.0, .radius = 1e-3}, 1e-3);
  p.add({.x = 1.9e-3, .radius = 1e-3}, 1e-3);
  p.add({.x = 10e-3, .radius = 1e-3}, 1e-3);
  NeighbourSearch search;
  const ContactLaw law = test::makeLaw(0.5, 0.5);
  search.start(p, Walls{}, law, law, NeighbourSettings{});
  ASSERT_EQ(search.bodyPairs().size(), 1u);
  search.bodyPairs().xi[0] = 1.25e-6;
  // Move the third body far enough to force a rebuild; the touching pair keeps its history.
  p.x[2] += 5e-3;
  search.update(p);
  EXPECT_EQ(search.stats().smallGeneration(), 2);  // a partial build: one body moved
  ASSERT_EQ(search.bodyPairs().size(), 1u);
  EXPECT_EQ(search.bodyPairs().xi[0], 1.25e-6);
}

// The carried drift C of a partial build, in the one motion that needs it. Body b creeps
// away from m, less than a mover's share of the skin, while m moves half the skin: the
// partial build searches m again (not b) and finds them more than a skin apart. Then b
// turns back towards m and both close in: each is then less than half a skin from its
// reference, yet together they have closed more than a skin since the partial build. The
// rule 2 D + C < skin calls for a rebuild; 2 D < skin alone would miss their contact.
TEST(NeighbourSearch, CarriedDriftCatchesABodyThatTurnsBack) {
  const double r = 0.5e-3;
  Particles p;
  p.add({.x = 0.0, .y = 0.0, .radius = r}, 1e-3);  // b
  p.add({.x = 0.0, .y = 0.0, .radius = r}, 1e-3);  // m, placed half a skin up
  p.add({.x = -5e-3, .y = 0.0, .radius = r}, 1e-3);  // a bystander
  NeighbourSearch search;
  const ContactLaw law = test::makeLaw(0.5, 0.5);
  const double skin = 0.2 * r, mover = NeighbourSearch::kMoverShare * skin, eps = 1e-6;
  const double m_x = -(mover - eps) + 2.0 * r + skin + eps;  // skin + eps from b at the partial build
  p.x[1] = m_x;
  p.y[1] = 0.5 * skin + eps;
  search.start(p, Walls{}, law, law, NeighbourSettings{});
  ASSERT_EQ(search.skin(), skin);
  p.x[0] = -(mover - eps);  // b creeps away: not a mover
  p.y[1] = 0.0;             // m moves half a skin: a rebuild, in which only m is searched
  search.update(p);
  ASSERT_EQ(search.stats().partial_builds, 1);
  EXPECT_GT(search.carriedDrift(), mover - 2 * eps);
  checkAgainstBruteForce(p, search);
  p.x[0] = 0.5 * skin - eps;      // b turns back: half a skin from its reference, less eps
  p.x[1] = m_x - (0.5 * skin - eps);  // m closes in by as much
  ASSERT_LT(std::hypot(p.x[1] - p.x[0], p.y[1] - p.y[0]), 2.0 * r);  // they touch
  search.update(p);
  checkAgainstBruteForce(p, search);
}

// A grain a kilometre away stretches the grid's bounding box 50,000-fold. With cells of the
// cut-off (about 2 mm) that box would need some 4e6 cells, 16 MB; the grid widens its cells
// instead, keeping to its budget of 4 cells a small body (at least 1024). So it holds at most
// that many cell starts plus two indices a body (binned bodies and scratch), 4 bytes each:
// (max(1024, 4 N) + 1 + 2 N) 4 B = 12 kB for N = 500. The lists stay complete.
TEST(NeighbourSearch, FarFlungGrainCostsNoMemory) {
  Rng rng(3);
  const std::size_t n = 500;
  Particles p = randomSet(rng, static_cast<int>(n), 0.02, false);
  p.x[0] = 1.0e3;  // a grain a kilometre away
  NeighbourSearch search;
  const ContactLaw law = test::makeLaw(0.5, 0.5);
  search.start(p, Walls{}, law, law, NeighbourSettings{});
  checkAgainstBruteForce(p, search);
  const std::size_t budget = (std::max<std::size_t>(1024, 4 * n) + 1 + 2 * n) * sizeof(std::uint32_t);
  EXPECT_GT(search.gridBytes(), 0u);
  EXPECT_LE(search.gridBytes(), budget);
}

}  // namespace
}  // namespace crater
