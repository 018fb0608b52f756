// A run's checkpoint: the world's whole state and where the run loop, the projectile
// tracker, the tables and the frame and movie sinks stood, so that `crater run --resume`
// continues bit for bit (same state hash, same tables, same frames) as if never stopped.
//
// One file, RUN_DIR/checkpoint.bin, framed (magic "CRCHKPT1", version, checksum) and
// written atomically (temporary file, fsync, rename): a failed or killed write leaves the
// previous checkpoint whole.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/projectile_tracker.hpp"
#include "core/world.hpp"
#include "core/world_state.hpp"
#include "run/run_outputs.hpp"

namespace crater {

/// The run loop's own book-keeping between steps.
struct RunLoopState {
  std::int64_t next_output = 1;       ///< index of the next table row / stored state
  std::int64_t next_checkpoint = 1;   ///< index of the next checkpoint of simulated time
  std::int64_t last_recorded_step = -1;
  double energy_scale = 0.0;          ///< largest energy moved through the system [J]
  double worst_residual = 0.0, last_residual = 0.0;  ///< relative [-]
  EnergyReport energy;                ///< at the latest row
  double wall_before_s = 0.0;         ///< wall time of earlier sessions of this run [s]
  double loop_wall_before_s = 0.0;    ///< of their stepping only [s]
  std::int32_t resumes = 0;           ///< how many times this run was resumed
};

struct RunCheckpoint {
  std::string scene_yaml;             ///< the resolved scene (scene.yaml) it belongs to
  WorldState world;
  std::vector<std::uint32_t> projectile_ids;
  double surface_y = 0.0;             ///< [m]; NaN when the scene has no bed
  std::string bed_json;               ///< the bed's figures for summary.json
  bool has_tracker = false;
  TrackerState tracker;
  RunOutputsState outputs;
  std::vector<std::string> sinks;     ///< each sink's checkpoint(), in the order of RunOptions::sinks
  RunLoopState loop;
};

std::filesystem::path checkpointPath(const std::filesystem::path& run_dir);

/// Writes atomically; throws std::runtime_error naming the file when it cannot (a full
/// disk), the previous checkpoint then left as it was.
void writeCheckpoint(const std::filesystem::path& path, const RunCheckpoint& checkpoint);

/// nullopt if there is no checkpoint file. InputError for a file that is not a checkpoint,
/// of another version, truncated or corrupt.
std::optional<RunCheckpoint> readCheckpoint(const std::filesystem::path& path);

}  // namespace crater
