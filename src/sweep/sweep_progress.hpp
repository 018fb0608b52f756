// The sweep's progress line on stderr: runs done of the total, running, failed, elapsed
// time and the time left. One line per event, so logs of long sweeps stay readable.
//
// The ETA weighs each run by its planned work, particle-steps to the time cap (bodies x
// ceil(end / dt), as `crater check` counts them), with every job busy: a sweep whose axes
// run from a 2,000-grain bed to an 18,000-grain one finishes its cheap runs first, and the
// mean wall time of those would promise a quarter of the time left. Runs that stop at rest
// before the cap end early in every group alike, so the ratio of work still holds.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

#include "scene/scene_def.hpp"

namespace crater {

class SweepProgress {
 public:
  /// `prefix` is printed first ("sweep" or "sweep [rank 1/2]"); `total` counts this
  /// process's runs, `skipped` of them were complete already.
  SweepProgress(std::string prefix, std::size_t total, std::size_t skipped, bool quiet);

  void note(const std::string& text);  ///< a free line (bed preparation)
  /// The runs start now: the ETA is measured from here, not from the bed preparation.
  /// `work`: the planned work of every run to do (plannedWork); 0 when some run's is not
  /// known, and the ETA then counts runs.
  void startRuns(double work = 0.0);
  void started();
  /// A run ended: "done", "interrupted" (stopped by a signal: it stays to do, neither done
  /// nor failed) or any other status (failed). `name`, `status` and `wall_s` go on the
  /// line, `work` is its planned work.
  void finished(const std::string& name, const std::string& status, double wall_s, double work = 0.0);

  std::size_t failed() const { return failed_; }
  std::size_t interrupted() const { return interrupted_; }
  /// Runs that started and ended in this sweep: done, failed or interrupted.
  std::size_t ran() const { return done_ - skipped_ + interrupted_; }

 private:
  std::string prefix_;
  std::size_t total_, done_, skipped_, running_ = 0, failed_ = 0, interrupted_ = 0;
  double work_ = 0.0, work_done_ = 0.0;
  bool quiet_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

/// "1h02m", "4m10s", "12s".
std::string formatDuration(double seconds);

/// The time left [s] when `done` of `total` units of work took `elapsed_s`, at the same
/// rate; NaN before any is done.
double timeLeft(double elapsed_s, double done, double total);

/// A run's planned work: its bodies times its steps to time.end (particle-steps); 0 if the
/// scene's figures cannot be had or its bed is read from a file (bed.file).
double plannedWork(const SceneDef& scene);

}  // namespace crater
