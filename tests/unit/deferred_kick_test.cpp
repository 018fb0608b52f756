// World::advance(): step() with its closing half-kick left to the next step's pass over the
// bodies. A run of advance() calls must be the same bits as one of step() calls whatever is
// read in between (the state hash, every energy term, the predicted velocities, a checkpoint),
// and motion() must give a body's full-step velocity without doing the pending kick.
#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>

#include "support/test_support.hpp"

namespace crater {
namespace {

// 600 polydisperse grains with overlaps, random velocities and spins in a closed box under
// gravity, and a large disk hitting them at 20 m/s.
std::unique_ptr<World> makeBed(double friction, Integrator integrator, int threads,
                               double damping = 0.0) {
  WorldConfig config = test::makeConfig(test::makeLaw(0.5, friction), 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(0.036, 0.05, true, true, true, true);
  config.integrator = integrator;
  config.threads = threads;
  config.background_damping = damping;
  auto world = std::make_unique<World>(config);
  test::addJitteredGrid(*world, {.rows = 20, .cols = 30, .seed = 77});
  world->add({.x = 0.018, .y = 0.0265, .vy = -20.0, .radius = 4e-3, .density = 7800,
              .kind = BodyKind::kProjectile});
  world->start();
  return world;
}

void expectSameState(const World& stepped, const World& advanced) {
  SCOPED_TRACE(testing::Message() << "step " << stepped.steps());
  EXPECT_EQ(advanced.steps(), stepped.steps());
  EXPECT_EQ(advanced.stateHash(), stepped.stateHash());
  const EnergyReport a = stepped.energy(), b = advanced.energy();
  EXPECT_EQ(b.kinetic, a.kinetic);
  EXPECT_EQ(b.rotational, a.rotational);
  EXPECT_EQ(b.dissipated_normal, a.dissipated_normal);
  EXPECT_EQ(b.dissipated_friction, a.dissipated_friction);
  EXPECT_EQ(b.residual, a.residual);
  const Particles& p = stepped.particles();
  const Particles& q = advanced.particles();
  EXPECT_EQ(q.vx, p.vx);
  EXPECT_EQ(q.omega, p.omega);
  EXPECT_EQ(q.vx_pred, p.vx_pred);
  EXPECT_EQ(q.vy_pred, p.vy_pred);
}

struct Case {
  double friction;
  Integrator integrator;
  int threads;
  double damping;
};

// How a case reads in ctest's test names: "friction 0.5, Verlet, 2 threads, damping 30".
void PrintTo(const Case& c, std::ostream* os) {
  *os << "friction " << c.friction << ", "
      << (c.integrator == Integrator::kVelocityVerlet ? "Verlet" : "Euler") << ", " << c.threads
      << (c.threads == 1 ? " thread" : " threads") << ", damping " << c.damping;
}

class DeferredKick : public testing::TestWithParam<Case> {};

TEST_P(DeferredKick, AdvanceGivesTheBitsOfStepWhateverIsReadBetween) {
  const Case c = GetParam();
  if (c.threads > 1) CRATER_NEEDS_OPENMP();
  auto stepped = makeBed(c.friction, c.integrator, 1, c.damping);
  auto advanced = makeBed(c.friction, c.integrator, c.threads, c.damping);
  for (int k = 1; k <= 400; ++k) {
    stepped->step();
    advanced->advance();
    // Reads at irregular intervals, and long runs with none (many deferred kicks in a row).
    if (k % 97 == 0 || k == 3) expectSameState(*stepped, *advanced);
  }
  expectSameState(*stepped, *advanced);
  EXPECT_EQ(advanced->pairThreads(), c.threads);  // the threads asked for are the threads that ran
  EXPECT_GT(stepped->neighbours().stats().small_builds, 1);  // lists were rebuilt on the way
}

INSTANTIATE_TEST_SUITE_P(
    Laws, DeferredKick,
    testing::Values(Case{0.5, Integrator::kVelocityVerlet, 1, 0.0},
                    Case{0.0, Integrator::kVelocityVerlet, 1, 0.0},
                    Case{0.5, Integrator::kVelocityVerlet, 2, 0.0},
                    Case{0.5, Integrator::kVelocityVerlet, 1, 30.0},
                    Case{0.0, Integrator::kVelocityVerlet, 2, 30.0},
                    Case{0.5, Integrator::kSymplecticEuler, 1, 0.0}),
    [](const testing::TestParamInfo<Case>& param_info) {
      const Case& c = param_info.param;
      return std::string(c.friction > 0 ? "Friction" : "Frictionless") +
             (c.integrator == Integrator::kVelocityVerlet ? "Verlet" : "Euler") +
             std::to_string(c.threads) + "Threads" + (c.damping > 0 ? "Damped" : "");
    });

TEST(DeferredKickReads, MotionIsTheSettledBodyWithoutSettling) {
  for (double damping : {0.0, 30.0}) {
    SCOPED_TRACE(testing::Message() << "damping " << damping);
    auto stepped = makeBed(0.5, Integrator::kVelocityVerlet, 1, damping);
    auto advanced = makeBed(0.5, Integrator::kVelocityVerlet, 1, damping);
    for (int k = 0; k < 150; ++k) {
      stepped->step();
      advanced->advance();
      const Particles& p = stepped->particles();
      for (std::uint32_t body : {0u, 299u, 600u}) {
        const World::Motion m = advanced->motion(body);
        EXPECT_EQ(m.x, p.x[body]);
        EXPECT_EQ(m.y, p.y[body]);
        EXPECT_EQ(m.vx, p.vx[body]);
        EXPECT_EQ(m.vy, p.vy[body]);
        EXPECT_EQ(m.omega, p.omega[body]);
        EXPECT_EQ(m.contact_force, p.sums[body].contact_force);
      }
    }
    // motion() left the kick pending: the bodies' stored velocities are still half-step ones.
    const World& view = *advanced;
    const World::Motion m = view.motion(600);
    EXPECT_EQ(m.vx, stepped->particles().vx[600]);
    expectSameState(*stepped, *advanced);
  }
}

TEST(DeferredKickReads, ACheckpointAndAChangeOfDampingMidRunKeepTheBits) {
  auto stepped = makeBed(0.5, Integrator::kVelocityVerlet, 1, 10.0);
  auto advanced = makeBed(0.5, Integrator::kVelocityVerlet, 1, 10.0);
  for (int k = 0; k < 120; ++k) {
    stepped->step();
    advanced->advance();
  }
  // The pending kick belongs to the old damping.
  stepped->setBackgroundDamping(0.0);
  advanced->setBackgroundDamping(0.0);
  for (int k = 0; k < 60; ++k) {
    stepped->step();
    advanced->advance();
  }
  // A checkpoint taken with a kick pending resumes as the uninterrupted run goes on.
  const WorldState saved = advanced->exportState();
  auto resumed = std::make_unique<World>(advanced->config());
  resumed->restore(saved);
  for (int k = 0; k < 100; ++k) {
    stepped->step();
    advanced->advance();
    resumed->advance();
  }
  expectSameState(*stepped, *advanced);
  expectSameState(*stepped, *resumed);
}

}  // namespace
}  // namespace crater
