// WorldConfig::threads: a world stepped on 2 or 3 threads is the same bits as on 1 (state
// hash, every energy term, the force statistics, the neighbour lists and their history),
// frictional or not, in velocity Verlet and symplectic Euler, and across a checkpoint.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <utility>

#include "core/errors.hpp"
#include "core/force_loop.hpp"
#include "core/pair_kernel.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

// 3,000 polydisperse grains packed with overlaps and random velocities in a closed box
// under gravity, and a large disk hitting them at 20 m/s: many blocks of pairs and chunks of bodies, list rebuilds, walls,
// a large-body list, contacts that open and close (the edge impulse of a parting contact).
WorldConfig bedConfig(double friction, Integrator integrator, int threads) {
  WorldConfig config = test::makeConfig(test::makeLaw(0.5, friction), 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(0.066, 0.09, true, true, true, true);
  config.integrator = integrator;
  config.threads = threads;
  return config;
}

std::unique_ptr<World> makeBed(double friction, Integrator integrator, int threads) {
  auto world = std::make_unique<World>(bedConfig(friction, integrator, threads));
  test::addJitteredGrid(*world, {.rows = 50, .cols = 60, .seed = 2024});
  world->add({.x = 0.033, .y = 0.0562, .vy = -20.0, .radius = 5e-3, .density = 7800,
              .kind = BodyKind::kProjectile});
  world->start();
  return world;
}

void expectSameBits(const World& serial, const World& threaded, int threads) {
  SCOPED_TRACE(testing::Message() << threads << " threads, step " << serial.steps());
  // The comparison is of that many threads with one, not of two serial runs.
  EXPECT_EQ(threaded.pairThreads(), threads);
  EXPECT_EQ(serial.pairThreads(), 1);
  EXPECT_EQ(threaded.stateHash(), serial.stateHash());
  const EnergyReport a = serial.energy(), b = threaded.energy();
  EXPECT_EQ(b.kinetic, a.kinetic);
  EXPECT_EQ(b.rotational, a.rotational);
  EXPECT_EQ(b.elastic, a.elastic);
  EXPECT_EQ(b.gravitational, a.gravitational);
  EXPECT_EQ(b.dissipated_normal, a.dissipated_normal);
  EXPECT_EQ(b.dissipated_friction, a.dissipated_friction);
  EXPECT_EQ(b.external_work, a.external_work);
  EXPECT_EQ(b.residual, a.residual);
  const ForceStats& fa = serial.lastForces();
  const ForceStats& fb = threaded.lastForces();
  EXPECT_EQ(fb.contacts, fa.contacts);
  EXPECT_EQ(fb.max_overlap_ratio, fa.max_overlap_ratio);
  EXPECT_EQ(fb.worst_i, fa.worst_i);
  EXPECT_EQ(fb.worst_j, fa.worst_j);
  EXPECT_EQ(fb.normal_dissipation, fa.normal_dissipation);
  EXPECT_EQ(fb.slip_dissipation, fa.slip_dissipation);
  const Particles& p = serial.particles();
  const Particles& q = threaded.particles();
  EXPECT_EQ(q.sums, p.sums);  // forces, torques and contact forces
  EXPECT_EQ(q.vx_pred, p.vx_pred);
}

void expectSameLists(const World& serial, const World& threaded) {
  const PairList& a = serial.neighbours().bodyPairs();
  const PairList& b = threaded.neighbours().bodyPairs();
  EXPECT_EQ(b.i, a.i);
  EXPECT_EQ(b.j, a.j);
  EXPECT_EQ(b.gamma, a.gamma);
  EXPECT_EQ(b.xi, a.xi);
  EXPECT_EQ(b.touching, a.touching);
  EXPECT_EQ(threaded.neighbours().stats().small_builds, serial.neighbours().stats().small_builds);
}

// Steps worlds on 1 and more threads side by side, comparing every `every` steps.
void stepAndCompare(double friction, Integrator integrator, std::vector<int> thread_counts,
                    int steps, int every) {
  const auto serial = makeBed(friction, integrator, 1);
  std::vector<std::unique_ptr<World>> threaded;
  for (int t : thread_counts) threaded.push_back(makeBed(friction, integrator, t));
  // The threaded paths have work to share: several blocks of pairs and chunks of bodies.
  ASSERT_GT(serial->particles().size(), 2u * 1024u);
  ASSERT_GT(serial->neighbours().bodyPairs().size(), 2u * kPairBlock);
  for (std::size_t k = 0; k < threaded.size(); ++k) expectSameBits(*serial, *threaded[k], thread_counts[k]);
  for (int done = 0; done < steps; done += every) {
    for (int s = 0; s < every; ++s) {
      serial->step();
      for (auto& w : threaded) w->step();
    }
    for (std::size_t k = 0; k < threaded.size(); ++k) expectSameBits(*serial, *threaded[k], thread_counts[k]);
  }
  for (auto& w : threaded) expectSameLists(*serial, *w);
  // What the comparison covered: rebuilt lists, touching pairs, the large body's list.
  EXPECT_GT(serial->neighbours().stats().small_builds, 3);
  EXPECT_GT(serial->lastForces().contacts, 500);
  EXPECT_GT(serial->neighbours().largePairs().size(), 0u);
  if (friction > 0.0) {
    EXPECT_GT(serial->energy().dissipated_friction, 0.0);
  }
}

TEST(ThreadedWorld, FrictionalVerletIsBitIdenticalOnTwoAndThreeThreads) {
  CRATER_NEEDS_OPENMP();
  stepAndCompare(0.5, Integrator::kVelocityVerlet, {2, 3}, 1200, 200);
}

TEST(ThreadedWorld, FrictionlessSymplecticEulerIsBitIdentical) {
  CRATER_NEEDS_OPENMP();
  stepAndCompare(0.0, Integrator::kSymplecticEuler, {2}, 1000, 250);
}

TEST(ThreadedWorld, FrictionalSymplecticEulerIsBitIdentical) {
  CRATER_NEEDS_OPENMP();
  stepAndCompare(0.5, Integrator::kSymplecticEuler, {3}, 800, 200);
}

// 2,400 grains along the floor of a box 2.4 m wide, every one a body-wall pair, so that
// every thread's range of bodies has wall pairs to evaluate (and about 2,400 body pairs, three
// blocks, so that three threads each get a range): some
// pressed into the floor, most just above it, all falling onto it at different speeds,
// sliding and spinning, so that contacts begin, slide (the slider's history) and part (the
// edge impulse) at different steps.
std::unique_ptr<World> makeFloorRow(double friction, int threads) {
  WorldConfig config = test::makeConfig(test::makeLaw(0.5, friction), 0.02, /*gravity=*/true);
  const int grains = 2400;
  config.walls = test::boxWalls(2.402, 0.05, true, true, true, false);
  config.threads = threads;
  auto world = std::make_unique<World>(config);
  std::uint64_t state = 77;
  auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  for (int k = 0; k < grains; ++k) {
    const double r = 0.45e-3 + 0.05e-3 * uniform();
    const double lift = 0.999 + 0.003 * uniform();  // some pressed in, most just above
    world->add({.x = 1.0e-3 + k * 1.0e-3, .y = lift * r, .vx = 0.5 * (uniform() - 0.5),
                .vy = -0.05 - 0.3 * uniform(), .omega = 500.0 * (uniform() - 0.5), .radius = r});
  }
  world->start();
  return world;
}

TEST(ThreadedWorld, WallForcesOnThreadsAreTheSerialBits) {
  CRATER_NEEDS_OPENMP();
  for (double friction : {0.5, 0.0}) {
    SCOPED_TRACE(testing::Message() << "friction " << friction);
    const auto serial = makeFloorRow(friction, 1);
    const auto two = makeFloorRow(friction, 2);
    const auto three = makeFloorRow(friction, 3);
    ASSERT_GE(serial->neighbours().smallWallPairs().size(), 2400u);
    std::int64_t most = 0;  // contacts at the comparisons
    for (int k = 0; k < 300; ++k) {
      serial->step();
      two->step();
      three->step();
      if (k % 20 == 19) {
        expectSameBits(*serial, *two, 2);
        expectSameBits(*serial, *three, 3);
        most = std::max(most, serial->lastForces().contacts);
      }
    }
    for (const World* w : {two.get(), three.get()}) {
      const PairList& a = serial->neighbours().smallWallPairs();
      const PairList& b = w->neighbours().smallWallPairs();
      EXPECT_EQ(b.xi, a.xi);
      EXPECT_EQ(b.touching, a.touching);
    }
    EXPECT_GT(most, 1000);  // at the peak, 1,459 of the 2,400 (the others still falling, or left)
    EXPECT_GT(serial->energy().dissipated_normal, 0.0);
    if (friction > 0.0) {
      EXPECT_GT(serial->energy().dissipated_friction, 0.0);
    }
  }
}

// A checkpoint does not remember the thread count: a state exported on 1 thread and
// restored on 2 steps on as the 1-thread world does, and the other way round.
TEST(ThreadedWorld, StateMovesBetweenThreadCounts) {
  CRATER_NEEDS_OPENMP();
  const auto one = makeBed(0.5, Integrator::kVelocityVerlet, 1);
  const auto two = makeBed(0.5, Integrator::kVelocityVerlet, 2);
  for (int k = 0; k < 400; ++k) {
    one->step();
    two->step();
  }
  World two_from_one(bedConfig(0.5, Integrator::kVelocityVerlet, 2));
  two_from_one.restore(one->exportState());
  World one_from_two(bedConfig(0.5, Integrator::kVelocityVerlet, 1));
  one_from_two.restore(two->exportState());
  for (int k = 0; k < 400; ++k) {
    one->step();
    two_from_one.step();
    one_from_two.step();
  }
  expectSameBits(*one, two_from_one, 2);
  expectSameBits(*one, one_from_two, 1);
}

// A NaN velocity stops the run on any thread count, wherever the body lies: the pass over
// the bodies keeps the largest speed of every piece, and a NaN in the first piece must not
// be dropped by a finite one after it (a maximum by an ordered compare would drop it).
TEST(ThreadedWorld, ANaNVelocityStopsTheRunOnAnyThreadCount) {
  const auto bed = makeBed(0.5, Integrator::kVelocityVerlet, 1);
  for (int k = 0; k < 20; ++k) bed->step();
  for (int threads : {1, 2, 3}) {
    for (std::size_t body : {std::size_t{0}, std::size_t{1500}, bed->particles().size() - 1}) {
      SCOPED_TRACE(testing::Message() << threads << " threads, body " << body);
      WorldState state = bed->exportState();
      state.particles.vx[body] = std::numeric_limits<double>::quiet_NaN();
      World world(bedConfig(0.5, Integrator::kVelocityVerlet, threads));
      world.restore(std::move(state));
      EXPECT_THROW(world.step(), NumericalFailure);
    }
  }
}

}  // namespace
}  // namespace crater
