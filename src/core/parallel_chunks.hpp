// Parallel loops over fixed chunks of an index range: OpenMP when the build has it, a plain
// loop otherwise. The chunks depend on the range and the chunk size only, never on the
// number of threads, and every caller combines per-chunk results in chunk order (sums) or
// exactly (maxima, element-wise updates). That is what makes a run on N threads the same
// bits as the run on one.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace crater {

/// Bodies per chunk of the threaded passes over bodies (the drift, the displacement check,
/// the list builds).
constexpr std::size_t kBodyChunk = 1024;

/// Number of chunks of `chunk` items covering [0, n).
inline std::size_t chunkCount(std::size_t n, std::size_t chunk) { return (n + chunk - 1) / chunk; }

/// Runs work(me, got) on each worker me in [0, got) of a team of up to `team` workers:
/// OpenMP threads when the build has them and team > 1, else the caller alone (got = 1).
/// OpenMP may give fewer than asked (a thread limit): `work` then does the missing workers'
/// share too, and must not wait for a worker that may not exist. `work` must not throw.
template <class Work>
void runTeam(int team, const Work& work) {
#ifdef _OPENMP
  if (team > 1) {
#pragma omp parallel num_threads(team)
    work(omp_get_thread_num(), omp_get_num_threads());
    return;
  }
#endif
  (void)team;
  work(0, 1);
}

/// Calls body(begin, end, c) for every chunk c = [c chunk, min((c + 1) chunk, n)) of [0, n),
/// on up to `threads` threads, chunks in any order and each exactly once. Each thread takes
/// one contiguous run of chunks, the same every call, so the bodies and pairs a thread
/// touches stay in its own cache from one loop and one step to the next. `body` must not
/// throw.
template <class Body>
void forEachChunk(int threads, std::size_t n, std::size_t chunk, const Body& body) {
  const std::size_t chunks = chunkCount(n, chunk);
  // No team for a single chunk: a thread woken to find no work only costs a wake-up and a
  // barrier (on a loaded machine, a time slice).
  const int team = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), chunks));
  if (team <= 1) {
    for (std::size_t c = 0; c < chunks; ++c) body(c * chunk, std::min(n, (c + 1) * chunk), c);
    return;
  }
#ifdef _OPENMP
#pragma omp parallel for num_threads(team) schedule(static)
#endif
  for (std::size_t c = 0; c < chunks; ++c) body(c * chunk, std::min(n, (c + 1) * chunk), c);
}

/// The pieces [front, back) of a range that no thread has taken yet, in one atomic word
/// (front | back << 32): the range's owner takes them from the front, a thread done with its
/// own work from the back, and each piece goes to exactly one of them. Acquire-release, so
/// that what a thread wrote before it took a piece is seen by one that takes a later one.
struct alignas(64) RangeClaims {
  std::atomic<std::uint64_t> word{0};

  void reset(std::size_t front, std::size_t back) {
    word.store(std::uint64_t{front} | std::uint64_t{back} << 32, std::memory_order_relaxed);
  }
  /// The front piece into `c`; false once the front has met the back (then `c` is where they
  /// met: the pieces [c, back) went to the back).
  bool takeFront(std::size_t& c) {
    const std::uint64_t w = word.fetch_add(1, std::memory_order_acq_rel);
    c = static_cast<std::size_t>(w & 0xffffffffu);
    return c < static_cast<std::size_t>(w >> 32);
  }
  /// The back piece into `c`, unless the back has met the front or reached `floor`.
  bool takeBack(std::size_t& c, std::size_t floor = 0) {
    std::uint64_t w = word.load(std::memory_order_acquire);
    do {
      c = static_cast<std::size_t>(w >> 32);
      if (c <= std::max(floor, static_cast<std::size_t>(w & 0xffffffffu))) return false;
    } while (!word.compare_exchange_weak(w, w - (std::uint64_t{1} << 32), std::memory_order_acq_rel,
                                         std::memory_order_acquire));
    --c;
    return true;
  }
};

/// Pieces of at most `chunk` items that cover the ranges of `borders` (ascending,
/// borders.size() - 1 ranges), each range cut from its own start: forEachRangeShared's
/// slots are [0, rangeChunkCount).
inline std::size_t rangeChunkCount(const std::vector<std::size_t>& borders, std::size_t chunk) {
  std::size_t count = 0;
  for (std::size_t t = 0; t + 1 < borders.size(); ++t) count += chunkCount(borders[t + 1] - borders[t], chunk);
  return count;
}

/// forEachRangeShared's other threads take no more than 1/kStealShare of a range's pieces.
constexpr std::size_t kStealShare = 4;

/// Calls body(begin, end, slot) once for every piece of `chunk` items of the ranges of
/// `borders` (ascending, borders.size() - 1 ranges), slot in [0, rangeChunkCount(borders,
/// chunk)), for work that may run in any order and on any thread (each item's update its
/// own, the results combined exactly). Range t's thread takes its pieces from the range's
/// start, so that a split chosen by the caller holds (the threaded pair forces place theirs
/// by the threads' speeds, and the pass over the bodies follows it, so that each thread
/// meets the bodies of its own pairs). Once its range is done, a thread takes the pieces
/// left at the ends of the others, within their last 1/kStealShare: one slower in a step
/// no longer keeps the rest waiting.
/// `descending`: each range's thread takes its pieces from the range's end instead, and the
/// others from its start (the same pieces and slots, in the other order). `body` must not
/// throw.
template <class Body>
void forEachRangeShared(const std::vector<std::size_t>& borders, std::size_t chunk, const Body& body,
                        bool descending = false) {
  const std::size_t team = borders.size() - 1;
  // The first slot and the pieces of each range.
  std::vector<std::size_t> first(team + 1, 0);
  for (std::size_t t = 0; t < team; ++t) first[t + 1] = first[t] + chunkCount(borders[t + 1] - borders[t], chunk);
  auto piece = [&](std::size_t t, std::size_t c) {
    if (descending) c = first[t + 1] - first[t] - 1 - c;
    const std::size_t begin = borders[t] + c * chunk;
    body(begin, std::min(borders[t + 1], begin + chunk), first[t] + c);
  };
#ifdef _OPENMP
  if (team > 1) {
    // Others take only a range's last pieces, from its floor on: the owner does the pieces
    // before it without a claim (an atomic claim per piece would wait for the piece's many
    // stores to reach the cache).
    auto floor = [&](std::size_t t) {
      const std::size_t count = first[t + 1] - first[t];
      return count - std::min(count, std::max<std::size_t>(1, count / kStealShare));
    };
    const std::unique_ptr<RangeClaims[]> claims(new RangeClaims[team]);
    for (std::size_t t = 0; t < team; ++t) claims[t].reset(floor(t), first[t + 1] - first[t]);
#pragma omp parallel num_threads(static_cast<int>(team))
    {
      const auto got = static_cast<std::size_t>(omp_get_num_threads());
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      std::size_t c = 0;
      for (std::size_t t = me; t < team; t += got) {
        for (std::size_t own = 0; own < floor(t); ++own) piece(t, own);
        while (claims[t].takeFront(c)) piece(t, c);
      }
      for (std::size_t k = 1; k < team; ++k) {
        const std::size_t t = (me + k) % team;
        while (claims[t].takeBack(c, floor(t))) piece(t, c);
      }
    }
    return;
  }
#endif
  for (std::size_t t = 0; t < team; ++t) {
    for (std::size_t c = 0; c < first[t + 1] - first[t]; ++c) piece(t, c);
  }
}

}  // namespace crater
