#include "render/colormap.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace crater {

std::vector<std::string> Colormap::names() {
  return {"viridis", "inferno", "magma", "cividis", "grey"};
}

std::string colormapFor(const std::string& colour, const std::string& colormap) {
  if (colormap != "auto") return colormap;
  return colour == "photoelastic" ? "grey" : "viridis";
}

Colormap::Colormap(std::string_view name) : name_(name), table_(colormapTable(name)) {
  if (table_ == nullptr) {
    throw InputError("unknown colour map '" + std::string(name) +
                     "': choose viridis, inferno, magma, cividis or grey");
  }
}

Rgb8 Colormap::entry(int i) const {
  const std::uint32_t c = table_[i < 0 ? 0 : (i >= kEntries ? kEntries - 1 : i)];
  return {static_cast<std::uint8_t>(c >> 16), static_cast<std::uint8_t>((c >> 8) & 0xff),
          static_cast<std::uint8_t>(c & 0xff)};
}

Rgb8 Colormap::at(double t) const {
  if (!(t > 0.0)) return entry(0);  // also NaN
  if (t >= 1.0) return entry(kEntries - 1);
  return entry(static_cast<int>(t * kEntries));
}

Rgb8 Colormap::map(double v, double low, double high) const {
  if (!(high > low)) return entry(0);
  return at((v - low) / (high - low));
}

}  // namespace crater
