#include "analysis/free_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crater {

std::vector<double> columnTops(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<double>& r, double x0, double half_width) {
  double diameter_sum = 0.0;
  std::size_t inside = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::abs(x[k] - x0) <= half_width) {
      diameter_sum += 2.0 * r[k];
      ++inside;
    }
  }
  if (inside == 0) return {};
  const double column = diameter_sum / static_cast<double>(inside);
  const int columns = std::max(1, static_cast<int>(std::floor(2.0 * half_width / column)));
  const double width = 2.0 * half_width / columns;
  std::vector<double> top(static_cast<std::size_t>(columns), -std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::abs(x[k] - x0) > half_width) continue;
    const int c = std::clamp(static_cast<int>((x[k] - (x0 - half_width)) / width), 0, columns - 1);
    top[static_cast<std::size_t>(c)] = std::max(top[static_cast<std::size_t>(c)], y[k] + r[k]);
  }
  std::vector<double> filled;
  for (double t : top) {
    if (std::isfinite(t)) filled.push_back(t);
  }
  return filled;
}

double freeSurfaceHeight(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& r, double x0, double half_width) {
  std::vector<double> filled = columnTops(x, y, r, x0, half_width);
  if (filled.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t mid = filled.size() / 2;
  std::nth_element(filled.begin(), filled.begin() + static_cast<long>(mid), filled.end());
  return filled[mid];
}

double surfaceRoughness(const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<double>& r, double x0, double half_width) {
  const std::vector<double> tops = columnTops(x, y, r, x0, half_width);
  if (tops.empty()) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0.0;
  for (double t : tops) mean += t;
  mean /= static_cast<double>(tops.size());
  double square = 0.0;
  for (double t : tops) square += (t - mean) * (t - mean);
  return std::sqrt(square / static_cast<double>(tops.size()));
}

}  // namespace crater
