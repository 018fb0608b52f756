// The files of a run folder (docs/run-folder.md): trajectory.csv and energy.csv streamed while
// the run goes (as .part files, moved into place when it ends), stored states, and
// final_state.csv, written whole at the end.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "core/world.hpp"
#include "io/atomic_file.hpp"

namespace crater {

/// Where the outputs stood at a checkpoint.
struct RunOutputsState {
  std::uint64_t trajectory_bytes = 0, energy_bytes = 0;
  std::int32_t states = 0;  ///< stored states written
};

class RunOutputs {
 public:
  /// `projectile_id`: the body whose trajectory is written, if any. With `resume_from`, the
  /// tables continue from where that checkpoint saw them (rows written after it are dropped).
  RunOutputs(const std::filesystem::path& run_dir, std::optional<std::uint32_t> projectile_id,
             bool store_states, const std::optional<RunOutputsState>& resume_from = std::nullopt);

  /// Puts every row so far on disk (fsync) and says where the outputs stand.
  RunOutputsState checkpoint();
  /// One output row (trajectory, energy) and a stored state, at the world's present time.
  void record(const World& world, const EnergyReport& energy, double relative_residual);
  /// Writes final_state.csv and moves the streamed tables into place. Safe to call once,
  /// also after a failure (every row written is a good one).
  void finish(const World& world);
  int statesWritten() const { return states_; }

 private:
  std::filesystem::path dir_;
  std::optional<std::uint32_t> projectile_;
  bool store_states_;
  std::unique_ptr<StreamedFile> trajectory_, energy_;
  int states_ = 0;
  int rows_since_flush_ = 0;
};

/// "grain", "projectile" or "body".
const char* kindName(BodyKind kind);

}  // namespace crater
