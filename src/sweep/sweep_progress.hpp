// The sweep's progress line on stderr: runs done of the total, running, failed, elapsed
// time and the time left (ETA from the mean wall time of the runs done in this session,
// with every job busy). One line per event, so logs of long sweeps stay readable.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace crater {

class SweepProgress {
 public:
  /// `prefix` is printed first ("sweep" or "sweep [rank 1/2]"); `total` counts this
  /// process's runs, `skipped` of them were complete already.
  SweepProgress(std::string prefix, std::size_t total, std::size_t skipped, bool quiet);

  void note(const std::string& text);  ///< a free line (bed preparation)
  /// The runs start now: the ETA is measured from here, not from the bed preparation.
  void startRuns();
  void started();
  /// A run ended; `ok` false for a failed run, `name` and `status` go on the line.
  void finished(const std::string& name, const std::string& status, double wall_s);

  std::size_t failed() const { return failed_; }

 private:
  std::string prefix_;
  std::size_t total_, done_, skipped_, running_ = 0, failed_ = 0;
  bool quiet_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

/// "1h02m", "4m10s", "12s".
std::string formatDuration(double seconds);

}  // namespace crater
