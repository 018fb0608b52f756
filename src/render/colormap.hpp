// Perceptually uniform colour maps (viridis, inferno, magma, cividis), tabulated at 256
// entries as in matplotlib, a linear grey, and the mapping of a value onto them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace crater {

using Rgb8 = std::array<std::uint8_t, 3>;

class Colormap {
 public:
  static constexpr int kEntries = 256;

  /// "viridis", "inferno", "magma", "cividis" or "grey"; throws InputError naming the choices.
  explicit Colormap(std::string_view name);

  /// The table entry for a fraction t of the range: entry floor(t * 256) clamped to
  /// [0, 255], as matplotlib does; NaN gives entry 0.
  Rgb8 at(double t) const;
  /// The colour of value v in [low, high] (a degenerate range maps everything to entry 0).
  Rgb8 map(double v, double low, double high) const;
  /// Table entry i in [0, 255].
  Rgb8 entry(int i) const;

  const std::string& name() const { return name_; }
  static std::vector<std::string> names();

 private:
  std::string name_;
  const std::uint32_t* table_ = nullptr;  ///< 256 entries 0xRRGGBB
};

/// The map a colour mode is drawn with: `colormap` itself, or for "auto" grey for
/// "photoelastic" (the dark-field light on black) and viridis for every other mode.
std::string colormapFor(const std::string& colour, const std::string& colormap);

/// The tables, defined in colormap_tables.cpp; nullptr for an unknown name.
const std::uint32_t* colormapTable(std::string_view name);

}  // namespace crater
