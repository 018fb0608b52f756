// The photoelastic mode as experiments show it: grey dark-field light on black by default, a
// diametrally loaded disk whose fringes, counted from the pixels of a 200 px picture, give
// the closed-form fringe order 4 F / (pi R f_sigma), and the label that says where the fringe
// order is not resolved.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "golden/golden_compare.hpp"
#include "golden/golden_scenes.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/photoelastic.hpp"
#include "render/renderer.hpp"

namespace crater::golden {
namespace {

constexpr double kRadius = 9.0e-3;  // m
constexpr double kFringe = 250.0;   // f_sigma [N/m]

/// One disk squeezed between floor and lid by F, in a box just wider than it.
Snapshot squeezedDisk(double force) {
  Snapshot s = emptyBox(0.020, 2 * kRadius);
  s.wall_top = true;
  const int d = addBody(s, 0.010, kRadius, kRadius);
  addContact(s, d, -3, static_cast<float>(force));
  addContact(s, d, -4, static_cast<float>(force));
  return s;
}

RenderSettings photoelastic200() {
  RenderSettings s;
  s.width = 200;
  s.height = 200;
  s.overlay = OverlayDef::none();
  s.colour = "photoelastic";
  s.colormap = "auto";
  s.fringe_value = kFringe;
  return s;
}

TEST(PhotoelasticGrey, DefaultIsGreyLightOnBlack) {
  EXPECT_EQ(colormapFor("photoelastic", "auto"), "grey");
  EXPECT_EQ(colormapFor("force", "auto"), "viridis");
  EXPECT_EQ(colormapFor("photoelastic", "magma"), "magma");
  const Colormap grey("grey");
  EXPECT_EQ(grey.entry(0), (Rgb8{0, 0, 0}));
  EXPECT_EQ(grey.entry(200), (Rgb8{200, 200, 200}));
  EXPECT_EQ(grey.entry(255), (Rgb8{255, 255, 255}));
  RenderSettings s = photoelastic200();
  EXPECT_EQ(backgroundOf(s), (std::array<std::uint8_t, 3>{0, 0, 0}));
  s.colour = "force";
  EXPECT_EQ(backgroundOf(s), (std::array<std::uint8_t, 3>{255, 255, 255}));
}

TEST(PhotoelasticGrey, CountedFringesGiveTheClosedFormOrder) {
  // N_c = 4 F / (pi R f) = 3.5 at the centre; along the horizontal radius N falls to 0 at
  // the rim (there the two loads' shear cancels), so the dark fringes N = 1, 2, 3 cross it.
  const double order = 3.5;
  const double force = order * std::numbers::pi * kRadius * kFringe / 4.0;
  const Snapshot s = squeezedDisk(force);
  const RenderSettings settings = photoelastic200();
  Renderer renderer(settings);
  const Image image = renderer.render(s);
  EXPECT_TRUE(matchesGolden(image, "photoelastic_diametral"));
  const View view = makeView(settings.camera, s, 200, 200, 0, 0, 200, 200);
  const int y = static_cast<int>(view.pixelY(kRadius));
  const int x0 = static_cast<int>(std::ceil(view.pixelX(0.010)));
  const int x1 = static_cast<int>(std::floor(view.pixelX(0.010 + 0.9 * kRadius)));
  ASSERT_GT(x1 - x0, 60);  // the radius is resolved: about 90 px for 3.5 fringes
  std::vector<int> light;
  for (int x = x0; x <= x1; ++x) light.push_back(image.pixel(x, y)[0]);
  // Dark fringes: local minima of the grey level under 40 (of 255) with light both sides.
  int dark = 0;
  for (std::size_t k = 1; k + 1 < light.size(); ++k) {
    if (light[k] < 40 && light[k] <= light[k - 1] && light[k] < light[k + 1]) ++dark;
  }
  EXPECT_EQ(dark, static_cast<int>(std::floor(order)));
  EXPECT_GT(light.front(), 200);  // sin^2(3.5 pi) = 1: a bright centre
  // Grey on black: the pixels are grey, and outside the disk, black.
  const auto centre = image.pixel(x0, y);
  EXPECT_EQ(centre[0], centre[1]);
  EXPECT_EQ(centre[1], centre[2]);
  EXPECT_EQ(image.pixel(static_cast<int>(view.pixelX(0.0005)), y)[0], 0);
}

TEST(PhotoelasticGrey, LabelSaysWhereTheFringeOrderIsNotResolved) {
  // N_c = 3.5 on a 9 mm disk: resolved at 200 px across 20 mm (R = 90 px, N_c < 45) but not
  // at 0.5 px/mm (R = 4.5 px, N_c > 2.25).
  const double force = 3.5 * std::numbers::pi * kRadius * kFringe / 4.0;
  const Snapshot s = squeezedDisk(force);
  EXPECT_EQ(unresolvedFringeDisks(s, kFringe, 1.0e4), 0);
  EXPECT_EQ(unresolvedFringeDisks(s, kFringe, 500.0), 1);
  EXPECT_EQ(photoelasticLabel(s, kFringe, 1.0e4), "photoelastic I/I0 [-], f = 250 N/m");
  EXPECT_EQ(photoelasticLabel(s, kFringe, 500.0),
            "photoelastic I/I0 [-], f = 250 N/m; N unresolved in 1 disks");
}

}  // namespace
}  // namespace crater::golden
