// Progress on the terminal for long work: simulated time, steps per second and the time
// left, at most once a second, on stderr. Silent with --quiet.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace crater {

class Progress {
 public:
  Progress(std::string label, bool quiet);
  /// Reports simulated time t of t_end [s] after `steps` steps; cheap to call every step
  /// (it looks at the clock every 256 calls).
  void update(double t, double t_end, std::int64_t steps);
  /// A free-form status line (bed preparation), rate-limited like update().
  void note(const std::string& text);
  /// Ends the line if one was printed.
  void done();

 private:
  bool due();
  std::string label_;
  bool quiet_;
  bool tty_;
  bool printed_ = false;
  std::uint32_t calls_ = 0;
  std::chrono::steady_clock::time_point start_, last_;
  std::int64_t last_steps_ = 0;
};

}  // namespace crater
