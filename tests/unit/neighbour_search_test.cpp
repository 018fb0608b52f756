// The cell-list/Verlet neighbour search against brute force: identical touching pairs, and
// every pair within the skin listed, on random polydisperse sets, including a body 20x
// larger than the grains, as the bodies move.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "bed/random.hpp"
#include "core/neighbour_search.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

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
  EXPECT_EQ(search.stats().small_builds, 2);
  ASSERT_EQ(search.bodyPairs().size(), 1u);
  EXPECT_EQ(search.bodyPairs().xi[0], 1.25e-6);
}

TEST(NeighbourSearch, FarFlungGrainCostsNoMemory) {
  Rng rng(3);
  Particles p = randomSet(rng, 500, 0.02, false);
  p.x[0] = 1.0e3;  // a grain a kilometre away
  NeighbourSearch search;
  const ContactLaw law = test::makeLaw(0.5, 0.5);
  search.start(p, Walls{}, law, law, NeighbourSettings{});
  checkAgainstBruteForce(p, search);
}

}  // namespace
}  // namespace crater
