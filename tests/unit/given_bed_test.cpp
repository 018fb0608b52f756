// A given bed (bed.file): the file's values as they are without relaxation, free fall
// under bed.relax, and the overlap allowance at its edge.
#include "bed/given_bed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "run/world_setup.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

/// A 10 x 20 mm box with walls, gravity -9.81, and `csv` as its bed file.
struct GivenBedCase {
  SceneDef scene;
  std::filesystem::path dir = test::freshDirectory("given-bed");

  explicit GivenBedCase(const std::string& csv) {
    scene.domain = {.present = true, .width = 0.01, .height = 0.02};
    scene.bed.present = true;
    scene.bed.file = (dir / "bed.csv").string();
    test::writeFile(scene.bed.file, csv);
  }
  PreparedBed load() const {
    return loadGivenBed(scene.bed, worldConfigFor(scene), scene.domain.width, scene.domain.height);
  }
};

TEST(GivenBed, WithoutRelaxationTheGrainsAreTheFilesValues) {
  GivenBedCase c("id,kind,x,y,vx,vy,omega,radius\n0,grain,0.002,0.001,0.5,-0.25,3,0.001\n"
                 "1,projectile,0.005,0.015,0,-1,0,0.002\n2,grain,0.004,0.001,0,0,0,0.001\n");
  const PreparedBed bed = c.load();
  ASSERT_EQ(bed.grains.size(), 2u);
  EXPECT_EQ(bed.skipped_bodies, 1);
  EXPECT_EQ(bed.grains[0].x, 0.002);
  EXPECT_EQ(bed.grains[0].vx, 0.5);
  EXPECT_EQ(bed.grains[0].vy, -0.25);
  EXPECT_EQ(bed.grains[0].omega, 3.0);
  EXPECT_EQ(bed.grains[1].x, 0.004);
  EXPECT_FALSE(bed.from_cache);
  EXPECT_TRUE(bed.cache_file.empty());
  EXPECT_EQ(bed.density, c.scene.bed.density);
}

// A lone grain at rest falls freely during bed.relax: y = y0 - g t^2 / 2, vy = -g t
// (velocity Verlet is exact for a constant force, up to rounding).
TEST(GivenBed, RelaxationIsFreeFallForALoneGrain) {
  GivenBedCase c("x,y,radius\n0.005,0.015,0.001\n");
  c.scene.bed.relax = 0.01;
  const PreparedBed bed = c.load();
  ASSERT_EQ(bed.grains.size(), 1u);
  const double t = bed.settle_time;
  EXPECT_GE(t, 0.01);
  EXPECT_LT(t, 0.01 + 1e-5);
  EXPECT_NEAR(bed.grains[0].y, 0.015 - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(bed.grains[0].vy, -9.81 * t, 1e-10);
  EXPECT_EQ(bed.grains[0].x, 0.005);
}

// Two 1 mm disks 1.99 mm apart overlap by 1e-5 m: refused at the default allowance
// (1e-3 r = 1e-6 m), accepted at 0.0101 (1.01e-5 m), refused at 0.0099.
TEST(GivenBed, OverlapAllowanceIsAFractionOfTheSmallestRadius) {
  GivenBedCase c("x,y,radius\n0.001,0.001,0.001\n0.00299,0.001,0.001\n");
  EXPECT_THROW(c.load(), InputError);
  c.scene.bed.overlap_tolerance = 0.0101;
  EXPECT_NO_THROW(c.load());
  c.scene.bed.overlap_tolerance = 0.0099;
  EXPECT_THROW(c.load(), InputError);
}

}  // namespace
}  // namespace crater
