// A figure sheet: N snapshots in one picture, in a row or in rows, each panel lettered (a),
// (b)... with its time, on one colour scale and one camera window, like the seed paper's impact
// sequences (Figures 1 and 3) or a spin study's row of runs at one time.
#pragma once

#include <string>
#include <vector>

#include "core/snapshot.hpp"
#include "render/image.hpp"
#include "render/render_settings.hpp"

namespace crater {

struct SheetOptions {
  int gap = 8;       ///< background between panels [px]
  int columns = 0;   ///< panels a row, filled left to right, top to bottom; 0: one row
  bool letters = true;  ///< "(a) ", "(b) "... before each panel's time stamp
  /// Per panel, after the letter and before the time ("omega = -1000 rad/s, "); may be empty.
  std::vector<std::string> captions;
  std::string title;  ///< centred in a band above the panels (which the colour bar's title shares)
};

/// Renders each snapshot as a per_panel.width x height panel. Every panel has its letter and
/// time stamp; the first panel alone the scale bar (when per_panel.overlay.scale_bar), and the
/// sheet one colour bar (when per_panel.overlay.colour_bar), in a strip right of the top row's
/// last panel, so every panel keeps the same scale; the bar's title goes in the band above
/// the panels, right-aligned over the strip, where it covers no panel. An auto camera is fixed to the first
/// snapshot's window (autoWindow), and automatic ranges (colour, chain force, fringe value)
/// are taken over all the snapshots, so one colour means one value and one pixel one length
/// across the sheet. Throws InputError for no snapshots or bad settings.
Image renderSheet(const std::vector<Snapshot>& snapshots, const RenderSettings& per_panel,
                  const SheetOptions& options = {});

/// "(a) ", "(b) "... "(z) ", "(aa) "...: the letter of panel k (from 0).
std::string panelLetter(int k);

}  // namespace crater
