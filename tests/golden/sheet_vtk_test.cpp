// The figure sheet (panels side by side on one scale, each with its time) and the VTK export.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "golden/golden_compare.hpp"
#include "golden/golden_scenes.hpp"
#include "render/figure_sheet.hpp"
#include "render/renderer.hpp"
#include "render/vtk_export.hpp"

namespace crater::golden {
namespace {

std::vector<Snapshot> fallingProjectile() {
  std::vector<Snapshot> frames;
  for (int k = 0; k < 3; ++k) {
    Snapshot s = pile(0.4f * static_cast<float>(k));
    s.time = 1.0e-3 * k;
    s.y.back() += 0.004 * (2 - k);  // the projectile comes down onto the pile
    for (auto& c : s.contacts) c.normal_force *= static_cast<float>(1 + k);
    for (auto& f : s.contact_force) f *= static_cast<float>(1 + k);
    frames.push_back(s);
  }
  return frames;
}

TEST(FigureSheet, ThreePanelsOnOneScale) {
  RenderSettings panel;
  panel.width = 160;
  panel.height = 128;
  panel.force_chains = true;
  panel.overlay = {};
  const Image sheet = renderSheet(fallingProjectile(), panel, {4});
  // Three panels, two gaps and the colour bar's strip on the right.
  EXPECT_GT(sheet.width, 3 * 160 + 2 * 4);
  EXPECT_EQ(sheet.height, 128);
  EXPECT_TRUE(matchesGolden(sheet, "sheet_three_panels"));
}

TEST(FigureSheet, LetteredRowsWithATitleAndOneColourBar) {
  RenderSettings panel;
  panel.width = 160;
  panel.height = 128;
  panel.overlay = {};
  panel.camera.mode = Camera::Mode::kAuto;
  SheetOptions options;
  options.gap = 4;
  options.columns = 2;
  options.title = "Pile, three times";
  std::vector<Snapshot> four = fallingProjectile();
  four.push_back(four.back());
  const Image sheet = renderSheet(four, panel, options);
  const int band = sheet.height - (2 * 128 + 4);
  EXPECT_GT(band, 10);  // the title's band above two rows of panels
  EXPECT_GT(sheet.width, 2 * 160 + 4);  // two columns and the one colour bar strip
  EXPECT_TRUE(matchesGolden(sheet, "sheet_lettered_rows"));

  // The letters: against the same sheet without them, only the time stamps' boxes differ,
  // in every panel, and only in its top-left corner.
  options.letters = false;
  const Image plain = renderSheet(four, panel, options);
  ASSERT_EQ(plain.width, sheet.width);
  for (int k = 0; k < 4; ++k) {
    const int x0 = (k % 2) * (160 + 4), y0 = band + (k / 2) * (128 + 4);
    int differing = 0, outside = 0;
    for (int y = y0; y < y0 + 128; ++y) {
      for (int x = x0; x < x0 + 160; ++x) {
        if (sheet.pixel(x, y) == plain.pixel(x, y)) continue;
        ++differing;
        if (y > y0 + 20 || x > x0 + 110) ++outside;
      }
    }
    EXPECT_GT(differing, 20) << "panel " << k << " has no letter";
    EXPECT_EQ(outside, 0) << "panel " << k;
  }
  EXPECT_EQ(panelLetter(0), "(a) ");
  EXPECT_EQ(panelLetter(25), "(z) ");
  EXPECT_EQ(panelLetter(26), "(aa) ");
}

TEST(FigureSheet, NeedsSnapshots) {
  EXPECT_THROW(renderSheet({}, RenderSettings{}), InputError);
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(VtkExport, SeriesOfPolyDataWithEveryField) {
  const auto dir = scratchDir("vtk_series");
  const auto pvd = exportVtkSeries(fallingProjectile(), dir);
  EXPECT_EQ(pvd.filename(), "bodies.pvd");
  const std::string collection = slurp(pvd);
  EXPECT_NE(collection.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(collection.find("timestep=\"0.002\" part=\"0\" file=\"bodies_00002.vtp\""),
            std::string::npos);
  const std::string vtp = slurp(dir / "bodies_00000.vtp");
  EXPECT_NE(vtp.find("NumberOfPoints=\"11\""), std::string::npos);
  for (const char* field : {"\"position\"", "\"radius\"", "\"velocity\"", "\"omega\"",
                            "\"contact_force\"", "\"kind\"", "\"id\"", "\"connectivity\""}) {
    EXPECT_NE(vtp.find(field), std::string::npos) << field;
  }
  // The projectile is body 10: kind 1, velocity (0, -3, 0).
  EXPECT_NE(vtp.find("0 -3 0"), std::string::npos);
  EXPECT_NE(vtp.find("</VTKFile>"), std::string::npos);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos);
  }
}

}  // namespace
}  // namespace crater::golden
