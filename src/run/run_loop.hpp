// The run loop of `crater run`, as named steps: start (the first row, frame and checkpoint,
// or the resumed state), then per step advance, observe the projectile, record a table row
// when one is due, feed the frame and movie sinks, stop at rest or on a signal, checkpoint
// when due; finish closes every output and writes summary.json.
#pragma once

#include <chrono>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "analysis/projectile_tracker.hpp"
#include "run/progress.hpp"
#include "run/run_checkpoint.hpp"
#include "run/run_outputs.hpp"
#include "run/scene_world.hpp"
#include "run/simulation.hpp"

namespace crater {

class RunLoop {
 public:
  using Clock = std::chrono::steady_clock;

  /// Builds the scene's world, or restores it from `resumed`, and opens the run folder.
  /// InputError (a step above the stability limit) comes before anything is written.
  RunLoop(const SceneDef& scene, RunOptions& options, std::optional<RunCheckpoint> resumed,
          Clock::time_point wall_start);

  /// Steps to the end time, the projectile's rest, a signal or a failure, then finishes.
  RunResult run();

 private:
  void start();
  /// One step and what follows it; false when the run stops before its end time.
  bool step();
  bool endTimeReached() const;
  bool stoppedAtRest() const;
  bool outputDue() const;
  void record();
  void observe();
  void feedSinks();
  void checkpointIfDue();
  void saveCheckpoint();
  void finish();
  void closeOutputs();
  /// Runs `close`; a failure to write turns a good or interrupted run into exit 2.
  template <class Close>
  void closing(Close&& close);
  void outputFailure(const std::exception& e);
  std::string keptCheckpoint() const;
  nlohmann::json summary(double loop_s) const;
  void discardResumeData();

  const SceneDef& scene_;
  RunOptions& options_;
  const Clock::time_point wall_start_;
  const bool resumed_;
  SceneWorld built_;
  World& world_;
  const StepChoice step_choice_;
  const std::optional<std::uint32_t> projectile_;  ///< the first projectile's id, if any
  RunOutputs outputs_;
  std::optional<ProjectileTracker> tracker_;
  RunLoopState loop_;
  const std::filesystem::path checkpoint_file_;
  const Clock::time_point loop_start_;
  Clock::time_point last_checkpoint_wall_;
  double checkpoint_time_;  ///< simulated time of the last checkpoint written [s]; NaN: none
  Progress progress_;
  RunResult result_{"done", 0, "", 0};
};

}  // namespace crater
