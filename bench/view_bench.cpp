// crater view: how long a frame request takes for a 16k-disk state at 1280x720 (the issue's
// target: under 100 ms), end to end (HTTP request to 127.0.0.1, state from the cache, draw,
// read-back, PNG encode, HTTP reply), and its parts: drawing alone, PNG encoding alone, and
// decoding a stored state (what a request for a state not yet cached adds).
// Run: view_bench [--benchmark_filter=...]. A benchmark, not a timed test.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "io/state_store.hpp"
#include "random_packing.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"
#include "view/frame_request.hpp"
#include "view/frame_service.hpp"
#include "view/run_reader.hpp"
#include "view/view_api.hpp"
#include "view/view_server.hpp"
// Last: <resolv.h>, which httplib includes, defines _res, a name Eigen uses.
#include <httplib.h>

namespace crater {
namespace {

constexpr int kDisks = 16000;

/// A run folder of two stored 16k-disk states (different seeds) in the temp directory.
std::filesystem::path benchRun() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / "crater_view_bench";
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d / "states");
    writeState(statePath(d, 0), randomPacking(kDisks, 1));
    writeState(statePath(d, 1), randomPacking(kDisks, 2));
    return d;
  }();
  return dir;
}

/// The viewer's server on a free port, in this process, for the whole benchmark run.
struct LocalServer {
  RunReader run{benchRun()};
  FrameService frames{run};
  ViewApi api{run, frames, nullptr};
  ViewServer server{api};
  int port = server.bind("127.0.0.1", 0);
  std::thread thread{[this] { server.serve(); }};
  ~LocalServer() {
    server.stop();
    thread.join();
  }
};

LocalServer& localServer() {
  static LocalServer server;
  return server;
}

/// GET /api/frame, arg 0: 0 whole box, 1 zoomed window, 2 with force chains;
/// arg 1: 0 the same state each time, 1 alternating two states (both stay cached).
void frameRequest(benchmark::State& state) {
  LocalServer& local = localServer();
  httplib::Client client("127.0.0.1", local.port);
  client.set_keep_alive(true);  // as the browser does
  std::string query = "width=1280&height=720";
  if (state.range(0) == 1) query += "&window=0.08,0.01,0.16,0.055";
  if (state.range(0) == 2) query += "&chains=1";
  auto get = [&](int index) {
    const auto res = client.Get("/api/frame?state=" + std::to_string(index) + "&" + query);
    if (!res || res->status != 200) {
      state.SkipWithError("frame request failed");
      return std::size_t{0};
    }
    return res->body.size();
  };
  get(0);  // GL context, shaders, buffers and the state's decoding before timing
  get(1);
  std::size_t bytes = 0;
  int k = 0;
  for (auto _ : state) bytes = get(state.range(1) == 1 ? (k++ % 2) : 0);
  state.counters["png_kB"] = static_cast<double>(bytes) / 1e3;
}

void drawOnly(benchmark::State& state) {
  const Snapshot s = randomPacking(kDisks, 1);
  FrameRequest request;
  request.width = 1280;
  request.height = 720;
  Renderer renderer(frameSettings(request));
  Image image;
  renderer.render(s, image);
  for (auto _ : state) {
    renderer.render(s, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}

void pngOnly(benchmark::State& state) {
  const Snapshot s = randomPacking(kDisks, 1);
  FrameRequest request;
  request.width = 1280;
  request.height = 720;
  Renderer renderer(frameSettings(request));
  const Image image = renderer.render(s);
  for (auto _ : state) benchmark::DoNotOptimize(encodePng(image).size());
}

void decodeState(benchmark::State& state) {
  const auto path = statePath(benchRun(), 0);
  for (auto _ : state) benchmark::DoNotOptimize(readState(path).size());
}

BENCHMARK(frameRequest)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({2, 0})
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(drawOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(pngOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(decodeState)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace crater

BENCHMARK_MAIN();
