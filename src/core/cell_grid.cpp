#include "core/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crater {

void CellGrid::build(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<std::uint32_t>& members, double cell_size,
                     std::size_t max_cells) {
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin;
  double ymin = xmin, ymax = -xmin;
  for (std::uint32_t p : members) {
    xmin = std::min(xmin, x[p]);
    xmax = std::max(xmax, x[p]);
    ymin = std::min(ymin, y[p]);
    ymax = std::max(ymax, y[p]);
  }
  if (members.empty()) xmin = xmax = ymin = ymax = 0.0;
  // Cells of side h; the last row and column take the remainder (clamping keeps every
  // pair within h in the same or adjacent cells). Widen h until the grid fits the budget,
  // so that a far-flung grain costs no memory.
  double h = cell_size;
  auto count = [&](double extent) { return std::max(1.0, std::floor(extent / h)); };
  while (count(xmax - xmin) * count(ymax - ymin) > static_cast<double>(max_cells)) h *= 1.5;
  nx_ = static_cast<int>(count(xmax - xmin));
  ny_ = static_cast<int>(count(ymax - ymin));
  x0_ = xmin;
  y0_ = ymin;
  inv_h_ = 1.0 / h;

  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  start_.assign(cells + 1, 0);
  cell_of_.resize(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    const std::uint32_t p = members[k];
    const auto c = static_cast<std::uint32_t>(cellIndex(columnOf(x[p]), rowOf(y[p])));
    cell_of_[k] = c;
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  items_.resize(members.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < members.size(); ++k) items_[fill[cell_of_[k]]++] = members[k];
}

int CellGrid::columnOf(double x) const {
  const double c = std::floor((x - x0_) * inv_h_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
}

int CellGrid::rowOf(double y) const {
  const double c = std::floor((y - y0_) * inv_h_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(ny_ - 1)));
}

}  // namespace crater
