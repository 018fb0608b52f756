// Golden-image tests: small hand-made scenes, drawn at low resolution, against reference PNGs
// (tolerance and how to regenerate: golden_compare.hpp).
#include <gtest/gtest.h>

#include "golden/golden_compare.hpp"
#include "golden/golden_scenes.hpp"
#include "render/camera.hpp"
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

// A camera window narrower than the bed: the grains right of it are drawn nowhere, the
// colour bar's strip included, so the frame is the same without them.
TEST(GoldenImage, WindowKeepsTheSceneOutOfTheColourBarStrip) {
  Snapshot bed = emptyBox(0.040, 0.030);
  addGrid(bed, 20, 5, 1.0e-3);
  for (std::size_t k = 0; k < bed.size(); ++k) bed.contact_force[k] = 0.5f;
  RenderSettings s = small(240, 120);
  s.overlay.colour_bar = true;
  s.range = std::pair{0.0, 1.0};  // N
  s.camera.mode = Camera::Mode::kWindow;
  s.camera.x0 = 0.0;
  s.camera.x1 = 0.015;
  s.camera.y0 = 0.0;
  s.camera.y1 = 0.0075;
  const int strip = colourBarStripWidth(s, bed);
  ASSERT_GT(strip, 0);
  const View view = makeView(s.camera, bed, s.width, s.height, 0, 0, s.width - strip, s.height);
  const double visible_right = view.centre_x + 0.5 * view.viewport_width / view.pixels_per_metre;
  Snapshot cut = emptyBox(0.040, 0.030);
  for (std::size_t k = 0; k < bed.size(); ++k) {
    if (bed.x[k] - bed.radius[k] < visible_right) addBody(cut, bed.x[k], bed.y[k], bed.radius[k]);
  }
  for (std::size_t k = 0; k < cut.size(); ++k) cut.contact_force[k] = 0.5f;
  ASSERT_LT(cut.size(), bed.size());  // grains do lie right of the window
  Renderer renderer(s);
  const Image whole = renderer.render(bed), part = renderer.render(cut);
  int differing = 0;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) differing += whole.pixel(x, y) != part.pixel(x, y);
  }
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace crater::golden
