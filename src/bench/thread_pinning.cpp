#include "bench/thread_pinning.hpp"

#include <algorithm>
#include <atomic>
#include <cstddef>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif
#ifdef _OPENMP
#include <omp.h>
#endif

namespace crater {
namespace {

/// Calls body(t) on thread t of a team of `threads` (on the calling thread alone without
/// OpenMP, which then has only thread 0).
template <class Body>
void onEachTeamThread(int threads, const Body& body) {
#ifdef _OPENMP
#pragma omp parallel num_threads(std::max(threads, 1))
  body(omp_get_thread_num());
#else
  (void)threads;
  body(0);
#endif
}

std::vector<int> callingThreadCpus() {
  std::vector<int> cpus;
#if defined(__linux__)
  cpu_set_t set;
  CPU_ZERO(&set);
  if (pthread_getaffinity_np(pthread_self(), sizeof(set), &set) != 0) return cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
  }
#endif
  return cpus;
}

bool bindCallingThread(const std::vector<int>& cpus) {
#if defined(__linux__)
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int cpu : cpus) {
    if (cpu < 0 || cpu >= CPU_SETSIZE) return false;
    CPU_SET(cpu, &set);
  }
  return !cpus.empty() && pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
#else
  (void)cpus;
  return false;
#endif
}

}  // namespace

std::vector<int> allowedCpus() { return callingThreadCpus(); }

bool bindTeam(int threads, const std::vector<std::vector<int>>& sets) {
  if (sets.empty()) return false;
  for (const std::vector<int>& s : sets) {
    if (s.empty()) return false;
  }
  std::atomic<bool> all_bound{true};
  onEachTeamThread(threads, [&](int t) {
    if (!bindCallingThread(sets[static_cast<std::size_t>(t) % sets.size()])) {
      all_bound.store(false, std::memory_order_relaxed);
    }
  });
  return all_bound.load();
}

std::vector<int> pinTeamToCpus(int threads) {
  const std::vector<int> cpus = allowedCpus();
  if (cpus.empty()) return {};
  std::vector<std::vector<int>> sets;
  std::vector<int> chosen;
  for (int t = 0; t < std::max(threads, 1); ++t) {
    chosen.push_back(cpus[static_cast<std::size_t>(t) % cpus.size()]);
    sets.push_back({chosen.back()});
  }
  if (!bindTeam(threads, sets)) {
    bindTeam(threads, {cpus});  // as it was: no thread left half bound
    return {};
  }
  return chosen;
}

std::vector<std::vector<int>> teamCpus(int threads) {
  std::vector<std::vector<int>> found(static_cast<std::size_t>(std::max(threads, 1)));
  onEachTeamThread(threads, [&](int t) { found[static_cast<std::size_t>(t)] = callingThreadCpus(); });
  return found;
}

}  // namespace crater
