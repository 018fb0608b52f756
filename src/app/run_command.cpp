// crater run SCENE.yaml [--out DIR] [--set KEY=VALUE]... [--threads N] [--quiet]
// crater run --resume RUN_DIR [--threads N] [--quiet]
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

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

constexpr const char* kRunHelp = R"(crater run SCENE.yaml [--out DIR] [--set KEY=VALUE]... [--threads N] [--quiet]
crater run --resume RUN_DIR [--threads N] [--quiet]

Simulates the scene and writes the run folder (default runs/<scene name>): scene.yaml
(as run), summary.json, trajectory.csv, energy.csv, final_state.csv, states/, and the
frames/ and movie.mp4 the scene asks for. Progress (simulated time, steps/s, ETA) goes
to stderr unless --quiet.

A run writes RUN_DIR/checkpoint.bin at its start, every output.checkpoint.interval of
simulated time and output.checkpoint.wall_interval of wall time (default 300 s), and on
Ctrl-C or SIGTERM (after finishing the step; the outputs so far are closed and playable,
summary.json says status: interrupted, exit 130). `--resume RUN_DIR` continues from it:
the result is bit-identical to a run never stopped (same state hash, tables, states and
frames; the movie holds the same frames). A run that is done removes its checkpoint.

--threads N steps the world on N threads (default 1). The results are bit-identical for
any N (same state hash and outputs), so it is not a scene key and a run may be resumed
with another N.

exit codes: 0 done, 2 bad input, 3 numerical failure (blow-up, overlap), 130 interrupted
)";

std::atomic<bool> g_interrupted{false};

extern "C" void onSignal(int) { g_interrupted.store(true); }

bool runIsDone(const std::filesystem::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  if (!in) return false;
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return summary.is_object() && summary.value("status", "") == "done";
}

int parseThreads(const std::optional<std::string>& text) {
  if (!text) return 1;
  std::size_t used = 0;
  int threads = 0;
  try {
    threads = std::stoi(*text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text->size() || threads < 1 || threads > 1024) {
    throw InputError("--threads " + *text + ": give a whole number of threads from 1 to 1024");
  }
  return threads;
}

}  // namespace

int runCommand(int argc, char** argv) {
  const CommandLine line = parseCommandLine(argc, argv, 2, {"--out", "--threads"}, {"--quiet", "--resume", "--help"});
  if (line.has("--help")) {
    std::fputs(kRunHelp, stdout);
    return 0;
  }
  if (line.positional.size() != 1) {
    throw InputError("crater run takes one scene file, or --resume RUN_DIR (see crater run --help)");
  }
  const std::filesystem::path given = line.positional[0];
  const bool resume_dir = line.has("--resume") && std::filesystem::is_directory(given);
  if (resume_dir && (!line.sets.empty() || line.value("--out"))) {
    throw InputError("--resume " + given.string() + ": a run continues with its own scene.yaml and "
                     "folder; --set and --out are not allowed");
  }
  const SceneDef scene = readScene(resume_dir ? given / "scene.yaml" : given, line.sets);
  RunOptions options;
  options.out_dir = resume_dir ? given : std::filesystem::path(line.value("--out").value_or("runs/" + scene.name));
  options.resolved_scene_yaml = writeScene(scene);
  options.quiet = line.has("--quiet");
  options.resume = line.has("--resume");
  options.threads = parseThreads(line.value("--threads"));
  if (options.resume && !std::filesystem::exists(options.out_dir / "checkpoint.bin") &&
      runIsDone(options.out_dir)) {
    if (!options.quiet) std::printf("crater: %s is already done; nothing to resume\n", options.out_dir.c_str());
    return 0;
  }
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
  if (result.exit_code == 2) {
    std::fprintf(stderr, "crater: error: %s\n", result.message.c_str());
  } else if (result.exit_code == 3) {
    std::fprintf(stderr, "crater: numerical failure: %s\n", result.message.c_str());
  } else if (result.exit_code == 130) {
    std::fprintf(stderr, "crater: interrupted; outputs so far are in %s\n", options.out_dir.c_str());
  } else if (!options.quiet) {
    std::printf("crater: %s done -> %s (summary.json)\n", scene.name.c_str(), options.out_dir.c_str());
  }
  return result.exit_code;
}

}  // namespace crater
