// Colours that can be checked exactly: a disk of known value has, at its centre, the colour-map
// table entry for that value; the photoelastic light follows the formula; the projectile's
// marker turns with it; the cameras frame what they should.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "golden/golden_scenes.hpp"
#include "render/body_colours.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/photoelastic.hpp"
#include "render/renderer.hpp"

namespace crater::golden {
namespace {

std::array<std::uint8_t, 4> pixelAt(const Image& image, const View& view, double x, double y) {
  return image.pixel(static_cast<int>(std::floor(view.pixelX(x))),
                     static_cast<int>(std::floor(view.pixelY(y))));
}

void expectRgb(std::array<std::uint8_t, 4> pixel, Rgb8 expected, const std::string& what) {
  EXPECT_EQ(pixel[0], expected[0]) << what;
  EXPECT_EQ(pixel[1], expected[1]) << what;
  EXPECT_EQ(pixel[2], expected[2]) << what;
  EXPECT_EQ(pixel[3], 255) << what;
}

TEST(Colormap, TablesAreMatplotlibs) {
  // End points of matplotlib's tables, rounded to bytes.
  EXPECT_EQ(Colormap("viridis").entry(0), (Rgb8{68, 1, 84}));
  EXPECT_EQ(Colormap("viridis").entry(255), (Rgb8{253, 231, 37}));
  EXPECT_EQ(Colormap("inferno").entry(0), (Rgb8{0, 0, 4}));
  EXPECT_EQ(Colormap("magma").entry(255), (Rgb8{252, 253, 191}));
  EXPECT_EQ(Colormap("cividis").entry(0), (Rgb8{0, 34, 78}));
  // Entry floor(t * 256), clamped, as matplotlib indexes its 256-entry maps.
  const Colormap viridis("viridis");
  EXPECT_EQ(viridis.at(0.5), viridis.entry(128));
  EXPECT_EQ(viridis.at(1.0), viridis.entry(255));
  EXPECT_EQ(viridis.at(-3.0), viridis.entry(0));
  EXPECT_EQ(viridis.map(0.7, 0.0, 2.0), viridis.entry(89));
  EXPECT_THROW(Colormap("jet"), InputError);
}

TEST(ColourModes, OrderIsOneInATriangularLatticeAndZeroInASquareOne) {
  // 9 x 9 touching disks of radius 1 mm; the centre one has a full shell of neighbours.
  const double r = 1.0e-3;
  Snapshot triangular = emptyBox(0.03, 0.03), square = emptyBox(0.03, 0.03);
  for (int j = 0; j < 9; ++j) {
    for (int i = 0; i < 9; ++i) {
      addBody(triangular, r * (1 + 2 * i + (j % 2)), r * (1 + std::sqrt(3.0) * j), r);
      addBody(square, r * (1 + 2 * i), r * (1 + 2 * j), r);
    }
  }
  const int centre = 4 * 9 + 4;
  EXPECT_NEAR(bodyValue(ColourMode::kOrder, triangular, centre), 1.0, 1e-6);
  EXPECT_NEAR(bodyValue(ColourMode::kOrder, square, centre), 0.0, 1e-6);
  EXPECT_EQ(automaticRange(ColourMode::kOrder, square), (std::pair{0.0, 1.0}));
  const Colormap viridis("viridis");
  EXPECT_EQ(bodyColours(ColourMode::kOrder, viridis, {0.0, 1.0}, triangular)[centre], viridis.at(1.0));
  EXPECT_EQ(bodyColours(ColourMode::kOrder, viridis, {0.0, 1.0}, square)[centre], viridis.at(0.0));
  EXPECT_EQ(parseColourMode("order"), ColourMode::kOrder);
}

TEST(ColourModes, ValuesAndRanges) {
  Snapshot s = emptyBox(0.01, 0.01);
  addBody(s, 0.005, 0.005, 1.0e-3, BodyKind::kGrain, 3.0f, 4.0f);
  addBody(s, 0.002, 0.002, 0.5e-3);
  addContact(s, 0, 1, 0.25f);
  EXPECT_DOUBLE_EQ(bodyValue(ColourMode::kSpeed, s, 0), 5.0);
  EXPECT_NEAR(bodyValue(ColourMode::kSize, s, 0), 2.0, 1e-6);  // diameter [mm]
  EXPECT_FLOAT_EQ(static_cast<float>(bodyValue(ColourMode::kForce, s, 1)), 0.25f);
  EXPECT_EQ(automaticRange(ColourMode::kSpeed, s), (std::pair{0.0, 5.0}));
  const auto size = automaticRange(ColourMode::kSize, s);
  EXPECT_NEAR(size.first, 1.0, 1e-6);
  EXPECT_NEAR(size.second, 2.0, 1e-6);
  EXPECT_THROW(parseColourMode("temperature"), InputError);
  EXPECT_NE(colourModeLabel(ColourMode::kForce).find("sum |Fn| [N]"), std::string::npos);
}

// Disks of known contact force, speed and size, one render per colour map: the pixel at each
// centre is exactly the table entry for its value.
TEST(ColourModes, DiskCentreHasTheColourMapColourOfItsValue) {
  Snapshot s = emptyBox(0.040, 0.030);
  const double r = 4.0e-3;
  const int a = addBody(s, 0.008, 0.015, r, BodyKind::kGrain, 0.0f, 1.0f);
  const int b = addBody(s, 0.020, 0.015, r, BodyKind::kGrain, 3.0f, 4.0f);
  const int c = addBody(s, 0.032, 0.015, 3.0e-3, BodyKind::kGrain, -6.0f, 0.0f);
  addContact(s, a, -3, 0.7f);  // N; the contacts need not be geometric for the colour test
  addContact(s, b, -3, 1.3f);
  addContact(s, c, -3, 0.1f);
  struct Case {
    const char* mode;
    std::pair<double, double> range;
  };
  for (const Case& mode_case : {Case{"force", {0.0, 2.0}}, Case{"speed", {0.0, 10.0}},
                                Case{"size", {5.0, 9.0}}}) {
    for (const std::string& map : Colormap::names()) {
      RenderSettings settings;
      settings.width = 128;
      settings.height = 96;
      settings.overlay = OverlayDef::none();
      settings.colour = mode_case.mode;
      settings.colormap = map;
      settings.range = mode_case.range;
      Renderer renderer(settings);
      const Image image = renderer.render(s);
      const View view = makeView(settings.camera, s, 128, 96, 0, 0, 128, 96);
      const Colormap colormap(map);
      const ColourMode mode = parseColourMode(mode_case.mode);
      for (int i : {a, b, c}) {
        const double v = bodyValue(mode, s, static_cast<std::size_t>(i));
        const double t = (v - mode_case.range.first) / (mode_case.range.second - mode_case.range.first);
        const int entry = std::clamp(static_cast<int>(std::floor(t * 256)), 0, 255);
        expectRgb(pixelAt(image, view, s.x[i], s.y[i]), colormap.entry(entry),
                  std::string(mode_case.mode) + " " + map + " disk " + std::to_string(i));
      }
    }
  }
}

TEST(Photoelastic, DiametralLoadGivesTheTextbookFringeOrder) {
  // Two opposite loads F on a disk of radius R: N = 4 F / (pi R f) at the centre.
  const ContactLoad loads[2] = {{0.0f, 1.0f, 2.0f, 0.0f}, {0.0f, -1.0f, 2.0f, 0.0f}};
  const double radius = 5.0e-3, fringe = 400.0;
  EXPECT_NEAR(fringeOrder(loads, 2, 0.0, 0.0, radius, fringe),
              4.0 * 2.0 / (std::numbers::pi * radius * fringe), 1e-12);
  EXPECT_NEAR(photoelasticIntensity(0.25), 0.5, 1e-12);
  EXPECT_NEAR(photoelasticIntensity(1.0), 0.0, 1e-12);
  // Unloaded: no birefringence, dark.
  EXPECT_EQ(fringeOrder(loads, 0, 0.3, 0.1, radius, fringe), 0.0);
}

TEST(Photoelastic, ShaderMatchesTheFormulaAtTheDiskCentre) {
  // A disk squeezed between floor and lid, F chosen for N = 0.2 at its centre.
  Snapshot s = emptyBox(0.020, 0.015);
  s.wall_top = true;
  const double radius = 7.5e-3, fringe = 500.0;
  const double force = 0.2 * std::numbers::pi * radius * fringe / 4.0;
  const int d = addBody(s, 0.010, 0.0075, radius);
  addContact(s, d, -3, static_cast<float>(force));
  addContact(s, d, -4, static_cast<float>(force));
  const DiskLoads loads = gatherDiskLoads(s);
  ASSERT_EQ(loads.count[0], 2);
  const double n = fringeOrder(loads.loads.data(), 2, 0.0, 0.0, radius, fringe);
  EXPECT_NEAR(n, 0.2, 1e-6);

  RenderSettings settings;
  settings.width = 128;
  settings.height = 96;
  settings.overlay = OverlayDef::none();
  settings.colour = "photoelastic";
  settings.fringe_value = fringe;
  Renderer renderer(settings);
  const Image image = renderer.render(s);
  const View view = makeView(settings.camera, s, 128, 96, 0, 0, 128, 96);
  const int entry = static_cast<int>(photoelasticIntensity(n) * 256);  // 88
  const auto pixel = pixelAt(image, view, s.x[0], s.y[0]);
  const Colormap viridis("viridis");
  // The shader averages four samples within half a pixel of the centre: one entry either way.
  bool matched = false;
  for (int e = entry - 1; e <= entry + 1; ++e) {
    const Rgb8 c = viridis.entry(e);
    matched = matched || (pixel[0] == c[0] && pixel[1] == c[1] && pixel[2] == c[2]);
  }
  EXPECT_TRUE(matched) << "centre pixel " << int{pixel[0]} << "," << int{pixel[1]} << ","
                       << int{pixel[2]} << " is not viridis entry " << entry << " +- 1";
}

TEST(Projectile, MarkerTurnsWithTheBody) {
  Snapshot s = emptyBox(0.040, 0.030);
  const double r = 8.0e-3;
  addBody(s, 0.020, 0.015, r, BodyKind::kProjectile);
  RenderSettings settings;
  settings.width = 128;
  settings.height = 96;
  settings.overlay = OverlayDef::none();
  const View view = makeView(settings.camera, s, 128, 96, 0, 0, 128, 96);
  Renderer renderer(settings);
  // A point up and to the right of the centre lies in the body's first (dark) quadrant at
  // angle 0, and in its fourth (light) quadrant once turned a quarter turn anticlockwise.
  const double px = 0.020 + 0.45 * r, py = 0.015 + 0.45 * r;
  const Image still = renderer.render(s);
  s.angle[0] = static_cast<float>(std::numbers::pi / 2);
  const Image turned = renderer.render(s);
  const auto dark = pixelAt(still, view, px, py), light = pixelAt(turned, view, px, py);
  EXPECT_LT(dark[0], 60);
  EXPECT_GT(light[0], 200);
  // Its colours are its own: neither is the (white) background nor a colour-map colour.
  EXPECT_NE(light[0], 255);
}

TEST(Camera, WindowAndFollowFrameWhatTheySay) {
  Snapshot s = emptyBox(0.24, 0.5);
  addBody(s, 0.03, 0.2, 6.0e-3, BodyKind::kProjectile);
  Camera window;
  window.mode = Camera::Mode::kWindow;
  window.x0 = 0.01;
  window.x1 = 0.03;
  window.y0 = 0.0;
  window.y1 = 0.01;
  const View w = makeView(window, s, 200, 100, 0, 0, 200, 100);
  EXPECT_DOUBLE_EQ(w.pixels_per_metre, 1.0e4);
  EXPECT_NEAR(w.pixelX(0.01), 0.0, 1e-9);
  EXPECT_NEAR(w.pixelY(0.0), 100.0, 1e-9);  // y up in the world, down in the image

  Camera follow;
  follow.mode = Camera::Mode::kFollow;
  follow.follow_width = 0.04;
  const View f = makeView(follow, s, 160, 120, 0, 0, 160, 120);
  EXPECT_NEAR(f.centre_x, 0.03, 1e-12);
  EXPECT_NEAR(f.centre_y, 0.2, 1e-12);
  EXPECT_NEAR(f.pixels_per_metre, 4000.0, 1e-9);
  // Near a side of the box the view shifts to stay inside it rather than show outside.
  s.x[0] = 0.001;
  const View g = makeView(follow, s, 160, 120, 0, 0, 160, 120);
  EXPECT_GT(g.centre_x, 0.001);

  Camera domain;  // the whole box and a 2 % margin
  const View d = makeView(domain, s, 100, 100, 0, 0, 100, 100);
  EXPECT_NEAR(d.pixels_per_metre, 100.0 / (0.5 * 1.04), 1e-9);
  EXPECT_THROW(makeView(Camera{Camera::Mode::kWindow}, s, 10, 10, 0, 0, 10, 10), InputError);
}

TEST(RendererSettings, BadSettingsAreInputErrors) {
  RenderSettings s;
  s.colour = "heat";
  EXPECT_THROW(Renderer{s}, InputError);
  s = {};
  s.colormap = "rainbow";
  EXPECT_THROW(Renderer{s}, InputError);
  s = {};
  s.range = std::pair{1.0, 1.0};
  EXPECT_THROW(Renderer{s}, InputError);
  s = {};
  s.width = 0;
  EXPECT_THROW(Renderer{s}, InputError);
}

}  // namespace
}  // namespace crater::golden
