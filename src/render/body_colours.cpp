#include "render/body_colours.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/bond_order.hpp"
#include "core/errors.hpp"

namespace crater {
namespace {

// |psi6_bar| of every body, over the tessellation of all but the projectiles (0 for those).
std::vector<double> orderValues(const Snapshot& s) {
  DiskSet grains;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != BodyKind::kProjectile) grains.add(s.x[i], s.y[i], s.radius[i]);
  }
  const std::vector<double> order = localOrder(grains);
  std::vector<double> values(s.size(), 0.0);
  for (std::size_t i = 0, k = 0; i < s.size(); ++i) {
    if (s.kind[i] != BodyKind::kProjectile) values[i] = order[k++];
  }
  return values;
}

}  // namespace

ColourMode parseColourMode(const std::string& name) {
  if (name == "force") return ColourMode::kForce;
  if (name == "speed") return ColourMode::kSpeed;
  if (name == "size") return ColourMode::kSize;
  if (name == "photoelastic") return ColourMode::kPhotoelastic;
  if (name == "order") return ColourMode::kOrder;
  throw InputError("unknown colour mode '" + name +
                   "': choose force, speed, size, photoelastic or order");
}

std::string colourModeLabel(ColourMode mode) {
  switch (mode) {
    case ColourMode::kForce: return "contact force, sum |Fn| [N]";
    case ColourMode::kSpeed: return "speed [m/s]";
    case ColourMode::kSize: return "diameter [mm]";
    case ColourMode::kPhotoelastic: return "photoelastic I/I0 [-]";
    case ColourMode::kOrder: return "hexatic order |psi6| [-]";
  }
  return {};
}

double bodyValue(ColourMode mode, const Snapshot& s, std::size_t i) {
  switch (mode) {
    case ColourMode::kForce: return s.contact_force[i];
    case ColourMode::kSpeed: return std::hypot(double{s.vx[i]}, double{s.vy[i]});
    case ColourMode::kSize: return 2.0e3 * s.radius[i];  // diameter [mm]
    case ColourMode::kPhotoelastic: return 0.0;
    case ColourMode::kOrder: return orderValues(s)[i];
  }
  return 0.0;
}

std::pair<double, double> automaticRange(ColourMode mode, const Snapshot& s) {
  if (mode == ColourMode::kPhotoelastic || mode == ColourMode::kOrder) return {0.0, 1.0};
  double low = HUGE_VAL, high = -HUGE_VAL;
  std::vector<double> values;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == BodyKind::kProjectile) continue;
    const double v = bodyValue(mode, s, i);
    if (!std::isfinite(v)) continue;
    low = std::min(low, v);
    high = std::max(high, v);
    if (mode == ColourMode::kForce) values.push_back(v);
  }
  if (!(high >= low)) return {0.0, 1.0};  // no grains
  if (mode == ColourMode::kForce) {
    const double top = percentile(std::move(values), kForceRangePercentile);
    if (top > 0.0) high = top;
  }
  if (mode != ColourMode::kSize) low = 0.0;
  if (!(high > low)) {
    // All equal: centre them in a range, so one value still reads sensibly on the bar.
    const double spread = std::max(std::abs(high) * 0.1, 1e-12);
    return mode == ColourMode::kSize ? std::pair{low - spread, high + spread}
                                     : std::pair{0.0, std::max(high * 2.0, 1e-12)};
  }
  return {low, high};
}

std::pair<double, double> colourRange(ColourMode mode, const RenderSettings& settings,
                                      const Snapshot& snapshot) {
  if (mode == ColourMode::kPhotoelastic) return {0.0, 1.0};
  if (settings.range) {
    if (!(settings.range->second > settings.range->first)) {
      throw InputError("colour range must have its upper end above its lower end");
    }
    if (parseColourScale(settings.colour_scale) == ColourScale::kLog &&
        !(settings.range->first > 0.0)) {
      throw InputError("a log colour scale needs a range that starts above 0");
    }
    return *settings.range;
  }
  std::pair<double, double> range = automaticRange(mode, snapshot);
  if (parseColourScale(settings.colour_scale) == ColourScale::kLog && !(range.first > 0.0)) {
    range.first = range.second * kLogRangeDecades;
  }
  return range;
}

std::string colourBarLabel(ColourMode mode, const RenderSettings& settings) {
  std::string label = colourModeLabel(mode);
  if (mode == ColourMode::kPhotoelastic) return label;
  const bool log = parseColourScale(settings.colour_scale) == ColourScale::kLog;
  if (log) label += ", log";
  if (mode == ColourMode::kForce && (!settings.range || settings.range_is_automatic)) {
    label += ", to " + std::to_string(static_cast<int>(kForceRangePercentile)) + "th pct";
  }
  return label;
}

std::vector<Rgb8> bodyColours(ColourMode mode, const Colormap& colormap,
                              std::pair<double, double> range, const Snapshot& s,
                              ColourScale scale) {
  std::vector<Rgb8> colours(s.size());
  const std::vector<double> order = mode == ColourMode::kOrder ? orderValues(s) : std::vector<double>{};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double value = order.empty() ? bodyValue(mode, s, i) : order[i];
    colours[i] = colormap.at(scaleFraction(scale, value, range.first, range.second));
  }
  return colours;
}

}  // namespace crater
