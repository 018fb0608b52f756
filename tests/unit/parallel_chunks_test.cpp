// forEachRangeShared: every piece of every range is handed out exactly once, with its own
// slot, whatever the borders and the team, also when one thread is slow and the others
// take the pieces left at the end of its range (no more than its last 1/kStealShare);
// and each range's thread meets its own pieces in order, up the range or (descending)
// down it.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

#include "core/parallel_chunks.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace crater {
namespace {

struct Seen {
  std::vector<std::atomic<int>> item_calls, slot_calls;
  std::vector<std::size_t> slot_begin;
  Seen(std::size_t items, std::size_t slots) : item_calls(items), slot_calls(slots), slot_begin(slots, 0) {}
};

void expectEachOnce(const std::vector<std::size_t>& borders, std::size_t chunk, bool slow_first,
                    bool descending = false) {
  SCOPED_TRACE(testing::Message() << borders.size() - 1 << " ranges, chunk " << chunk
                                  << (slow_first ? ", the first range's thread slow" : "")
                                  << (descending ? ", descending" : ""));
  const std::size_t slots = rangeChunkCount(borders, chunk);
  Seen seen(borders.back(), slots);
  std::atomic<int> stolen{0};
  // The pieces each range's own thread took from it, in the order it took them.
  const std::size_t ranges = borders.size() - 1;
  std::vector<std::vector<std::size_t>> own(ranges);
  std::mutex own_lock;
  forEachRangeShared(borders, chunk, [&](std::size_t begin, std::size_t end, std::size_t slot) {
    ASSERT_LT(slot, slots);
    ASSERT_LE(end - begin, chunk);
    ASSERT_LT(begin, end);
    seen.slot_calls[slot].fetch_add(1);
    seen.slot_begin[slot] = begin;
    for (std::size_t k = begin; k < end; ++k) seen.item_calls[k].fetch_add(1);
#ifdef _OPENMP
    const bool mine = begin >= borders[static_cast<std::size_t>(omp_get_thread_num())] &&
                      begin < borders[static_cast<std::size_t>(omp_get_thread_num()) + 1];
    if (!mine) {
      stolen.fetch_add(1);
      // Taken from the end of the owner's walk, within its last 1/kStealShare.
      std::size_t t = 0;
      while (begin >= borders[t + 1]) ++t;
      const std::size_t count = chunkCount(borders[t + 1] - borders[t], chunk);
      const std::size_t index = (begin - borders[t]) / chunk;
      const std::size_t walked = descending ? count - 1 - index : index;
      EXPECT_GE(walked, count - std::max<std::size_t>(1, count / kStealShare)) << "range " << t;
    }
    if (mine && omp_get_num_threads() == static_cast<int>(ranges)) {
      const std::lock_guard<std::mutex> hold(own_lock);
      own[static_cast<std::size_t>(omp_get_thread_num())].push_back(begin);
    }
    if (slow_first && omp_get_thread_num() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
#else
    const std::lock_guard<std::mutex> hold(own_lock);
    for (std::size_t t = 0; t < ranges; ++t) {
      if (begin >= borders[t] && begin < borders[t + 1]) own[t].push_back(begin);
    }
#endif
  }, descending);
  for (std::size_t t = 0; t < ranges; ++t) {
    for (std::size_t k = 1; k < own[t].size(); ++k) {
      if (descending) {
        EXPECT_GT(own[t][k - 1], own[t][k]) << "range " << t;
      } else {
        EXPECT_LT(own[t][k - 1], own[t][k]) << "range " << t;
      }
    }
    // The owner starts at the range's end (descending) or its start.
    if (!own[t].empty() && borders[t + 1] > borders[t]) {
      const std::size_t last = borders[t] + (borders[t + 1] - borders[t] - 1) / chunk * chunk;
      EXPECT_EQ(own[t].front(), descending ? last : borders[t]) << "range " << t;
    }
  }
  for (std::size_t k = 0; k < borders.back(); ++k) ASSERT_EQ(seen.item_calls[k].load(), 1) << "item " << k;
  for (std::size_t s = 0; s < slots; ++s) ASSERT_EQ(seen.slot_calls[s].load(), 1) << "slot " << s;
  // Slots number the pieces in order: range by range, each from its start.
  for (std::size_t s = 1; s < slots; ++s) EXPECT_LT(seen.slot_begin[s - 1], seen.slot_begin[s]);
#ifdef _OPENMP
  // With the first range's thread slowed down, the others take some of its pieces.
  if (slow_first && omp_get_max_threads() >= 2 && borders[1] >= 8 * chunk) {
    EXPECT_GT(stolen.load(), 0);
  }
#endif
}

TEST(ForEachRangeShared, EveryPieceOnceWhateverTheBordersAndTheTeam) {
  expectEachOnce({0, 1000}, 64, false);
  expectEachOnce({0, 10, 5000}, 64, false);
  expectEachOnce({0, 4990, 5000}, 64, false);
  expectEachOnce({0, 1, 2}, 1, false);
  expectEachOnce({0, 700, 1400, 3000}, 100, false);
  expectEachOnce({0, 2048, 4096}, 1024, false);
  expectEachOnce({0, 1000}, 64, false, true);
  expectEachOnce({0, 10, 5000}, 64, false, true);
  expectEachOnce({0, 700, 1400, 3000}, 100, false, true);
}

TEST(ForEachRangeShared, TheOthersTakeTheEndOfASlowRange) {
  expectEachOnce({0, 2000, 2100}, 50, true);
  expectEachOnce({0, 3000, 3100, 3200}, 50, true);
  expectEachOnce({0, 2000, 2100}, 50, true, true);
}

}  // namespace
}  // namespace crater
