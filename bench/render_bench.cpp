// Renderer throughput at 1920x1080 for 16k, 50k and 200k disks in a random packing: frames
// per second for render + read-back, render + read-back + PNG, and render + H.264 encode
// (the "fps" counter). Run: render_bench [--benchmark_filter=...]. Figures go in the issue's
// closing note; this is a benchmark, not a timed test.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/snapshot.hpp"
#include "random_packing.hpp"
#include "render/image.hpp"
#include "render/movie_writer.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"

namespace crater {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

RenderSettings hd(bool chains = false) {
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.force_chains = chains;
  return settings;
}

void reportFps(benchmark::State& state, double frames_per_iteration) {
  state.counters["fps"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * frames_per_iteration, benchmark::Counter::kIsRate);
}

void renderReadBack(benchmark::State& state) {
  const Snapshot scene = randomPacking(static_cast<int>(state.range(0)));
  Renderer renderer(hd());
  Image image;
  renderer.render(scene, image);  // context, shaders and buffers before timing
  for (auto _ : state) {
    renderer.render(scene, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  reportFps(state, 1.0);
}

void renderReadBackPng(benchmark::State& state) {
  const Snapshot scene = randomPacking(static_cast<int>(state.range(0)));
  const auto path = std::filesystem::temp_directory_path() / "crater_render_bench.png";
  Renderer renderer(hd());
  Image image;
  renderer.render(scene, image);
  for (auto _ : state) {
    renderer.render(scene, image);
    writePng(path, image);
  }
  std::filesystem::remove(path);
  reportFps(state, 1.0);
}

// Each iteration encodes a whole 30-frame movie, finish() included, so frames held in x264's
// look-ahead are paid for.
void renderEncode(benchmark::State& state) {
  constexpr int kFrames = 30;
  Snapshot scene = randomPacking(static_cast<int>(state.range(0)));
  const auto path = std::filesystem::temp_directory_path() / "crater_render_bench.mp4";
  Renderer renderer(hd());
  Image image;
  renderer.render(scene, image);
  for (auto _ : state) {
    MovieWriter movie(path, {kWidth, kHeight, 30.0});
    for (int k = 0; k < kFrames; ++k) {
      scene.time += 1e-4;  // the time stamp changes, as in a run
      renderer.render(scene, image);
      movie.addFrame(image);
    }
    movie.finish();
  }
  std::filesystem::remove(path);
  reportFps(state, kFrames);
}

void renderChainsPhotoelastic(benchmark::State& state) {
  const Snapshot scene = randomPacking(static_cast<int>(state.range(0)));
  RenderSettings settings = hd(state.range(1) == 0);
  if (state.range(1) == 1) settings.colour = "photoelastic";
  Renderer renderer(settings);
  Image image;
  renderer.render(scene, image);
  for (auto _ : state) renderer.render(scene, image);
  reportFps(state, 1.0);
}

BENCHMARK(renderReadBack)->Arg(16000)->Arg(50000)->Arg(200000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(renderReadBackPng)->Arg(16000)->Arg(50000)->Arg(200000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(renderEncode)->Arg(16000)->Arg(50000)->Arg(200000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
// Variants at 16k: with force chains (0), photoelastic (1).
BENCHMARK(renderChainsPhotoelastic)->Args({16000, 0})->Args({16000, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace crater

BENCHMARK_MAIN();
