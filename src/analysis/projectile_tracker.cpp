#include "analysis/projectile_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace crater {

ProjectileTracker::ProjectileTracker(double radius, double surface_y, double stop_speed,
                                     double stop_hold)
    : radius_(radius), stop_speed_(stop_speed), stop_hold_(stop_hold) {
  outcome_.surface_y = surface_y;
}

void ProjectileTracker::observe(double t, double x, double y, double vx, double vy, bool touching) {
  if (outcome_.stopped) return;
  const double speed = std::hypot(vx, vy);
  if (!outcome_.impacted) {
    if (!touching) return;
    outcome_.impacted = true;
    outcome_.impact_time = t;
    outcome_.impact_x = x;
    outcome_.impact_speed = speed;
  }
  if (std::isfinite(outcome_.surface_y)) {
    outcome_.max_depth = std::max(outcome_.max_depth, outcome_.surface_y - (y - radius_));
  }
  if (speed < stop_speed_) {
    if (slow_since_ < 0.0) slow_since_ = t;
    if (t - slow_since_ >= stop_hold_) {
      outcome_.stopped = true;
      outcome_.stop_time = slow_since_;
    }
  } else {
    slow_since_ = -1.0;
  }
}

ProjectileOutcome ProjectileTracker::finish(double t_end, double x, double y) const {
  ProjectileOutcome o = outcome_;
  if (std::isfinite(o.surface_y)) o.final_depth = o.surface_y - (y - radius_);
  if (o.impacted) o.final_x_offset = x - o.impact_x;
  if (!o.stopped) o.stop_time = t_end;
  return o;
}

}  // namespace crater
