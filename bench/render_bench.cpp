// Renderer throughput at 1920x1080 for 16k, 50k and 200k disks in a random packing: frames
// per second for render + read-back, render + read-back + PNG, and render + H.264 encode
// (the "fps" counter). Run: render_bench [--benchmark_filter=...]. Figures go in the issue's
// closing note; this is a benchmark, not a timed test.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/snapshot.hpp"
#include "render/image.hpp"
#include "render/movie_writer.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"

namespace crater {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

// n grains (diameters 1.2..1.8 mm) on a jittered triangular lattice in a box of the
// reference scene's proportions (0.24 x 0.5 m at 16k grains), a projectile on top, and a
// contact with an exponentially distributed normal force to each lattice neighbour, so force
// colours and chains have something to show.
Snapshot randomPacking(int n, unsigned seed = 1) {
  Snapshot s;
  const double spacing = 1.9e-3;  // lattice pitch [m], above the largest diameter
  const double width = 0.24 * std::sqrt(n / 16000.0);
  const int per_row = static_cast<int>(width / spacing) - 1;
  const int rows = (n + per_row - 1) / per_row;
  s.box_width = width;
  s.box_height = std::max(2.08 * width, rows * spacing * 0.866 + 0.05);
  s.wall_left = s.wall_right = s.wall_bottom = true;
  s.thickness = 1.5e-3;
  s.kn = 2.5e6;
  s.time = 3.2e-3;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.04e-3, 0.04e-3), diameter(1.2e-3, 1.8e-3);
  std::exponential_distribution<float> force(1.0f / 0.02f);  // mean 0.02 N
  auto add = [&](double x, double y, double r, BodyKind kind) {
    s.id.push_back(static_cast<std::uint32_t>(s.x.size()));
    s.kind.push_back(kind);
    s.x.push_back(x);
    s.y.push_back(y);
    s.vx.push_back(static_cast<float>(jitter(random) * 1e4));
    s.vy.push_back(static_cast<float>(jitter(random) * 1e4));
    s.omega.push_back(0.0f);
    s.angle.push_back(0.0f);
    s.radius.push_back(static_cast<float>(r));
    s.contact_force.push_back(0.0f);
  };
  for (int k = 0; k < n; ++k) {
    const int row = k / per_row, col = k % per_row;
    const double x = spacing * (col + 1.0 + 0.5 * (row % 2)) + jitter(random);
    const double y = spacing * (0.6 + 0.866 * row) + jitter(random);
    add(x, y, diameter(random) / 2, BodyKind::kGrain);
  }
  auto contact = [&](int i, int j) {
    const float f = force(random);
    s.contacts.push_back({i, j, f, 0.0f});
    s.contact_force[static_cast<std::size_t>(i)] += f;
    if (j >= 0) s.contact_force[static_cast<std::size_t>(j)] += f;
  };
  for (int k = 0; k < n; ++k) {
    const int row = k / per_row, col = k % per_row;
    if (col + 1 < per_row && k + 1 < n) contact(k, k + 1);
    const int up = k + per_row;
    if (up < n) contact(k, up);
    const int diagonal = row % 2 == 0 ? up - 1 : up + 1;
    if (diagonal < n && diagonal >= (row + 1) * per_row && diagonal < (row + 2) * per_row) {
      contact(k, diagonal);
    }
    if (row == 0) contact(k, -3);
  }
  add(width / 2, spacing * (1.0 + 0.866 * rows) + 6e-3, 6e-3, BodyKind::kProjectile);
  return s;
}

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
