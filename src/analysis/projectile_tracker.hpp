// Follows one projectile through an impact: the impact point, the depth below the free
// surface (positive downward, of its lowest point: depth = surface_y - (y - R)), the depth
// at fixed times after impact, and the rest, by speed or by depth.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

namespace crater {

/// When the projectile counts as at rest after impact: either criterion that holds first.
struct RestCriteria {
  double stop_speed = 0.05;       ///< speed below this [m/s] ...
  double stop_hold = 2.0e-3;      ///< ... for this long [s]
  /// Depth within stop_depth_change * D of its value at the start of a window [-];
  /// 0 turns the depth criterion off.
  double stop_depth_change = 0.0;
  double stop_depth_window = 5.0e-3;  ///< ... for this long [s]
};

/// Which criterion ended the motion.
enum class StopCriterion : std::uint8_t { kNone = 0, kSpeed = 1, kDepth = 2 };

/// "none", "speed" or "depth" (summary.json projectile.stop_criterion).
const char* stopCriterionName(StopCriterion criterion);

/// The times after first contact at which the depth is recorded [s] (projectile.depth_at).
inline constexpr std::array<double, 5> kDepthTimes{1.0e-3, 2.0e-3, 5.0e-3, 10.0e-3, 20.0e-3};

struct ProjectileOutcome {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool impacted = false;
  double impact_time = kNaN;       ///< first contact [s]
  double impact_x = kNaN;          ///< x at first contact [m]
  double impact_speed = kNaN;      ///< speed then [m/s]
  double surface_y = kNaN;         ///< bed surface before impact [m]
  double max_depth = 0.0;          ///< deepest point reached [m]
  double final_depth = 0.0;        ///< depth at the end of the run [m]
  double final_x_offset = 0.0;     ///< x at the end minus impact_x, + to the right [m]
  bool stopped = false;            ///< came to rest before the end
  StopCriterion stop_criterion = StopCriterion::kNone;
  double stop_time = kNaN;         ///< start of the rest window [s]; the end time if not stopped
  /// Depth at impact_time + kDepthTimes[i], interpolated linearly between the two steps
  /// around it [m]; NaN where the run did not get that far.
  std::array<double, kDepthTimes.size()> depth_at{kNaN, kNaN, kNaN, kNaN, kNaN};
  double rest_depth = kNaN;        ///< depth when a criterion was met [m]; NaN if never
};

/// What the tracker has seen so far (checkpoints).
struct TrackerState {
  ProjectileOutcome outcome;
  double slow_since = -1.0;        ///< [s]; < 0 while moving
  double still_since = -1.0;       ///< start of the depth window [s]; < 0 before impact
  double still_depth = 0.0;        ///< depth at still_since [m]
  double last_time = -1.0;         ///< previous observation after impact [s]; < 0 before
  double last_depth = 0.0;         ///< depth then [m]
};

class ProjectileTracker {
 public:
  /// surface_y [m] (NaN: no bed, no depths); diameter D [m].
  ProjectileTracker(double diameter, double surface_y, const RestCriteria& rest);

  /// Called every step: time, centre, velocity, and whether it touches anything.
  void observe(double t, double x, double y, double vx, double vy, bool touching);
  /// True once a rest criterion has been met after impact.
  bool atRest() const { return state_.outcome.stopped; }
  const TrackerState& state() const { return state_; }
  void restore(const TrackerState& s) { state_ = s; }
  /// Closes the record at the end time.
  ProjectileOutcome finish(double t_end, double x, double y) const;

 private:
  bool slowForLong(double t, double speed);
  bool stillForLong(double t, double depth);
  void recordFixedTimes(double t, double depth);

  double diameter_;
  RestCriteria rest_;
  TrackerState state_;
};

}  // namespace crater
