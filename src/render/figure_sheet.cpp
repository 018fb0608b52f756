#include "render/figure_sheet.hpp"

#include <algorithm>
#include <cstring>

#include "core/errors.hpp"
#include "render/body_colours.hpp"
#include "render/force_chain_pass.hpp"
#include "render/photoelastic.hpp"
#include "render/renderer.hpp"

namespace crater {
namespace {

// The settings with every automatic range fixed to its value over all the snapshots.
RenderSettings commonScales(const std::vector<Snapshot>& snapshots, RenderSettings s) {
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

void blit(const Image& panel, Image& sheet, int x0) {
  const std::size_t row_bytes = static_cast<std::size_t>(panel.width) * 4;
  for (int y = 0; y < panel.height; ++y) {
    std::memcpy(sheet.rgba.data() + sheet.offset(x0, y), panel.rgba.data() + panel.offset(0, y),
                row_bytes);
  }
}

}  // namespace

Image renderSheet(const std::vector<Snapshot>& snapshots, const RenderSettings& per_panel,
                  const SheetOptions& options) {
  if (snapshots.empty()) throw InputError("a figure sheet needs at least one snapshot");
  if (options.gap < 0) throw InputError("sheet gap must be >= 0 px");
  RenderSettings panel = commonScales(snapshots, per_panel);
  const bool colour_bar = panel.overlay.colour_bar;
  panel.overlay.time = true;  // every panel says when it is
  panel.overlay.colour_bar = false;

  RenderSettings last = panel;
  last.overlay.colour_bar = colour_bar;
  const int strip = colour_bar ? colourBarStripWidth(last, snapshots.back()) : 0;
  last.width = panel.width + strip;

  const int n = static_cast<int>(snapshots.size());
  Image sheet(n * panel.width + (n - 1) * options.gap + strip, panel.height);
  for (std::size_t p = 0; p < sheet.rgba.size(); p += 4) {
    for (std::size_t c = 0; c < 3; ++c) sheet.rgba[p + c] = backgroundOf(panel)[c];
    sheet.rgba[p + 3] = 255;
  }
  Renderer renderer(panel);
  Image image;
  const bool scale_bar = panel.overlay.scale_bar;
  for (int k = 0; k < n; ++k) {
    const bool is_last = k == n - 1;
    OverlayDef parts{true, scale_bar && k == 0, false};
    if (is_last && strip > 0) {
      parts.colour_bar = true;
      Renderer with_bar(last);  // wider: the same scale as the others plus the strip
      with_bar.render(snapshots[static_cast<std::size_t>(k)], parts, image);
    } else {
      renderer.render(snapshots[static_cast<std::size_t>(k)], parts, image);
    }
    blit(image, sheet, k * (panel.width + options.gap));
  }
  return sheet;
}

}  // namespace crater
