// How far apart the machine's first two CPUs are, for reading the two-thread figures in
// bench/RESULTS.md: the time a cache line takes to go from one to the other and
// back, and how fast each streams its own data alone and while the other streams too. Two
// cores that share a cache hand a line over in tens of nanoseconds; cores in different
// cache domains (or a VM's vCPUs placed there) take hundreds, which is what every body that
// both threads touch in a step costs. No project code: a reading of the machine only.
//
//   vcpu_probe [CPU_A CPU_B]   (default 0 1)
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

void pinTo(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (pthread_setaffinity_np(pthread_self(), sizeof set, &set) != 0) {
    std::fprintf(stderr, "vcpu_probe: cannot run on CPU %d\n", cpu);
    std::exit(2);
  }
}

// One line, two counters' worth of handing over: A writes an odd value, B answers with the
// next even one. Returns the mean round trip [ns].
double roundTripNs(int cpu_a, int cpu_b, int rounds) {
  alignas(64) std::atomic<int> flag{0};
  std::thread other([&] {
    pinTo(cpu_b);
    for (int k = 0; k < rounds; ++k) {
      while (flag.load(std::memory_order_acquire) != 2 * k + 1) {
      }
      flag.store(2 * k + 2, std::memory_order_release);
    }
  });
  pinTo(cpu_a);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < rounds; ++k) {
    flag.store(2 * k + 1, std::memory_order_release);
    while (flag.load(std::memory_order_acquire) != 2 * k + 2) {
    }
  }
  const auto stop = std::chrono::steady_clock::now();
  other.join();
  return std::chrono::duration<double, std::nano>(stop - start).count() / rounds;
}

// a = 0.999 a + b over `megabytes` of two arrays, `sweeps` times on `cpu`: 24 bytes moved an
// element (two read, one written). Returns GB/s.
double streamGBs(int cpu, std::size_t megabytes, int sweeps) {
  pinTo(cpu);
  const std::size_t n = megabytes * 1024 * 1024 / (2 * sizeof(double));
  std::vector<double> a(n, 1.0), b(n, 2.0);
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < sweeps; ++s) {
    for (std::size_t k = 0; k < n; ++k) a[k] = 0.999 * a[k] + b[k];
  }
  const auto stop = std::chrono::steady_clock::now();
  volatile double keep = a[n / 2];  // the loop's result is used
  (void)keep;
  const double seconds = std::chrono::duration<double>(stop - start).count();
  return 3.0 * sizeof(double) * static_cast<double>(n) * sweeps / seconds / 1e9;
}

}  // namespace

int main(int argc, char** argv) {
  const int cpu_a = argc > 2 ? std::atoi(argv[1]) : 0;
  const int cpu_b = argc > 2 ? std::atoi(argv[2]) : 1;
  roundTripNs(cpu_a, cpu_b, 10000);  // both CPUs awake
  std::printf("cache line from CPU %d to CPU %d and back: %.0f ns (mean of 200,000)\n", cpu_a, cpu_b,
              roundTripNs(cpu_a, cpu_b, 200000));
  for (std::size_t megabytes : {4, 16, 64}) {
    const int sweeps = static_cast<int>(2048 / megabytes);
    const double alone = streamGBs(cpu_a, megabytes, sweeps);
    double side_a = 0.0, side_b = 0.0;
    std::thread other([&] { side_b = streamGBs(cpu_b, megabytes, sweeps); });
    side_a = streamGBs(cpu_a, megabytes, sweeps);
    other.join();
    std::printf("streaming %2zu MB each: CPU %d alone %.1f GB/s; side by side %.1f and %.1f GB/s\n", megabytes,
                cpu_a, alone, side_a, side_b);
  }
  return 0;
}
