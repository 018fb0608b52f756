#include "sweep/sweep_progress.hpp"

#include <cmath>
#include <cstdio>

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

SweepProgress::SweepProgress(std::string prefix, std::size_t total, std::size_t skipped, bool quiet)
    : prefix_(std::move(prefix)), total_(total), done_(skipped), skipped_(skipped), quiet_(quiet), start_(std::chrono::steady_clock::now()) {}

void SweepProgress::note(const std::string& text) {
  if (quiet_) return;
  const std::lock_guard lock(mutex_);
  std::fprintf(stderr, "%s: %s\n", prefix_.c_str(), text.c_str());
}

void SweepProgress::startRuns() {
  const std::lock_guard lock(mutex_);
  start_ = std::chrono::steady_clock::now();
}

void SweepProgress::started() {
  const std::lock_guard lock(mutex_);
  ++running_;
}

void SweepProgress::finished(const std::string& name, const std::string& status, double wall_s) {
  const std::lock_guard lock(mutex_);
  --running_;
  ++done_;
  if (status != "done") ++failed_;
  if (quiet_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t ran = done_ - skipped_;
  // Runs end at a rate of ran/elapsed with every job busy; the rest go at the same rate.
  const double eta = ran > 0 ? elapsed / static_cast<double>(ran) * static_cast<double>(total_ - done_) : NAN;
  std::fprintf(stderr, "%s: %zu/%zu runs done (%zu skipped, %zu failed), %zu running, %s of runs, ETA %s"
               " | %s %s in %s\n",
               prefix_.c_str(), done_, total_, skipped_, failed_, running_,
               formatDuration(elapsed).c_str(), formatDuration(eta).c_str(), name.c_str(),
               status.c_str(), formatDuration(wall_s).c_str());
}

}  // namespace crater
