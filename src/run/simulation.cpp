#include "run/simulation.hpp"

#include "core/errors.hpp"
#include "run/run_checkpoint.hpp"
#include "run/run_loop.hpp"

namespace crater {
namespace {

// With --resume, the checkpoint to continue from; refused when it is absent or belongs to
// another scene or another set of frame and movie outputs.
std::optional<RunCheckpoint> checkpointToResume(const RunOptions& options) {
  if (!options.resume) return std::nullopt;
  std::optional<RunCheckpoint> checkpoint = readCheckpoint(checkpointPath(options.out_dir));
  if (!checkpoint) {
    throw InputError(options.out_dir.string() + " holds no checkpoint.bin to resume from (a run "
                     "that finished removes it; start the run again instead)");
  }
  if (checkpoint->scene_yaml != options.resolved_scene_yaml) {
    throw InputError(checkpointPath(options.out_dir).string() +
                     " was written for another scene than the one given: resume with "
                     "`crater run --resume RUN_DIR`, which reads RUN_DIR/scene.yaml, and no --set");
  }
  if (checkpoint->sinks.size() != options.sinks.size()) {
    throw InputError(checkpointPath(options.out_dir).string() +
                     ": the checkpoint's frame and movie outputs do not match this build's");
  }
  return checkpoint;
}

}  // namespace

RunResult runSimulation(const SceneDef& scene, RunOptions& options) {
  const auto wall_start = RunLoop::Clock::now();
  RunLoop loop(scene, options, checkpointToResume(options), wall_start);
  return loop.run();
}

}  // namespace crater
