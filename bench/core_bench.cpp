// Micro-benchmarks of the core: one full step, the force loop alone, the neighbour build and
// a rebuild after part of the bed moved (partial or full), on a hexagonal packing of N 1.5 mm disks under gravity (no bed preparation).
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

// A rebuild when 2 % of the grains (a block near the middle, as around a projectile) have
// moved 0.6 of the skin and the rest have not: partial builds (/1) against full ones (/0).
// Each iteration moves the block back or forth again, so each update rebuilds.
void rebuildBench(benchmark::State& state) {
  const World world = hexBed(state.range(0));
  Particles p = world.particles();
  NeighbourSettings settings;
  settings.partial_builds = state.range(1) != 0;
  NeighbourSearch search;
  search.start(p, world.config().walls, world.config().body_law, world.config().wall_law, settings);
  const double step = 0.6 * search.skin();
  const std::size_t first = p.size() / 2, movers = p.size() / 50;
  double sign = 1.0;
  for (auto _ : state) {
    for (std::size_t k = first; k < first + movers; ++k) p.x[k] += sign * step;
    sign = -sign;
    search.update(p);
    benchmark::DoNotOptimize(search.bodyPairs().size());
  }
  if (search.stats().smallGeneration() < state.iterations()) state.SkipWithError("an update did not rebuild");
  if (settings.partial_builds && search.stats().small_builds > 1) state.SkipWithError("a full build was taken");
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(rebuildBench)->ArgNames({"N", "partial"})->ArgsProduct({{16000}, {0, 1}})->Unit(benchmark::kMillisecond);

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
