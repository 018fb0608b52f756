// World::snapshot's contact forces are the forces the step applied. Its normal forces,
// summed over a body's contacts (walls included), must give the body's contact_force
// column, which the step accumulated; so must the ones of the Python module's contacts(),
// which reads the snapshot. The dashpot term of each force uses the velocity the step's
// force evaluation used (velocity Verlet's predicted v(t) + dt a(t)), not the settled one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace crater {
namespace {

// 600 grains with overlaps and random velocities in a closed box under gravity, strongly
// damped (e = 0.3), and a steel disk hitting them at 20 m/s: many contacts whose dashpot
// term is a large part of their force.
std::unique_ptr<World> makeDampedBed(double friction, int threads) {
  WorldConfig config = test::makeConfig(test::makeLaw(0.3, friction), 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(0.036, 0.05, true, true, true, true);
  config.threads = threads;
  auto world = std::make_unique<World>(config);
  test::addJitteredGrid(*world, {.rows = 20, .cols = 30, .seed = 41});
  world->add({.x = 0.018, .y = 0.0265, .vy = -20.0, .radius = 4e-3, .density = 7800,
              .kind = BodyKind::kProjectile});
  world->start();
  return world;
}

// The largest |sum of a body's snapshot normal forces - its contact_force| over the bodies,
// relative to the largest contact_force.
double worstNormalSumError(const Snapshot& s) {
  std::vector<double> summed(s.size(), 0.0);
  for (const SnapshotContact& c : s.contacts) {
    summed[static_cast<std::size_t>(c.i)] += c.normal_force;
    if (c.j >= 0) summed[static_cast<std::size_t>(c.j)] += c.normal_force;
  }
  double worst = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    worst = std::max(worst, std::abs(summed[k] - s.contact_force[k]));
    largest = std::max(largest, static_cast<double>(s.contact_force[k]));
  }
  return largest > 0.0 ? worst / largest : worst;
}

struct Case {
  double friction;
  int threads;
  bool deferred;  // advance() (the run loop's) rather than step()
};

// How a case reads in ctest's test names: "friction 0.5, 2 threads, advance()".
void PrintTo(const Case& c, std::ostream* os) {
  *os << "friction " << c.friction << ", " << c.threads << (c.threads == 1 ? " thread, " : " threads, ")
      << (c.deferred ? "advance()" : "step()");
}

class SnapshotForces : public testing::TestWithParam<Case> {};

TEST_P(SnapshotForces, NormalForcesSumToEachBodysContactForce) {
  const Case c = GetParam();
  if (c.threads > 1) CRATER_NEEDS_OPENMP();
  auto world = makeDampedBed(c.friction, c.threads);
  // The forces of start(), where every listed pair is new (the grains start overlapping).
  EXPECT_LT(worstNormalSumError(world->snapshot(true)), 1e-6);
  int checked = 0;
  for (int k = 1; k <= 300; ++k) {
    if (c.deferred) {
      world->advance();
    } else {
      world->step();
    }
    if (k % 50 != 0) continue;
    SCOPED_TRACE(testing::Message() << "step " << k);
    const Snapshot s = world->snapshot(true);
    ASSERT_GT(s.contacts.size(), 400u);
    // Float fields round to about 5e-8 of the largest force. The dashpot at the settled
    // velocity instead of the predicted one puts the sums off by about 1e-4, and leaving
    // out the onset correction of the pairs that touched first in the step by up to 6e-2.
    EXPECT_LT(worstNormalSumError(s), 1e-6);
    // A second read gives the same forces (reading changes nothing).
    EXPECT_EQ(worstNormalSumError(world->snapshot(true)), worstNormalSumError(s));
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

INSTANTIATE_TEST_SUITE_P(Reads, SnapshotForces,
                         testing::Values(Case{0.5, 1, false}, Case{0.5, 1, true},
                                         Case{0.0, 1, true}, Case{0.5, 2, true}),
                         [](const testing::TestParamInfo<Case>& param_info) {
                           const Case& c = param_info.param;
                           return std::string(c.friction > 0 ? "Friction" : "Frictionless") +
                                  std::to_string(c.threads) + "Threads" +
                                  (c.deferred ? "Advance" : "Step");
                         });

}  // namespace
}  // namespace crater
