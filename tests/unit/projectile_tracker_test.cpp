// ProjectileTracker on scripted trajectories with hand-computed answers: the depth-based
// rest criterion (a disk that rattles at constant depth stops by depth, never by speed; a
// creeping one does not stop), the speed criterion beside it, the depth at fixed times
// after impact (linear interpolation between steps), and the state a checkpoint keeps.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "analysis/projectile_tracker.hpp"
#include "run/run_checkpoint.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

constexpr double kD = 0.01;         // projectile diameter [m]
constexpr double kSurface = 0.1;    // free surface [m]

// The centre height that puts the lowest point `depth` below the surface.
double yAtDepth(double depth) { return kSurface - depth + 0.5 * kD; }

struct Sample {
  double depth, vx, vy;
  bool touching = true;
};

// Observes steps k = first..last at t = k dt, stopping once at rest.
void feed(ProjectileTracker& tracker, int first, int last, double dt,
          const std::function<Sample(int, double)>& at) {
  for (int k = first; k <= last && !tracker.atRest(); ++k) {
    const double t = k * dt;
    const Sample s = at(k, t);
    tracker.observe(t, 0.05, yAtDepth(s.depth), s.vx, s.vy, s.touching);
  }
}

RestCriteria depthAndSpeed() {
  RestCriteria r;
  r.stop_speed = 0.05;
  r.stop_hold = 2.0e-3;
  r.stop_depth_change = 0.01;  // 0.1 mm
  r.stop_depth_window = 5.0e-3;
  return r;
}

constexpr double kDt = 2.0e-4;  // larger than the band over the descent: 0.2 mm a step

// Impact at t = 0, down at 1 m/s to 5 mm at t = 5 ms (step 25), then still within
// +-1 um while rattling sideways: vx = 0.2 sin(2 pi k / 3) m/s, so the speed is 0 (below
// stop_speed) every third step and 0.17 m/s between: never slow for 2 ms.
Sample rattle(int k, double t) {
  const double sign = k % 2 == 0 ? 1.0 : -1.0;
  if (k <= 25) return {1.0 * t, 0.0, -1.0};
  return {5.0e-3 + sign * 1.0e-6, 0.2 * std::sin(2.0 * std::numbers::pi * k / 3.0), 0.0};
}

TEST(ProjectileTrackerRest, RattlingAtConstantDepthStopsByDepthNotBySpeed) {
  ProjectileTracker tracker(kD, kSurface, depthAndSpeed());
  feed(tracker, 0, 49, kDt, rattle);  // to t = 9.8 ms: 4.8 ms in the band
  EXPECT_FALSE(tracker.atRest());
  feed(tracker, 50, 400, kDt, rattle);
  ASSERT_TRUE(tracker.atRest());
  const ProjectileOutcome o = tracker.finish(51 * kDt, 0.05, yAtDepth(5.0e-3));
  EXPECT_EQ(o.stop_criterion, StopCriterion::kDepth);
  // The window opens at the first step in the band (t = 5 ms) and lasts 5 ms.
  EXPECT_NEAR(o.stop_time, 5.0e-3, 1e-12);
  EXPECT_NEAR(o.rest_depth, 5.0e-3, 1.0e-6 + 1e-12);
  EXPECT_STREQ(stopCriterionName(o.stop_criterion), "depth");
}

TEST(ProjectileTrackerRest, RattlingNeverStopsBySpeedAlone) {
  RestCriteria speed_only = depthAndSpeed();
  speed_only.stop_depth_change = 0.0;  // off
  ProjectileTracker tracker(kD, kSurface, speed_only);
  feed(tracker, 0, 400, kDt, rattle);  // 80 ms
  EXPECT_FALSE(tracker.atRest());
  const ProjectileOutcome o = tracker.finish(400 * kDt, 0.05, yAtDepth(5.0e-3));
  EXPECT_EQ(o.stop_criterion, StopCriterion::kNone);
  EXPECT_DOUBLE_EQ(o.stop_time, 400 * kDt);  // the end time
  EXPECT_TRUE(std::isnan(o.rest_depth));
}

