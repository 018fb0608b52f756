// One run of a scene, start to finish: prepare (or load) the bed, place the bodies and
// the projectile, step the world to the end time or the projectile's stop, and write
// the run folder. Used by `crater run`, and by the sweeps and the viewer.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/snapshot_sink.hpp"
#include "core/world.hpp"
#include "run/scene_world.hpp"
#include "scene/scene_def.hpp"

namespace crater {

struct RunOptions {
  std::filesystem::path out_dir;            ///< the run folder
  std::filesystem::path bed_cache_dir;      ///< empty: defaultBedCacheDir()
  std::string resolved_scene_yaml;          ///< written as scene.yaml
  bool quiet = false;
  std::vector<std::unique_ptr<SnapshotSink>> sinks;  ///< frames, movie, live view
  std::function<bool()> interrupted;        ///< polled every step (SIGINT, SIGTERM)
  /// Continue from out_dir/checkpoint.bin (InputError if there is none, or it belongs to
  /// another scene than resolved_scene_yaml).
  bool resume = false;
  int threads = 1;  ///< of the step loop (WorldConfig::threads); any number, the same results
};

struct RunResult {
  std::string status;     ///< "done", "failed", "interrupted"
  int exit_code = 0;      ///< 0, 2 (outputs could not be written), 3, 130 (INTERFACES.md)
  std::string message;    ///< why it failed
  std::uint64_t state_hash = 0;
};

/// Runs the scene into options.out_dir. Bad input throws InputError before anything is
/// written; a blow-up or an interruption returns its status after writing the summary
/// and every output recorded so far.
RunResult runSimulation(const SceneDef& scene, RunOptions& options);

}  // namespace crater
