#include "render/figure_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "render/auto_camera.hpp"
#include "render/body_colours.hpp"
#include "render/force_chain_pass.hpp"
#include "render/overlay_pass.hpp"
#include "render/photoelastic.hpp"
#include "render/renderer.hpp"
#include "render/text_atlas.hpp"

namespace crater {
namespace {

// The settings with the camera and every automatic range fixed over all the snapshots.
RenderSettings commonScales(const std::vector<Snapshot>& snapshots, RenderSettings s) {
  s.camera = fixedCamera(s.camera, s.camera.mode == Camera::Mode::kAuto
                                       ? autoWindow(s.camera, snapshots.front())
                                       : std::nullopt);
  const ColourMode mode = parseColourMode(s.colour);
  if (!s.range && mode != ColourMode::kPhotoelastic) {
    std::pair<double, double> range = colourRange(mode, s, snapshots.front());
    for (const Snapshot& snapshot : snapshots) {
      const auto r = colourRange(mode, s, snapshot);
      range = {std::min(range.first, r.first), std::max(range.second, r.second)};
    }
    s.range = range;
    s.range_is_automatic = true;
  }
  if (mode == ColourMode::kPhotoelastic && !s.fringe_value) {
    double fringe = 0.0;
    for (const Snapshot& snapshot : snapshots) fringe = std::max(fringe, automaticFringeValue(snapshot));
    s.fringe_value = fringe;
  }
  if (s.force_chains && !s.chain_force) {
    double largest = 0.0;
    for (const Snapshot& snapshot : snapshots) largest = std::max(largest, largestNormalForce(snapshot));
    if (largest > 0.0) s.chain_force = largest;
  }
  return s;
}

void blit(const Image& panel, Image& sheet, int x0, int y0) {
  const std::size_t row_bytes = static_cast<std::size_t>(panel.width) * 4;
  for (int y = 0; y < panel.height; ++y) {
    std::memcpy(sheet.rgba.data() + sheet.offset(x0, y0 + y),
                panel.rgba.data() + panel.offset(0, y), row_bytes);
  }
}

// Text drawn on the CPU from the glyph atlas: each pixel blends towards `ink` by the glyph's
// coverage. The title is the one piece of text outside every panel's GL overlay.
void drawText(Image& image, const TextAtlas& atlas, int x, int baseline, const std::string& text,
              std::array<std::uint8_t, 3> ink) {
  int pen = x;
  for (const char c : text) {
    const Glyph& g = atlas.glyph(c);
    for (int row = 0; row < g.height; ++row) {
      for (int col = 0; col < g.width; ++col) {
        const int px = pen + g.bearing_x + col, py = baseline - g.bearing_y + row;
        if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
        const double a =
            atlas.coverage()[static_cast<std::size_t>(g.y + row) * atlas.width() + g.x + col] / 255.0;
        const std::size_t o = image.offset(px, py);
        for (int k = 0; k < 3; ++k) {
          image.rgba[o + k] = static_cast<std::uint8_t>(
              std::lround(image.rgba[o + k] * (1.0 - a) + ink[static_cast<std::size_t>(k)] * a));
        }
      }
    }
    pen += g.advance;
  }
}

// The header band: the sheet's title centred, the colour bar's title right-aligned over
// the bar's strip, on one line when they keep a gap between them, else on two.
struct HeaderBand {
  int height = 0;
  int title_baseline = 0, bar_title_baseline = 0;
};

HeaderBand placeHeader(int sheet_width, const TextAtlas* title_font, const std::string& title,
                       const TextAtlas& bar_font, const std::string& bar_title) {
  HeaderBand band;
  const int title_h = title_font ? title_font->lineHeight() * 3 / 2 : 0;
  const int bar_h = bar_title.empty() ? 0 : bar_font.lineHeight() * 3 / 2;
  const int gap = bar_font.lineHeight();
  const int title_right = title_font ? (sheet_width + title_font->textWidth(title)) / 2 : 0;
  const int bar_left = sheet_width - gap / 2 - bar_font.textWidth(bar_title);
  const bool one_line = title_h == 0 || bar_h == 0 || title_right + gap <= bar_left;
  band.height = one_line ? std::max(title_h, bar_h) : title_h + bar_h;
  if (title_font) band.title_baseline = (title_h + title_font->ascender()) / 2;
  const int bar_top = one_line ? (band.height - bar_h) / 2 : title_h;
  band.bar_title_baseline = bar_top + (bar_h + bar_font.ascender()) / 2;
  return band;
}

}  // namespace

std::string panelLetter(int k) {
  std::string letters;
  for (int n = k + 1; n > 0; n = (n - 1) / 26) letters.insert(letters.begin(), char('a' + (n - 1) % 26));
  return "(" + letters + ") ";
}

Image renderSheet(const std::vector<Snapshot>& snapshots, const RenderSettings& per_panel,
                  const SheetOptions& options) {
  if (snapshots.empty()) throw InputError("a figure sheet needs at least one snapshot");
  if (options.gap < 0) throw InputError("sheet gap must be >= 0 px");
  if (options.columns < 0) throw InputError("sheet columns must be >= 0");
  RenderSettings panel = commonScales(snapshots, per_panel);
  const bool colour_bar = panel.overlay.colour_bar;
  panel.overlay.time = true;  // every panel says when it is
  panel.overlay.colour_bar = false;

  const int n = static_cast<int>(snapshots.size());
  const int columns = options.columns > 0 ? std::min(options.columns, n) : n;
  const int rows = (n + columns - 1) / columns;
  RenderSettings with_bar = panel;
  with_bar.overlay.colour_bar = colour_bar;
  const int strip = colour_bar ? colourBarStripWidth(with_bar, snapshots.back()) : 0;
  with_bar.width = panel.width + strip;

  Renderer renderer(panel);
  std::vector<Image> images(static_cast<std::size_t>(n));
  std::string bar_title;
  for (int k = 0; k < n; ++k) {
    OverlayDef parts = OverlayDef::none();
    parts.time = true;
    parts.scale_bar = panel.overlay.scale_bar && k == 0;
    if (options.letters) parts.time_prefix = panelLetter(k);
    if (static_cast<std::size_t>(k) < options.captions.size()) {
      parts.time_prefix += options.captions[static_cast<std::size_t>(k)];
    }
    const Snapshot& snapshot = snapshots[static_cast<std::size_t>(k)];
    Image& image = images[static_cast<std::size_t>(k)];
    if (k == columns - 1 && strip > 0) {
      parts.colour_bar = true;
      parts.colour_bar_title = false;  // it goes in the header band
      Renderer bar_renderer(with_bar);  // wider: the same scale as the others plus the strip
      bar_renderer.render(snapshot, parts, image);
      bar_title = bar_renderer.colourBarTitle();
    } else {
      renderer.render(snapshot, parts, image);
    }
  }

  const std::string font = panel.font.empty() ? TextAtlas::defaultFontPath() : panel.font;
  std::optional<TextAtlas> title_font;
  if (!options.title.empty()) title_font.emplace(font, std::lround(1.25 * overlayFontSize(panel.height)));
  const TextAtlas bar_font(font, overlayFontSize(panel.height));
  const int width = columns * panel.width + (columns - 1) * options.gap + strip;
  const HeaderBand band =
      placeHeader(width, title_font ? &*title_font : nullptr, options.title, bar_font, bar_title);
  Image sheet(width, band.height + rows * panel.height + (rows - 1) * options.gap);
  const std::array<std::uint8_t, 3> background = backgroundOf(panel);
  for (std::size_t p = 0; p < sheet.rgba.size(); p += 4) {
    for (std::size_t c = 0; c < 3; ++c) sheet.rgba[p + c] = background[c];
    sheet.rgba[p + 3] = 255;
  }
  for (int k = 0; k < n; ++k) {
    blit(images[static_cast<std::size_t>(k)], sheet, (k % columns) * (panel.width + options.gap),
         band.height + (k / columns) * (panel.height + options.gap));
  }
  const double luma = 0.2126 * background[0] + 0.7152 * background[1] + 0.0722 * background[2];
  const std::array<std::uint8_t, 3> ink =
      luma > 128 ? std::array<std::uint8_t, 3>{25, 25, 28} : std::array<std::uint8_t, 3>{235, 235, 235};
  if (title_font) {
    const int x = std::max(0, (sheet.width - title_font->textWidth(options.title)) / 2);
    drawText(sheet, *title_font, x, band.title_baseline, options.title, ink);
  }
  if (!bar_title.empty()) {
    const int x = std::max(0, sheet.width - bar_font.lineHeight() / 2 - bar_font.textWidth(bar_title));
    drawText(sheet, bar_font, x, band.bar_title_baseline, bar_title, ink);
  }
  return sheet;
}

}  // namespace crater
