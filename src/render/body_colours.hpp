// The colour modes: from a snapshot to one value per body, its range and its colour-bar
// label, and from there to a colour per body through the colour map.
#pragma once

#include <string>
#include <vector>

#include "core/snapshot.hpp"
#include "render/colormap.hpp"
#include "render/colour_scale.hpp"
#include "render/render_settings.hpp"

namespace crater {

enum class ColourMode { kForce, kSpeed, kSize, kPhotoelastic, kOrder };

/// "force", "speed", "size", "photoelastic" or "order"; throws InputError naming the choices.
ColourMode parseColourMode(const std::string& name);

/// The colour bar's title, unit included: "contact force: sum of |Fn| [N]".
std::string colourModeLabel(ColourMode mode);

/// The value that colours body i, in the mode's display unit: N, m/s, mm (diameter).
/// Photoelastic has no single value per disk (it varies inside the disk) and gives 0. Order
/// is |psi6_bar| (analysis/bond_order.hpp) over the grains' radical tessellation, which this
/// call builds: bodyColours builds it once for all bodies.
double bodyValue(ColourMode mode, const Snapshot& snapshot, std::size_t i);

/// The automatic range over the grains and other non-projectile bodies: [0, P] for force,
/// with P the kForceRangePercentile-th percentile of the per-disk forces (the largest where
/// that is 0: fewer than one disk in a hundred loaded), so the few strongest disks saturate
/// and the chains stand out; [0, max] for speed, [min, max] for size (widened when all are
/// equal), [0, 1] for photoelastic and order. A function of the snapshot alone, so a frame drawn live,
/// after a resume, by `crater render` or by `crater view` from the same state has one range.
std::pair<double, double> automaticRange(ColourMode mode, const Snapshot& snapshot);

/// The range in use: settings.range when given, else automatic; on a log scale an automatic
/// lower end of 0 becomes kLogRangeDecades times the upper end, and a given range must
/// start above 0 (InputError).
std::pair<double, double> colourRange(ColourMode mode, const RenderSettings& settings,
                                      const Snapshot& snapshot);

/// The colour bar's title: the mode's label, the scale when log, and, for an automatic force
/// range, the percentile it ends at: "contact force, sum |Fn| [N], log, to 99th pct".
std::string colourBarLabel(ColourMode mode, const RenderSettings& settings);

/// One colour per body (the projectile's entry is unused: it has its own pass).
std::vector<Rgb8> bodyColours(ColourMode mode, const Colormap& colormap,
                              std::pair<double, double> range, const Snapshot& snapshot,
                              ColourScale scale = ColourScale::kLinear);

}  // namespace crater
