// The figure sheet (panels side by side on one scale, each with its time) and the VTK export.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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
  SheetOptions options;
  options.gap = 4;
  const Image sheet = renderSheet(fallingProjectile(), panel, options);
  // Three panels, two gaps and the colour bar's strip on the right, under the band that
  // holds the bar's title.
  EXPECT_GT(sheet.width, 3 * 160 + 2 * 4);
  EXPECT_GT(sheet.height, 128);
  EXPECT_LE(sheet.height, 128 + 24);
  EXPECT_TRUE(matchesGolden(sheet, "sheet_three_panels"));
}

// The colour bar's title sits in the band above the panels: every panel's pixels are those
// of the same sheet without a colour bar, the last one's included, and the band's right end,
// over the strip, has the title's ink.
TEST(FigureSheet, ColourBarTitleCoversNoPanel) {
  RenderSettings panel;
  panel.width = 160;
  panel.height = 128;
  panel.overlay = {};
  SheetOptions options;
  options.gap = 4;
  const Image with_bar = renderSheet(fallingProjectile(), panel, options);
  panel.overlay.colour_bar = false;
  const Image without = renderSheet(fallingProjectile(), panel, options);
  const int band = with_bar.height - 128;
  ASSERT_EQ(without.height, 128);  // no bar, no title: no band
  ASSERT_GT(band, 0);
  for (int k = 0; k < 3; ++k) {
    int differing = 0;
    for (int y = 0; y < 128; ++y) {
      for (int x = k * (160 + 4); x < k * (160 + 4) + 160; ++x) {
        if (with_bar.pixel(x, band + y) != without.pixel(x, y)) ++differing;
      }
    }
    EXPECT_EQ(differing, 0) << "panel " << k;
  }
  const auto background = with_bar.pixel(0, 0);
  int ink = 0;
  for (int y = 0; y < band; ++y) {
    for (int x = with_bar.width - 40; x < with_bar.width; ++x) ink += with_bar.pixel(x, y) != background;
  }
  EXPECT_GT(ink, 20);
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

// The numbers of the DataArray called `name` in a .vtp text (empty if there is none).
std::vector<double> dataArrayValues(const std::string& vtp, const std::string& name) {
  const std::size_t tag = vtp.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) return {};
  const std::size_t begin = vtp.find('>', tag) + 1;
  const std::size_t end = vtp.find("</DataArray>", begin);
  std::istringstream in(vtp.substr(begin, end - begin));
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

// Each field of each body, as the snapshot holds it: floats written with 9 significant
// digits read back exactly; positions (doubles) are rounded to those digits, so within half a
// unit of the ninth, 5e-9 relative.
void expectFieldsOf(const Snapshot& s, const std::string& vtp) {
  const std::size_t n = s.size();
  const auto position = dataArrayValues(vtp, "position");
  const auto velocity = dataArrayValues(vtp, "velocity");
  const auto radius = dataArrayValues(vtp, "radius");
  const auto omega = dataArrayValues(vtp, "omega");
  const auto angle = dataArrayValues(vtp, "angle");
  const auto force = dataArrayValues(vtp, "contact_force");
  const auto kind = dataArrayValues(vtp, "kind");
  const auto id = dataArrayValues(vtp, "id");
  const auto connectivity = dataArrayValues(vtp, "connectivity");
  const auto offsets = dataArrayValues(vtp, "offsets");
  ASSERT_EQ(position.size(), 3 * n);
  ASSERT_EQ(velocity.size(), 3 * n);
  for (const auto* field : {&radius, &omega, &angle, &force, &kind, &id, &connectivity, &offsets}) {
    ASSERT_EQ(field->size(), n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(testing::Message() << "body " << i << " at t = " << s.time);
    EXPECT_NEAR(position[3 * i], s.x[i], 5e-9 * std::abs(s.x[i]));
    EXPECT_NEAR(position[3 * i + 1], s.y[i], 5e-9 * std::abs(s.y[i]));
    EXPECT_EQ(position[3 * i + 2], 0.0);
    EXPECT_EQ(static_cast<float>(velocity[3 * i]), s.vx[i]);
    EXPECT_EQ(static_cast<float>(velocity[3 * i + 1]), s.vy[i]);
    EXPECT_EQ(velocity[3 * i + 2], 0.0);
    EXPECT_EQ(static_cast<float>(radius[i]), s.radius[i]);
    EXPECT_EQ(static_cast<float>(omega[i]), s.omega[i]);
    EXPECT_EQ(static_cast<float>(angle[i]), s.angle[i]);
    EXPECT_EQ(static_cast<float>(force[i]), s.contact_force[i]);
    EXPECT_EQ(kind[i], static_cast<double>(s.kind[i]));
    EXPECT_EQ(id[i], static_cast<double>(s.id[i]));
    EXPECT_EQ(connectivity[i], static_cast<double>(i));  // one vertex cell a body
    EXPECT_EQ(offsets[i], static_cast<double>(i + 1));
  }
}

TEST(VtkExport, SeriesOfPolyDataWithEveryField) {
  std::vector<Snapshot> frames = fallingProjectile();
  // Spins distinct per body and frame, so a field taken from the wrong body or frame shows.
  for (std::size_t k = 0; k < frames.size(); ++k) {
    for (std::size_t i = 0; i < frames[k].size(); ++i) {
      frames[k].omega[i] = 10.0f * static_cast<float>(i) - 3.25f * static_cast<float>(k + 1);
    }
  }
  const auto dir = scratchDir("vtk_series");
  const auto pvd = exportVtkSeries(frames, dir);
  EXPECT_EQ(pvd.filename(), "bodies.pvd");
  const std::string collection = slurp(pvd);
  EXPECT_NE(collection.find("type=\"Collection\""), std::string::npos);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    SCOPED_TRACE(testing::Message() << "frame " << k);
    char name[32];
    std::snprintf(name, sizeof name, "bodies_%05zu.vtp", k);
    std::ostringstream entry;
    entry.precision(9);
    entry << "timestep=\"" << frames[k].time << "\" part=\"0\" file=\"" << name << "\"";
    EXPECT_NE(collection.find(entry.str()), std::string::npos) << entry.str();
    const std::string vtp = slurp(dir / name);
    EXPECT_NE(vtp.find("NumberOfPoints=\"11\""), std::string::npos);
    const auto time = dataArrayValues(vtp, "TimeValue");
    ASSERT_EQ(time.size(), 1u);
    EXPECT_NEAR(time[0], frames[k].time, 1e-12);
    expectFieldsOf(frames[k], vtp);
    EXPECT_NE(vtp.find("</VTKFile>"), std::string::npos);
  }
  for (const auto& file : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(file.path().string().find(".tmp"), std::string::npos);
  }
}

}  // namespace
}  // namespace crater::golden
