// Force contrast: the automatic force range ends at the 99th percentile of the per-disk
// forces (hand-computed here), the log scale puts known forces at known colour-map entries,
// the colour bar's ticks follow the scale, and the range is a function of the state alone, so
// a stored state gives the range its live snapshot gave.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "golden/golden_compare.hpp"
#include "golden/golden_scenes.hpp"
#include "io/state_store.hpp"
#include "render/body_colours.hpp"
#include "render/camera.hpp"
#include "render/colour_scale.hpp"
#include "render/renderer.hpp"

namespace crater::golden {
namespace {

/// 100 disks of 1 mm radius in a 10 x 10 grid (20 x 20 mm box); disk k (k = 0..99) carries
/// k + 1 N on the floor wall.
Snapshot hundredForces() {
  Snapshot s = emptyBox(0.020, 0.020);
  const std::vector<int> grains = addGrid(s, 10, 10, 1.0e-3);
  for (int k = 0; k < 100; ++k) addContact(s, grains[k], -3, static_cast<float>(k + 1));
  return s;
}

TEST(ForceContrast, PercentileIsInterpolatedBetweenSortedValues) {
  // Sorted 1..100: position 0.99 * 99 = 98.01, between 99 and 100.
  std::vector<double> values;
  for (int k = 100; k >= 1; --k) values.push_back(k);
  EXPECT_NEAR(percentile(values, 99.0), 99.01, 1e-12);
  EXPECT_NEAR(percentile(values, 50.0), 50.5, 1e-12);
  EXPECT_EQ(percentile({7.0}, 99.0), 7.0);
  EXPECT_TRUE(std::isnan(percentile({}, 99.0)));
}

TEST(ForceContrast, AutomaticForceRangeEndsAtThe99thPercentile) {
  const Snapshot s = hundredForces();
  const auto range = automaticRange(ColourMode::kForce, s);
  EXPECT_EQ(range.first, 0.0);
  EXPECT_NEAR(range.second, 99.01, 1e-5);  // not the largest, 100 N
  // Fewer than one disk in a hundred loaded: the percentile is 0, the largest is used.
  Snapshot sparse = emptyBox(0.020, 0.020);
  for (int k = 0; k < 200; ++k) addBody(sparse, 0.001 + 0.0001 * k, 0.001, 1.0e-4);
  addContact(sparse, 0, -3, 3.0f);
  EXPECT_NEAR(automaticRange(ColourMode::kForce, sparse).second, 3.0, 1e-6);
  // The label says where the top is; a given range says nothing of percentiles.
  RenderSettings settings;
  EXPECT_NE(colourBarLabel(ColourMode::kForce, settings).find("99th pct"), std::string::npos);
  settings.range = std::pair{0.0, 5.0};
  EXPECT_EQ(colourBarLabel(ColourMode::kForce, settings).find("pct"), std::string::npos);
}

TEST(ForceContrast, DisksOfKnownForceHaveTheirColourUnderThePercentileRange) {
  const Snapshot s = hundredForces();
  RenderSettings settings;
  settings.width = 200;
  settings.height = 200;
  settings.overlay = OverlayDef::none();
  Renderer renderer(settings);
  const Image image = renderer.render(s);
  const View view = makeView(settings.camera, s, 200, 200, 0, 0, 200, 200);
  const Colormap viridis("viridis");
  // Disk k has k + 1 N; entry floor(256 * F / 99.01), and 255 above the top.
  for (int k : {0, 24, 49, 98, 99}) {
    const double f = k + 1;
    const int entry = std::min(255, static_cast<int>(std::floor(256.0 * f / 99.01)));
    const auto pixel = image.pixel(static_cast<int>(view.pixelX(s.x[k])),
                                   static_cast<int>(view.pixelY(s.y[k])));
    const Rgb8 expected = viridis.entry(entry);
    EXPECT_EQ(pixel[0], expected[0]) << "disk " << k;
    EXPECT_EQ(pixel[1], expected[1]) << "disk " << k;
    EXPECT_EQ(pixel[2], expected[2]) << "disk " << k;
  }
}

TEST(ForceContrast, LogScalePutsKnownForcesAtKnownEntries) {
  // Range 0.01..10 N, three decades: 0.1 N is a third of the way (entry floor(256/3) = 85),
  // 1 N two thirds (170), 10 N the top (255), 0.001 N below the bottom (0).
  Snapshot s = emptyBox(0.040, 0.010);
  const double r = 4.0e-3;
  const float forces[4] = {0.1f, 1.0f, 10.0f, 0.001f};
  const int entries[4] = {85, 170, 255, 0};
  for (int k = 0; k < 4; ++k) addContact(s, addBody(s, 0.005 + 0.010 * k, 0.005, r), -3, forces[k]);
  for (const char* map : {"viridis", "magma"}) {
    RenderSettings settings;
    settings.width = 160;
    settings.height = 40;
    settings.overlay = OverlayDef::none();
    settings.colormap = map;
    settings.colour_scale = "log";
    settings.range = std::pair{0.01, 10.0};
    Renderer renderer(settings);
    const Image image = renderer.render(s);
    const View view = makeView(settings.camera, s, 160, 40, 0, 0, 160, 40);
    const Colormap colormap(map);
    for (int k = 0; k < 4; ++k) {
      const auto pixel = image.pixel(static_cast<int>(view.pixelX(s.x[k])),
                                     static_cast<int>(view.pixelY(s.y[k])));
      const Rgb8 expected = colormap.entry(entries[k]);
      EXPECT_EQ(pixel[0], expected[0]) << map << " disk " << k;
      EXPECT_EQ(pixel[1], expected[1]) << map << " disk " << k;
      EXPECT_EQ(pixel[2], expected[2]) << map << " disk " << k;
    }
  }
  // An automatic log range spans three decades below the percentile; a given one must be > 0.
  RenderSettings log;
  log.colour_scale = "log";
  const auto range = colourRange(ColourMode::kForce, log, hundredForces());
  EXPECT_NEAR(range.first, 99.01e-3, 1e-7);
  log.range = std::pair{0.0, 1.0};
  EXPECT_THROW(colourRange(ColourMode::kForce, log, s), InputError);
  log.colour_scale = "cubic";
  EXPECT_THROW(Renderer{log}, InputError);
}

TEST(ForceContrast, LogTicksArePowersOfTen) {
  EXPECT_EQ(scaleTicks(ColourScale::kLog, 0.0099, 10.0), (std::vector<double>{0.01, 0.1, 1.0, 10.0}));
  // Under two decades: 1, 2 and 5 times the powers.
  const std::vector<double> few = scaleTicks(ColourScale::kLog, 1.5, 60.0);
  EXPECT_EQ(few, (std::vector<double>{2.0, 5.0, 10.0, 20.0, 50.0}));
  EXPECT_NEAR(scaleFraction(ColourScale::kLog, 1.0, 0.01, 100.0), 0.5, 1e-12);
  EXPECT_EQ(scaleFraction(ColourScale::kLog, 0.0, 0.01, 100.0), 0.0);
}

TEST(ForceContrast, StoredStateGivesTheRangeOfItsSnapshot) {
  // The range is a function of the state alone: the state a run stores gives the frame that
  // crater render or crater view draws from it the range the live frame had.
  const Snapshot s = hundredForces();
  const std::filesystem::path file = scratchDir("force-contrast") / "state.bin";
  writeState(file, s);
  const Snapshot back = readState(file);
  RenderSettings settings;
  EXPECT_EQ(colourRange(ColourMode::kForce, settings, back),
            colourRange(ColourMode::kForce, settings, s));
}

TEST(ForceContrast, OverlayWithLogColourBar) {
  RenderSettings s;
  s.width = 256;
  s.height = 160;
  s.colour_scale = "log";
  s.colormap = "inferno";
  Renderer renderer(s);
  EXPECT_TRUE(matchesGolden(renderer.render(pile()), "pile_overlay_log"));
}

}  // namespace
}  // namespace crater::golden
