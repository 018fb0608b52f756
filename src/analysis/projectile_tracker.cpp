#include "analysis/projectile_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace crater {

const char* stopCriterionName(StopCriterion criterion) {
  switch (criterion) {
    case StopCriterion::kSpeed: return "speed";
    case StopCriterion::kDepth: return "depth";
    default: return "none";
  }
}

ProjectileTracker::ProjectileTracker(double diameter, double surface_y, const RestCriteria& rest)
    : diameter_(diameter), rest_(rest) {
  state_.outcome.surface_y = surface_y;
}

void ProjectileTracker::observe(double t, double x, double y, double vx, double vy, bool touching) {
  ProjectileOutcome& o = state_.outcome;
  if (o.stopped) return;
  const double speed = std::hypot(vx, vy);
  if (!o.impacted) {
    if (!touching) return;
    o.impacted = true;
    o.impact_time = t;
    o.impact_x = x;
    o.impact_speed = speed;
  }
  const double depth = o.surface_y - (y - 0.5 * diameter_);  // NaN without a surface
  if (std::isfinite(depth)) {
    o.max_depth = std::max(o.max_depth, depth);
    recordFixedTimes(t, depth);
  }
  const bool by_speed = slowForLong(t, speed);
  const bool by_depth = std::isfinite(depth) && stillForLong(t, depth);
  if (by_speed || by_depth) {
    o.stopped = true;
    o.stop_criterion = by_speed ? StopCriterion::kSpeed : StopCriterion::kDepth;
    o.stop_time = by_speed ? state_.slow_since : state_.still_since;
    o.rest_depth = depth;
  }
  state_.last_time = t;
  state_.last_depth = depth;
}

// Speed below stop_speed since slow_since, for at least stop_hold.
bool ProjectileTracker::slowForLong(double t, double speed) {
  if (speed >= rest_.stop_speed) {
    state_.slow_since = -1.0;
    return false;
  }
  if (state_.slow_since < 0.0) state_.slow_since = t;
  return t - state_.slow_since >= rest_.stop_hold;
}

// |depth - still_depth| < stop_depth_change * D since still_since, for at least
// stop_depth_window; a step outside the band starts a new window at that step.
bool ProjectileTracker::stillForLong(double t, double depth) {
  if (rest_.stop_depth_change <= 0.0) return false;
  if (state_.still_since < 0.0 ||
      std::abs(depth - state_.still_depth) >= rest_.stop_depth_change * diameter_) {
    state_.still_since = t;
    state_.still_depth = depth;
  }
  return t - state_.still_since >= rest_.stop_depth_window;
}

// depth(t_i) = d0 + (d1 - d0) (t_i - t0) / (t1 - t0) for the step pair (t0, t1] that
// straddles t_i = impact_time + kDepthTimes[i].
void ProjectileTracker::recordFixedTimes(double t, double depth) {
  ProjectileOutcome& o = state_.outcome;
  for (std::size_t i = 0; i < kDepthTimes.size(); ++i) {
    if (!std::isnan(o.depth_at[i])) continue;
    const double target = o.impact_time + kDepthTimes[i];
    if (t < target) break;  // the times are increasing
    const double t0 = state_.last_time, d0 = state_.last_depth;
    o.depth_at[i] = (t0 >= 0.0 && t > t0 && std::isfinite(d0)) ? d0 + (depth - d0) * (target - t0) / (t - t0)
                                                                : depth;
  }
}

ProjectileOutcome ProjectileTracker::finish(double t_end, double x, double y) const {
  ProjectileOutcome o = state_.outcome;
  if (std::isfinite(o.surface_y)) o.final_depth = o.surface_y - (y - 0.5 * diameter_);
  if (o.impacted) o.final_x_offset = x - o.impact_x;
  if (!o.stopped) o.stop_time = t_end;
  return o;
}

}  // namespace crater
