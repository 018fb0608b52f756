// The auto camera: the window it works out from a run's first state (hand-computed here), its
// record in the run folder, and the picture it gives (golden, with pixel checks that the bed's
// top and the projectile are in the picture and the empty sky is not).
#include <gtest/gtest.h>

#include <filesystem>

#include "golden/golden_compare.hpp"
#include "golden/golden_scenes.hpp"
#include "render/auto_camera.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"

namespace crater::golden {
namespace {

/// A bed of 8 columns x 4 rows of 1 mm disks (16 x 8 mm) at the bottom of a 16 x 100 mm box,
/// and a 2 mm projectile whose centre is 20 mm up: most of the box is sky.
Snapshot bedUnderSky() {
  Snapshot s = emptyBox(0.016, 0.100);
  const std::vector<int> grains = addGrid(s, 8, 4, 1.0e-3);
  for (int column = 0; column < 8; ++column) addContact(s, grains[column], -3, 0.5f);
  addBody(s, 0.008, 0.020, 2.0e-3, BodyKind::kProjectile, 0.0f, -10.0f);
  return s;
}

TEST(AutoCamera, WindowHoldsTheBedTheSplashRoomAndTheProjectile) {
  Camera camera;
  camera.mode = Camera::Mode::kAuto;
  camera.splash = 0.5;
  camera.margin = 0.02;
  const std::optional<WorldWindow> w = autoWindow(camera, bedUnderSky());
  ASSERT_TRUE(w.has_value());
  // Bed: x 0..16 mm, y 0..8 mm (depth 8 mm); splash room to 8 + 0.5 * 8 = 12 mm; the
  // projectile's top at 22 mm is higher, so the window is 0..16 x 0..22 mm, and the margin
  // 0.02 * 22 mm = 0.44 mm all round.
  const double m = 0.02 * 0.022;
  EXPECT_NEAR((*w)[0], 0.0 - m, 1e-9);  // radii are floats
  EXPECT_NEAR((*w)[1], 0.0 - m, 1e-9);  // radii are floats
  EXPECT_NEAR((*w)[2], 0.016 + m, 1e-9);  // radii are floats
  EXPECT_NEAR((*w)[3], 0.022 + m, 1e-9);  // radii are floats

  // A projectile below the splash room: the splash room sets the top (12 mm).
  Snapshot low = bedUnderSky();
  low.y.back() = 0.0095;
  const std::optional<WorldWindow> v = autoWindow(camera, low);
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR((*v)[3], 0.012 + 0.02 * 0.016, 1e-9);  // the width (16 mm) is now the larger side
  EXPECT_LT((*v)[3], 0.1);                            // the sky is cut

  // No grains (explicit bodies only): no window; the camera draws the domain.
  Snapshot bodies = emptyBox(0.05, 0.05);
  addBody(bodies, 0.01, 0.01, 1.0e-3, BodyKind::kBody);
  EXPECT_FALSE(autoWindow(camera, bodies).has_value());
  EXPECT_EQ(fixedCamera(camera, std::nullopt).mode, Camera::Mode::kDomain);
  const Camera fixed = fixedCamera(camera, *w);
  EXPECT_EQ(fixed.mode, Camera::Mode::kWindow);
  EXPECT_EQ(fixed.y1, (*w)[3]);
}

TEST(AutoCamera, StoredWindowReadsBackExactlyForTheSameParameters) {
  const std::filesystem::path dir = scratchDir("auto-camera-store");
  Camera camera;
  camera.mode = Camera::Mode::kAuto;
  const WorldWindow w = *autoWindow(camera, bedUnderSky());
  storeAutoWindow(dir, "frames", camera, w);
  Camera other = camera;
  other.splash = 2.0;
  storeAutoWindow(dir, "movie", other, {0.1, 0.2, 0.3, 0.4});
  const std::optional<WorldWindow> back = storedAutoWindow(dir, "frames", camera);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, w);  // bit for bit: %.17g round-trips a double
  EXPECT_FALSE(storedAutoWindow(dir, "frames", other).has_value());  // another splash
  EXPECT_FALSE(storedAutoWindow(dir, "sheet", camera).has_value());
  ASSERT_TRUE(storedAutoWindow(dir, "movie", other).has_value());
  EXPECT_EQ((*storedAutoWindow(dir, "movie", other))[3], 0.4);
  // runCamera prefers the record to the state it is given.
  Snapshot later = bedUnderSky();
  later.y.back() = 0.05;  // the projectile somewhere else: not what the record says
  const Camera used = runCamera(camera, dir, "frames", later);
  EXPECT_EQ(used.mode, Camera::Mode::kWindow);
  EXPECT_EQ(used.y1, w[3]);
}

TEST(AutoCamera, PictureShowsTheBedTopAndProjectileAndCutsTheSky) {
  const Snapshot s = bedUnderSky();
  RenderSettings settings;
  settings.width = 120;
  settings.height = 120;
  settings.overlay = OverlayDef::none();
  settings.camera.mode = Camera::Mode::kAuto;
  Renderer renderer(settings);
  const Image image = renderer.render(s);
  EXPECT_TRUE(matchesGolden(image, "auto_camera_bed"));
  const View view = makeView(settings.camera, s, 120, 120, 0, 0, 120, 120);
  const auto inside = [&](double x, double y) {
    const double px = view.pixelX(x), py = view.pixelY(y);
    return px >= 0 && px < 120 && py >= 0 && py < 120;
  };
  EXPECT_TRUE(inside(0.008, 0.008));   // the bed's top
  EXPECT_TRUE(inside(0.008, 0.022));   // the projectile's top
  EXPECT_FALSE(inside(0.008, 0.05));   // half the box is sky, not shown
  // The projectile's centre pixel is drawn (not the white background).
  const std::size_t at = image.offset(static_cast<int>(view.pixelX(0.008)),
                                      static_cast<int>(view.pixelY(0.0205)));
  EXPECT_LT(int{image.rgba[at]} + image.rgba[at + 1] + image.rgba[at + 2], 3 * 250);
}

}  // namespace
}  // namespace crater::golden
