// Follows one projectile through an impact: the impact point, the depth below the free
// surface (positive downward, of its lowest point: surface_y - (y - R)), and the stop.
#pragma once

#include <limits>

namespace crater {

struct ProjectileOutcome {
  bool impacted = false;
  double impact_time = std::numeric_limits<double>::quiet_NaN();  ///< first contact [s]
  double impact_x = std::numeric_limits<double>::quiet_NaN();     ///< x at first contact [m]
  double impact_speed = std::numeric_limits<double>::quiet_NaN(); ///< speed then [m/s]
  double surface_y = std::numeric_limits<double>::quiet_NaN();    ///< bed surface before impact [m]
  double max_depth = 0.0;          ///< deepest point reached [m]
  double final_depth = 0.0;        ///< depth at the end of the run [m]
  double final_x_offset = 0.0;     ///< x at the end minus impact_x, + to the right [m]
  bool stopped = false;            ///< came to rest before the end
  double stop_time = std::numeric_limits<double>::quiet_NaN();    ///< [s]; the end time if not stopped
};

/// What the tracker has seen so far (checkpoints).
struct TrackerState {
  ProjectileOutcome outcome;
  double slow_since = -1.0;  ///< [s]; < 0 while moving
};

class ProjectileTracker {
 public:
  /// surface_y [m]; at rest when the speed stays below stop_speed [m/s] for stop_hold [s].
  ProjectileTracker(double radius, double surface_y, double stop_speed, double stop_hold);

  /// Called every step: time, centre, velocity, and whether it touches anything.
  void observe(double t, double x, double y, double vx, double vy, bool touching);
  /// True once the projectile has been at rest for stop_hold after impact.
  bool atRest() const { return outcome_.stopped; }
  TrackerState state() const { return {outcome_, slow_since_}; }
  void restore(const TrackerState& s) {
    outcome_ = s.outcome;
    slow_since_ = s.slow_since;
  }
  /// Closes the record at the end time.
  ProjectileOutcome finish(double t_end, double x, double y) const;

 private:
  double radius_, stop_speed_, stop_hold_;
  double slow_since_ = -1.0;
  ProjectileOutcome outcome_;
};

}  // namespace crater
