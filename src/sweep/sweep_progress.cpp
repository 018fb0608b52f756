#include "sweep/sweep_progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "run/scene_check.hpp"

namespace crater {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long>(std::lround(seconds));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lds", s);
  }
  return text;
}

double timeLeft(double elapsed_s, double done, double total) {
  if (!(done > 0.0)) return NAN;
  return elapsed_s * std::max(0.0, total - done) / done;
}

double plannedWork(const SceneDef& scene) {
  // A given bed's figures need its file read: once per run before any starts is too dear
  // for a large packing, so such a sweep's ETA counts runs.
  if (scene.bed.present && !scene.bed.file.empty()) return 0.0;
  try {
    const SceneCheck check = checkSceneFigures(scene);
    return static_cast<double>(check.bodies) * check.steps;
  } catch (const std::exception&) {
    return 0.0;  // the run itself will say what is wrong
  }
}

SweepProgress::SweepProgress(std::string prefix, std::size_t total, std::size_t skipped, bool quiet)
    : prefix_(std::move(prefix)), total_(total), done_(skipped), skipped_(skipped), quiet_(quiet), start_(std::chrono::steady_clock::now()) {}

void SweepProgress::note(const std::string& text) {
  if (quiet_) return;
  const std::lock_guard lock(mutex_);
  std::fprintf(stderr, "%s: %s\n", prefix_.c_str(), text.c_str());
}

void SweepProgress::startRuns(double work) {
  const std::lock_guard lock(mutex_);
  start_ = std::chrono::steady_clock::now();
  work_ = std::isfinite(work) && work > 0.0 ? work : 0.0;
}

void SweepProgress::started() {
  const std::lock_guard lock(mutex_);
  ++running_;
}

void SweepProgress::finished(const std::string& name, const std::string& status, double wall_s,
                             double work) {
  const std::lock_guard lock(mutex_);
  --running_;
  if (status == "interrupted") {
    ++interrupted_;  // still to do: the next sweep continues it
  } else {
    ++done_;
    work_done_ += work;
    if (status != "done") ++failed_;
  }
  if (quiet_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const auto ran = static_cast<double>(done_ - skipped_);
  const double eta = work_ > 0.0 ? timeLeft(elapsed, work_done_, work_)
                                 : timeLeft(elapsed, ran, static_cast<double>(total_ - skipped_));
  const std::string stopped = interrupted_ > 0 ? ", " + std::to_string(interrupted_) + " interrupted" : "";
  std::fprintf(stderr, "%s: %zu/%zu runs done (%zu skipped, %zu failed%s), %zu running, %s of runs, ETA %s"
               " | %s %s in %s\n",
               prefix_.c_str(), done_, total_, skipped_, failed_, stopped.c_str(), running_,
               formatDuration(elapsed).c_str(), formatDuration(eta).c_str(), name.c_str(),
               status.c_str(), formatDuration(wall_s).c_str());
}

}  // namespace crater
