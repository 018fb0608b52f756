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
#include "scene/scene_def.hpp"

namespace crater {

struct RunOptions {
  std::filesystem::path out_dir;            ///< the run folder
  std::filesystem::path bed_cache_dir;      ///< empty: defaultBedCacheDir()
  std::string resolved_scene_yaml;          ///< written as scene.yaml
  bool quiet = false;
  std::vector<std::unique_ptr<SnapshotSink>> sinks;  ///< frames, movie, live view
  std::function<bool()> interrupted;        ///< polled every step (SIGINT, SIGTERM)
};

struct RunResult {
  std::string status;     ///< "done", "failed", "interrupted"
  int exit_code = 0;      ///< 0, 3, 130 (INTERFACES.md)
  std::string message;    ///< why it failed
  std::uint64_t state_hash = 0;
};

/// Builds the world a scene describes, bed included, at t = 0 (not started).
/// `bed_info` receives the bed's figures for the summary (JSON text), if given.
struct SceneWorld {
  std::unique_ptr<World> world;
  std::vector<std::uint32_t> projectile_ids;
  double surface_y = 0.0;          ///< free surface near the first projectile [m] (NaN: none)
  std::string bed_json;            ///< the bed's figures, a JSON object, or "null"
};
/// `interrupted` is polled while the bed settles; when it answers true, Interrupted is thrown.
SceneWorld buildSceneWorld(const SceneDef& scene, const std::filesystem::path& bed_cache_dir,
                           bool quiet, const std::function<bool()>& interrupted = {});

/// Runs the scene into options.out_dir. Bad input throws InputError before anything is
/// written; a blow-up or an interruption returns its status after writing the summary
/// and every output recorded so far.
RunResult runSimulation(const SceneDef& scene, RunOptions& options);

}  // namespace crater
