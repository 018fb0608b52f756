// The sweep's ETA: the time left from the planned work of the runs done and to do, so that
// a sweep whose cheap runs come first is not promised a fraction of its real time.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/sweep_reader.hpp"
#include "support/test_support.hpp"
#include "sweep/run_plan.hpp"
#include "sweep/sweep_progress.hpp"

namespace crater {
namespace {

const std::string kScenes = std::string(CRATER_SOURCE_DIR) + "/scenes";

TEST(SweepProgress, TimeLeftGoesAtTheRateOfTheWorkDone) {
  // One unit of eleven in 10 s: the other ten take 100 s.
  EXPECT_DOUBLE_EQ(timeLeft(10.0, 1.0, 11.0), 100.0);
  EXPECT_DOUBLE_EQ(timeLeft(10.0, 11.0, 11.0), 0.0);
  EXPECT_DOUBLE_EQ(timeLeft(10.0, 12.0, 11.0), 0.0);  // never negative
  EXPECT_TRUE(std::isnan(timeLeft(10.0, 0.0, 11.0)));  // nothing done yet: unknown
}

TEST(SweepProgress, PlannedWorkIsBodiesTimesStepsToTheEnd) {
  // Two of the mono penetration sweep's diameters on the primary grains: the same step,
  // 2,008 and 8,030 grains, so the work goes as the bodies (grains and the projectile).
  const RunPlan plan = buildRunPlan(parseSweep(R"(scene: reproduction/penetration.yaml
vary:
  - keys: [projectile.diameter, domain.width, bed.count]
    column: diameter
    values: [[6.0e-3, 0.072, 2008], [12.0e-3, 0.144, 8030]]
  - {key: time.end, column: end, values: [0.03, 0.06]}
)", "p.yaml", kScenes));
  ASSERT_EQ(plan.runs.size(), 4u);
  const double small_short = plannedWork(plan.runs[0].scene), small_long = plannedWork(plan.runs[1].scene);
  const double large_long = plannedWork(plan.runs[3].scene);
  ASSERT_GT(small_short, 0.0);
  EXPECT_NEAR(large_long / small_long, 8031.0 / 2009.0, 1e-12);
  EXPECT_NEAR(small_long / small_short, 2.0, 1e-5);  // twice the steps, to one step
  // 60 ms at t_c/50 of the 1.35-1.65 mm glass grains at k_n = 4e6 N/m: about 1.35e6 steps.
  EXPECT_NEAR(large_long / 8031.0, 1.35e6, 0.01e6);
  // The first diameter's runs are a fifth of the work: after them, the ETA says four times
  // their time, where counting runs would say once.
  const double all = small_short + small_long + plannedWork(plan.runs[2].scene) + large_long;
  EXPECT_NEAR(timeLeft(1.0, small_short + small_long, all), 8030.0 / 2008.0, 0.01);
}

}  // namespace
}  // namespace crater
