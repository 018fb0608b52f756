// Golden-image tests: small hand-made scenes, drawn at low resolution, against reference PNGs
// (tolerance and how to regenerate: golden_compare.hpp).
#include <gtest/gtest.h>

#include "golden/golden_compare.hpp"
#include "golden/golden_scenes.hpp"
#include "render/renderer.hpp"

namespace crater::golden {
namespace {

RenderSettings small(int width = 128, int height = 96) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.overlay = OverlayDef::none();
  return s;
}

TEST(GoldenImage, ThreeDisksColouredByContactForce) {
  RenderSettings s = small();
  s.range = std::pair{0.0, 2.0};  // N
  Renderer renderer(s);
  EXPECT_TRUE(matchesGolden(renderer.render(threeDisks()), "three_disks_force"));
}

TEST(GoldenImage, PileWithForceChainsAndProjectile) {
  RenderSettings s = small();
  s.force_chains = true;
  Renderer renderer(s);
  EXPECT_TRUE(matchesGolden(renderer.render(pile()), "pile_force_chains"));
}

TEST(GoldenImage, PilePhotoelastic) {
  RenderSettings s = small();
  s.colour = "photoelastic";
  s.colormap = "inferno";
  s.fringe_value = 400.0;  // N/m
  Renderer renderer(s);
  EXPECT_TRUE(matchesGolden(renderer.render(pile()), "pile_photoelastic"));
}

TEST(GoldenImage, PileSizeMagmaWindowCamera) {
  Snapshot scene = pile();
  scene.radius[3] = 2.0e-3f;  // one smaller grain, so "size" has a range
  RenderSettings s = small();
  s.colour = "size";
  s.colormap = "magma";
  s.camera.mode = Camera::Mode::kWindow;
  s.camera.x0 = 0.005;
  s.camera.y0 = 0.0;
  s.camera.x1 = 0.035;
  s.camera.y1 = 0.0225;
  Renderer renderer(s);
  EXPECT_TRUE(matchesGolden(renderer.render(scene), "pile_size_window"));
}

TEST(GoldenImage, OverlayTimeScaleBarColourBar) {
  RenderSettings s = small(256, 160);
  s.overlay = {};
  s.force_chains = true;
  s.colormap = "cividis";
  Renderer renderer(s);
  EXPECT_TRUE(matchesGolden(renderer.render(pile()), "pile_overlay"));
}

TEST(GoldenImage, RenderingTwiceGivesTheSameImage) {
  Renderer renderer(small());
  const Image a = renderer.render(pile());
  const Image b = renderer.render(pile());
  EXPECT_EQ(a.rgba, b.rgba);
}

}  // namespace
}  // namespace crater::golden
