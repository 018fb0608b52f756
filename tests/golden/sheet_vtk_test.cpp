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
