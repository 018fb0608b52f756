// A figure sheet: N snapshots side by side in one picture, each panel labelled with its time,
// on one colour scale, like the seed paper's impact sequences (Figures 1 and 3).
#pragma once

#include <vector>

#include "core/snapshot.hpp"
#include "render/image.hpp"
#include "render/render_settings.hpp"

namespace crater {

struct SheetOptions {
  int gap = 8;  ///< background between panels [px]
};

/// Renders each snapshot as a per_panel.width x height panel, left to right. Every panel has
/// its time stamp; the first also the scale bar (when per_panel.overlay.scale_bar) and the
/// last the colour bar (when per_panel.overlay.colour_bar), in a strip added to its right so
/// every panel keeps the same scale. Automatic ranges (colour, chain force, fringe value)
/// are taken over all the snapshots, so one colour means one value across the sheet.
/// Throws InputError for no snapshots or bad settings.
Image renderSheet(const std::vector<Snapshot>& snapshots, const RenderSettings& per_panel,
                  const SheetOptions& options = {});

}  // namespace crater
