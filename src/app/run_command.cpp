// crater run SCENE.yaml [--out DIR] [--set KEY=VALUE]... [--quiet]
#include <atomic>
#include <csignal>
#include <cstdio>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "run/simulation.hpp"
#include "scene/scene_reader.hpp"
#ifdef CRATER_HAVE_RENDER
#include "render/media_sink.hpp"
#endif

namespace crater {
namespace {

constexpr const char* kRunHelp = R"(crater run SCENE.yaml [--out DIR] [--set KEY=VALUE]... [--quiet]

Simulates the scene and writes the run folder (default runs/<scene name>): scene.yaml
(as run), summary.json, trajectory.csv, energy.csv, final_state.csv, states/, and the
frames/ and movie.mp4 the scene asks for. Progress (simulated time, steps/s, ETA) goes
to stderr unless --quiet.

exit codes: 0 done, 2 bad input, 3 numerical failure (blow-up, overlap), 130 interrupted
)";

std::atomic<bool> g_interrupted{false};

extern "C" void onSignal(int) { g_interrupted.store(true); }

}  // namespace

int runCommand(int argc, char** argv) {
  const CommandLine line = parseCommandLine(argc, argv, 2, {"--out"}, {"--quiet", "--resume", "--help"});
  if (line.has("--help")) {
    std::fputs(kRunHelp, stdout);
    return 0;
  }
  if (line.positional.size() != 1) throw InputError("crater run takes one scene file (see crater run --help)");
  if (line.has("--resume")) {
    throw InputError("--resume: checkpoints are not implemented in this version yet");
  }
  const SceneDef scene = readScene(line.positional[0], line.sets);
  RunOptions options;
  options.out_dir = line.value("--out").value_or("runs/" + scene.name);
  options.resolved_scene_yaml = writeScene(scene);
  options.quiet = line.has("--quiet");
  options.interrupted = [] { return g_interrupted.load(std::memory_order_relaxed); };
  if (scene.output.frames.present || scene.output.movie.present) {
#ifdef CRATER_HAVE_RENDER
    if (auto sink = makeMediaSink(scene.output, options.out_dir)) options.sinks.push_back(std::move(sink));
#else
    throw InputError("output.frames / output.movie: this crater was built without the renderer");
#endif
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const RunResult result = runSimulation(scene, options);
  if (result.exit_code == 3) {
    std::fprintf(stderr, "crater: numerical failure: %s\n", result.message.c_str());
  } else if (result.exit_code == 130) {
    std::fprintf(stderr, "crater: interrupted; outputs so far are in %s\n", options.out_dir.c_str());
  } else if (!options.quiet) {
    std::printf("crater: %s done -> %s (summary.json)\n", scene.name.c_str(), options.out_dir.c_str());
  }
  return result.exit_code;
}

}  // namespace crater
