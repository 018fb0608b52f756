// runInterleavedCases (crater bench --interleave): stepping a size's thread counts side by
// side, a slice of steps each in turn, must time the same runs as runBenchCase does one
// after the other: every world ends on the bits of the same case run on its own, after
// exactly the steps asked for, whatever the slice (one that does not divide the steps, one
// longer than all of them).
#include <gtest/gtest.h>

#include <cmath>

#include "bench/bench_problem.hpp"
#include "scene/scene_reader.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

const char* kScene = R"(name: interleave
domain: {width: 0.03, height: 0.1}
bed: {count: 300, size: {kind: mono, diameter: 1.5e-3}, seed: 2}
projectile: {diameter: 6.0e-3, velocity: [0, -10]}
time: {end: 0.01}
)";

// 600 grains of 1.5 mm in a hexagonal packing pressed 0.1 % together on the floor of a box
// 0.0315 m wide, and the 6 mm projectile just above them: contacts from the first step.
BenchBed packedBed() {
  BenchBed bed;
  const double r = 0.75e-3, dx = 0.999 * 2.0 * r, dy = 0.999 * std::sqrt(3.0) * r;
  for (int row = 0; row < 30; ++row) {
    for (int col = 0; col < 20; ++col) {
      bed.grains.push_back({.x = r + col * dx + (row % 2) * r, .y = r + row * dy, .radius = r});
    }
  }
  bed.width = 21 * 2.0 * r;
  bed.others.push_back({.x = 0.5 * bed.width, .y = 30 * dy + 3.2e-3, .vy = -10.0, .radius = 3e-3,
                        .density = 7800, .kind = BodyKind::kProjectile});
  return bed;
}

TEST(BenchInterleave, EachWorldRunsTheBitsOfItsCaseRunAlone) {
  CRATER_NEEDS_OPENMP();
  const auto dir = test::freshDirectory("bench-interleave-api");
  test::writeFile(dir / "scene.yaml", kScene);
  const SceneDef scene = readScene((dir / "scene.yaml").string());
  const BenchBed bed = packedBed();
  const BenchFigures one = runBenchCase(scene, bed, 1, 30, 20);
  const BenchFigures two = runBenchCase(scene, bed, 2, 30, 20);
  ASSERT_EQ(two.pair_threads, 2) << "the comparison is of two threads with one";
  ASSERT_EQ(one.state_hash, two.state_hash) << "two threads step the bits of one";
  EXPECT_NE(runBenchCase(scene, bed, 1, 31, 20).state_hash, one.state_hash) << "the hash sees a step more";
  EXPECT_GT(one.contacts_per_particle, 1.0) << "a packed bed";
  for (std::int64_t slice : {7, 30, 100}) {
    const std::vector<BenchFigures> side = runInterleavedCases(scene, bed, {1, 2}, 30, 20, slice);
    ASSERT_EQ(side.size(), 2u);
    for (std::size_t c = 0; c < 2; ++c) {
      EXPECT_EQ(side[c].threads, c == 0 ? 1 : 2);
      EXPECT_EQ(side[c].pair_threads, side[c].threads);
      EXPECT_EQ(side[c].steps, 30);
      EXPECT_EQ(side[c].particles, one.particles);
      EXPECT_EQ(side[c].state_hash, one.state_hash) << "slice " << slice << ", " << side[c].threads << " thread(s)";
      EXPECT_EQ(side[c].contacts_per_particle, one.contacts_per_particle);
      EXPECT_GT(side[c].particle_steps_per_s, 0.0);
      // Slices of 7, 7, 7, 7, 2 steps; one slice when it holds every step.
      EXPECT_EQ(side[c].slices, slice == 7 ? 5 : 1);
      EXPECT_LE(side[c].clean_slices, side[c].slices);
      EXPECT_LE(side[c].clean_wall_s, side[c].wall_s);
      if (side[c].clean_slices == side[c].slices) {
        EXPECT_EQ(side[c].clean_steps, 30);
      }
      if (side[c].clean_slices == 0) {
        EXPECT_EQ(side[c].clean_steps, 0);
      }
    }
    EXPECT_EQ(side[0].clean_slices, side[1].clean_slices) << "a slice is clean for every case or none";
    EXPECT_EQ(side[0].clean_steps, side[1].clean_steps);
  }
}

TEST(BenchInterleave, RefusesAnEmptySlice) {
  const auto dir = test::freshDirectory("bench-interleave-slice");
  test::writeFile(dir / "scene.yaml", kScene);
  const SceneDef scene = readScene((dir / "scene.yaml").string());
  EXPECT_THROW(runInterleavedCases(scene, packedBed(), {1, 2}, 30, 20, 0), std::invalid_argument);
}

}  // namespace
}  // namespace crater
