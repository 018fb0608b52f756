#include "run/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace crater {

Progress::Progress(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

bool Progress::due() {
  if (quiet_ || (++calls_ & 255u) != 0) return false;
  const auto now = std::chrono::steady_clock::now();
  // Start after 2 s (short runs stay quiet), then every second (every 10 s off a terminal).
  const double since_start = std::chrono::duration<double>(now - start_).count();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_start < 2.0 || since_last < (tty_ ? 1.0 : 10.0)) return false;
  last_ = now;
  return true;
}

void Progress::update(double t, double t_end, std::int64_t steps) {
  const auto before = last_;
  if (!due()) return;
  const double elapsed = std::chrono::duration<double>(last_ - start_).count();
  const double window = std::chrono::duration<double>(last_ - before).count();
  const double rate = window > 0 ? static_cast<double>(steps - last_steps_) / window : 0.0;
  last_steps_ = steps;
  const double fraction = t_end > 0 ? t / t_end : 0.0;
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "%s%s: t = %.4g / %.4g s (%4.1f%%), %.3g steps/s, ETA %.0f s%s",
               tty_ ? "\r" : "", label_.c_str(), t, t_end, 100.0 * fraction, rate, eta,
               tty_ ? "   " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void Progress::note(const std::string& text) {
  if (!due()) return;
  std::fprintf(stderr, "%s%s: %s%s", tty_ ? "\r" : "", label_.c_str(), text.c_str(), tty_ ? "   " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void Progress::done() {
  if (printed_ && tty_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace crater