// Creeping down at `rate` [m/s] from 5 mm after t = 5 ms, rattling sideways at 0.2 m/s.
std::function<Sample(int, double)> creep(double rate) {
  return [rate](int k, double t) {
    if (k <= 25) return rattle(k, t);
    return Sample{5.0e-3 + rate * (t - 5.0e-3), k % 2 == 0 ? 0.2 : -0.2, -rate};
  };
}

TEST(ProjectileTrackerRest, CreepingFasterThanTheBandDoesNotStop) {
  // 0.03 m/s: 0.1 mm (the band, 1 % of D) in 3.3 ms, less than the 5 ms window.
  ProjectileTracker tracker(kD, kSurface, depthAndSpeed());
  feed(tracker, 0, 500, kDt, creep(0.03));
  EXPECT_FALSE(tracker.atRest());
}

TEST(ProjectileTrackerRest, CreepingSlowerThanTheBandStopsAfterTheWindow) {
  // 0.015 m/s: 0.1 mm in 6.7 ms, so the window opened at 5 ms holds for its 5 ms.
  ProjectileTracker tracker(kD, kSurface, depthAndSpeed());
  feed(tracker, 0, 49, kDt, creep(0.015));
  EXPECT_FALSE(tracker.atRest());
  feed(tracker, 50, 51, kDt, creep(0.015));
  ASSERT_TRUE(tracker.atRest());
  const ProjectileOutcome o = tracker.finish(51 * kDt, 0.05, 0.0);
  EXPECT_EQ(o.stop_criterion, StopCriterion::kDepth);
  EXPECT_NEAR(o.stop_time, 5.0e-3, 1e-12);
}

TEST(ProjectileTrackerRest, SpeedCriterionStillStopsAStillDisk) {
  // Down at 1 m/s to 5 mm, then still: slow from t = 5.2 ms, at rest 2 ms later, before
  // the depth window (5 ms) closes.
  ProjectileTracker tracker(kD, kSurface, depthAndSpeed());
  feed(tracker, 0, 400, kDt, [](int k, double t) {
    return k <= 25 ? Sample{1.0 * t, 0.0, -1.0} : Sample{5.0e-3, 0.0, 0.0};
  });
  ASSERT_TRUE(tracker.atRest());
  const ProjectileOutcome o = tracker.finish(0.0, 0.05, 0.0);
  EXPECT_EQ(o.stop_criterion, StopCriterion::kSpeed);
  EXPECT_NEAR(o.stop_time, 26 * kDt, 1e-12);
  EXPECT_NEAR(o.rest_depth, 5.0e-3, 1e-12);
}

// Above the surface until step 1 (t = 0.3 ms), then down at 2 m/s to 10 mm at 5 ms after
// impact, then still; steps of 0.3 ms so that no recorded time falls on a step.
constexpr double kCoarseDt = 3.0e-4;
Sample dive(int k, double t) {
  if (k < 1) return {-1.0e-3, 0.0, -2.0, false};
  const double tau = t - kCoarseDt;
  return {std::min(2.0 * tau, 10.0e-3), 0.3, tau < 5.0e-3 ? -2.0 : 0.0};
}

