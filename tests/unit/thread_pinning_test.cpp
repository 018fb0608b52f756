#include "bench/thread_pinning.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#if defined(__linux__)
#include <sched.h>
#endif

#include "core/parallel_chunks.hpp"

namespace crater {
namespace {

#if defined(__linux__)
TEST(ThreadPinning, AllowedCpusAreTheProcessAffinityInOrder) {
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof(set), &set), 0);
  const std::vector<int> cpus = allowedCpus();
  ASSERT_EQ(static_cast<int>(cpus.size()), CPU_COUNT(&set));
  for (std::size_t k = 0; k < cpus.size(); ++k) {
    EXPECT_TRUE(CPU_ISSET(cpus[k], &set)) << cpus[k];
    if (k > 0) {
      EXPECT_LT(cpus[k - 1], cpus[k]);
    }
  }
}

TEST(ThreadPinning, EveryLaterTeamKeepsEachThreadOnItsCpu) {
  const std::vector<int> before = allowedCpus();
  ASSERT_FALSE(before.empty());
  // Whatever happens below, the threads of this test program may run anywhere again after.
  struct Unpin {
    std::vector<int> cpus;
    ~Unpin() { bindTeam(3, {cpus}); }
  } unpin{before};

  const std::vector<int> chosen = pinTeamToCpus(2);
  ASSERT_EQ(chosen.size(), 2u);
  for (std::size_t t = 0; t < 2; ++t) EXPECT_EQ(chosen[t], before[t % before.size()]);
  // The engine's later teams (here a team of the threaded loops' helper, then new teams of
  // two and of one) run each thread where it was bound.
  std::vector<std::vector<int>> seen_by_chunk(2);
  forEachChunk(2, 2, 1, [&](std::size_t, std::size_t, std::size_t c) {
    seen_by_chunk[c] = allowedCpus();  // one chunk a thread: where that thread may run
  });
#ifdef _OPENMP
  const std::vector<std::vector<int>> two = teamCpus(2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], std::vector<int>{chosen[0]});
  EXPECT_EQ(two[1], std::vector<int>{chosen[1]});
#endif
  const std::vector<std::vector<int>> one = teamCpus(1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], std::vector<int>{chosen[0]}) << "the one-thread case runs where thread 0 of two does";
  for (const std::vector<int>& cpus : seen_by_chunk) {
    ASSERT_EQ(cpus.size(), 1u);
    EXPECT_TRUE(cpus[0] == chosen[0] || cpus[0] == chosen[1]) << cpus[0];
  }

  // Unbinding restores the process's whole set on every thread.
  ASSERT_TRUE(bindTeam(2, {before}));
  for (const std::vector<int>& cpus : teamCpus(2)) {
    if (!cpus.empty()) {
      EXPECT_EQ(cpus, before);
    }
  }
}
#endif

TEST(ThreadPinning, RefusesNoCpuToRunOn) {
  EXPECT_FALSE(bindTeam(2, {}));
  EXPECT_FALSE(bindTeam(2, {{}}));
  EXPECT_FALSE(bindTeam(1, {{-1}}));
}

}  // namespace
}  // namespace crater
