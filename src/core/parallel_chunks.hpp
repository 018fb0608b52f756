// Parallel loops over fixed chunks of an index range: OpenMP when the build has it, a plain
// loop otherwise. The chunks depend on the range and the chunk size only, never on the
// number of threads, and every caller combines per-chunk results in chunk order (sums) or
// exactly (maxima, element-wise updates). That is what makes a run on N threads the same
// bits as the run on one.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace crater {

/// Bodies per chunk of the threaded passes over bodies (the drift, the displacement check,
/// the list builds).
constexpr std::size_t kBodyChunk = 1024;

/// Number of chunks of `chunk` items covering [0, n).
inline std::size_t chunkCount(std::size_t n, std::size_t chunk) { return (n + chunk - 1) / chunk; }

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

/// Calls body(borders[t], borders[t + 1], t) for every range t of `borders` (ascending,
/// borders.size() - 1 ranges), range t on thread t: a split chosen by the caller (the
/// threaded pair forces place theirs by the threads' speeds, and the pass over the bodies
/// follows it, so that each thread meets the bodies of its own pairs). `body` must not throw.
template <class Body>
void forEachRange(const std::vector<std::size_t>& borders, const Body& body) {
  const int team = static_cast<int>(borders.size()) - 1;
  if (team <= 1) {
    for (int t = 0; t < team; ++t) body(borders[0], borders[1], std::size_t{0});
    return;
  }
#ifdef _OPENMP
#pragma omp parallel for num_threads(team) schedule(static, 1)
#endif
  for (int t = 0; t < team; ++t) {
    const auto u = static_cast<std::size_t>(t);
    body(borders[u], borders[u + 1], u);
  }
}

}  // namespace crater
