// Micro-benchmarks of the core: one full step, the force loop alone and the neighbour
// build, on a hexagonal packing of N 1.5 mm disks under gravity (no bed preparation).
// Figures are particle-steps per second (items/s). The step runs on 1 and 2 threads
// (stepBench/N/threads, wall-clock time): the same bits either way, so the ratio of the two
// is the speed-up.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/restitution_model.hpp"
#include "core/world.hpp"

namespace crater {
namespace {

WorldConfig benchConfig(double width, int threads = 1) {
  WorldConfig c;
  c.threads = threads;
  c.body_law.kn = 2.5e6;
  c.body_law.kt = 2.0 / 7.0 * 2.5e6;
  c.body_law.mu = 0.5;
  c.body_law.zeta = dampingRatioForRestitution(0.5);
  c.wall_law = c.body_law;
  c.walls.width = width;
  c.walls.height = 10.0;
  c.walls.present = {true, true, true, false};
  return c;
}

// N disks in rows of 160 (a 0.24 m box), touching neighbours: the contact density of a bed.
World hexBed(std::int64_t n, int threads = 1) {
  const double r = 0.75e-3;
  const int per_row = 160;
  World world(benchConfig(per_row * 2 * r + r, threads));
  for (std::int64_t k = 0; k < n; ++k) {
    const auto row = k / per_row, col = k % per_row;
    world.add({.x = r + 2 * r * static_cast<double>(col) + (row % 2 ? r : 0.0),
               .y = r + std::sqrt(3.0) * r * static_cast<double>(row), .radius = r});
  }
  world.start();
  return world;
}

void stepBench(benchmark::State& state) {
  World world = hexBed(state.range(0), static_cast<int>(state.range(1)));
  for (auto _ : state) world.step();
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(stepBench)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{4000, 16000, 64000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void neighbourBuildBench(benchmark::State& state) {
  World world = hexBed(state.range(0));
  NeighbourSearch search;
  for (auto _ : state) {
    search.start(world.particles(), world.config().walls, world.config().body_law,
                 world.config().wall_law, NeighbourSettings{});
    benchmark::DoNotOptimize(search.bodyPairs().size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(neighbourBuildBench)->Arg(16000)->Unit(benchmark::kMillisecond);

void forceLoopBench(benchmark::State& state) {
  World world = hexBed(state.range(0));
  Particles p = world.particles();
  NeighbourSearch search;
  search.start(p, world.config().walls, world.config().body_law, world.config().wall_law,
               NeighbourSettings{});
  for (auto _ : state) {
    ForceStats stats;
    addPairForces(p, search.bodyPairs(), world.config().body_law, world.dt(), stats);
    benchmark::DoNotOptimize(stats.contacts);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(forceLoopBench)->Arg(16000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace crater

BENCHMARK_MAIN();
