// forEachRangeShared: every piece of every range is handed out exactly once, with its own
// slot, whatever the borders and the team, also when one thread is slow and the others
// take the pieces left at the end of its range.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstddef>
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

void expectEachOnce(const std::vector<std::size_t>& borders, std::size_t chunk, bool slow_first) {
  SCOPED_TRACE(testing::Message() << borders.size() - 1 << " ranges, chunk " << chunk
                                  << (slow_first ? ", the first range's thread slow" : ""));
  const std::size_t slots = rangeChunkCount(borders, chunk);
  Seen seen(borders.back(), slots);
  std::atomic<int> stolen{0};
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
    if (!mine) stolen.fetch_add(1);
    if (slow_first && omp_get_thread_num() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
#endif
  });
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
}

TEST(ForEachRangeShared, TheOthersTakeTheEndOfASlowRange) {
  expectEachOnce({0, 2000, 2100}, 50, true);
  expectEachOnce({0, 3000, 3100, 3200}, 50, true);
}

}  // namespace
}  // namespace crater