TEST(ProjectileTrackerDepthAt, InterpolatesBetweenTheStepsAroundEachTime) {
  RestCriteria speed_only = depthAndSpeed();
  speed_only.stop_depth_change = 0.0;  // and the 0.3 m/s sideways drift is never slow
  ProjectileTracker tracker(kD, kSurface, speed_only);
  feed(tracker, 0, 50, kCoarseDt, dive);
  const ProjectileOutcome o = tracker.finish(50 * kCoarseDt, 0.05, yAtDepth(10.0e-3));
  // 2 m/s * 1 ms and 2 ms, exact on a line between steps.
  EXPECT_NEAR(o.depth_at[0], 2.0e-3, 1e-12);
  EXPECT_NEAR(o.depth_at[1], 4.0e-3, 1e-12);
  // 5 ms after impact lies between tau = 4.8 ms (9.6 mm) and 5.1 ms (10 mm, on the
  // plateau): 9.6 mm + 0.4 mm * 0.2 / 0.3.
  EXPECT_NEAR(o.depth_at[2], 9.6e-3 + 0.4e-3 * (0.2 / 0.3), 1e-12);
  EXPECT_NEAR(o.depth_at[3], 10.0e-3, 1e-12);
  EXPECT_TRUE(std::isnan(o.depth_at[4]));  // the run ends 14.7 ms after impact
  EXPECT_NEAR(o.impact_time, kCoarseDt, 1e-15);
  EXPECT_NEAR(o.max_depth, 10.0e-3, 1e-12);
}

TEST(ProjectileTrackerDepthAt, RecordsTheRestDepthAndNothingAfterTheStop) {
  ProjectileTracker tracker(kD, kSurface, depthAndSpeed());
  feed(tracker, 0, 200, kCoarseDt, [](int k, double t) {
    Sample s = dive(k, t);
    s.vx = 0.0;  // still on the plateau: slow from tau = 5.1 ms, at rest by speed 2 ms later
    return s;
  });
  ASSERT_TRUE(tracker.atRest());
  const ProjectileOutcome o = tracker.finish(0.0, 0.05, 0.0);
  EXPECT_EQ(o.stop_criterion, StopCriterion::kSpeed);
  EXPECT_NEAR(o.rest_depth, 10.0e-3, 1e-12);
  EXPECT_NEAR(o.depth_at[2], 9.6e-3 + 0.4e-3 * (0.2 / 0.3), 1e-12);
  // At rest at tau = 7.2 ms: the 10 and 20 ms depths were never reached.
  EXPECT_TRUE(std::isnan(o.depth_at[3]));
  EXPECT_TRUE(std::isnan(o.depth_at[4]));
}

TEST(ProjectileTrackerState, ACheckpointKeepsTheDepthWindowAndTheFixedTimes) {
  ProjectileTracker whole(kD, kSurface, depthAndSpeed());
  feed(whole, 0, 400, kDt, rattle);
  const ProjectileOutcome expected = whole.finish(0.0, 0.05, 0.0);

  ProjectileTracker first(kD, kSurface, depthAndSpeed());
  feed(first, 0, 37, kDt, rattle);  // inside the depth window, past 1, 2 and 5 ms
  const std::filesystem::path dir = test::freshDirectory("tracker_checkpoint");
  RunCheckpoint c;
  c.has_tracker = true;
  c.tracker = first.state();
  writeCheckpoint(checkpointPath(dir), c);
  ProjectileTracker resumed(kD, kSurface, depthAndSpeed());
  resumed.restore(readCheckpoint(checkpointPath(dir))->tracker);
  feed(resumed, 38, 400, kDt, rattle);
  const ProjectileOutcome o = resumed.finish(0.0, 0.05, 0.0);
  EXPECT_EQ(o.stop_criterion, expected.stop_criterion);
  EXPECT_EQ(o.stop_time, expected.stop_time);
  EXPECT_EQ(o.rest_depth, expected.rest_depth);
  for (std::size_t i = 0; i < kDepthTimes.size(); ++i) {
    if (std::isnan(expected.depth_at[i])) {
      EXPECT_TRUE(std::isnan(o.depth_at[i])) << i;
    } else {
      EXPECT_EQ(o.depth_at[i], expected.depth_at[i]) << i;
    }
  }
  EXPECT_NEAR(o.depth_at[2], 5.0e-3, 1e-12);
}

}  // namespace
}  // namespace crater
