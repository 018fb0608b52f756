#include "render/colour_scale.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "render/overlay_pass.hpp"

namespace crater {

ColourScale parseColourScale(const std::string& name) {
  if (name == "linear") return ColourScale::kLinear;
  if (name == "log") return ColourScale::kLog;
  throw InputError("unknown colour scale '" + name + "': choose linear or log");
}

double scaleFraction(ColourScale scale, double v, double low, double high) {
  if (scale == ColourScale::kLinear) return (v - low) / (high - low);
  if (!(v > 0.0)) return 0.0;
  return std::log(v / low) / std::log(high / low);
}

std::vector<double> scaleTicks(ColourScale scale, double low, double high) {
  if (scale == ColourScale::kLinear) return niceTicks(low, high, 4);
  std::vector<double> ticks;
  if (!(low > 0.0 && high > low)) return ticks;
  const int first = static_cast<int>(std::ceil(std::log10(low) - 1e-9));
  const int last = static_cast<int>(std::floor(std::log10(high) + 1e-9));
  const bool few = last - first < 1;
  for (int k = first - 1; k <= last; ++k) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && !few) continue;
      const double t = m * std::pow(10.0, k);
      if (t >= low * (1 - 1e-9) && t <= high * (1 + 1e-9)) ticks.push_back(t);
    }
  }
  return ticks;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double position = p / 100.0 * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double f = position - static_cast<double>(below);
  return values[below] + f * (values[above] - values[below]);
}

}  // namespace crater
