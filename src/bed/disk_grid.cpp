#include "bed/disk_grid.hpp"

namespace crater {

namespace {
/// Radii within this relative margin of a level's bound stay in that level, so that a
/// monodisperse bed never spills into a second level by rounding.
constexpr double kLevelSlack = 1.0e-9;
}  // namespace

DiskGrid::DiskGrid(double width, double min_radius, double max_radius) {
  double cell = 2.0 * min_radius;
  for (;;) {
    Level level;
    level.cell_height = cell;
    level.columns = std::max(1, static_cast<int>(std::floor(width / cell)));
    level.cell_width = width / level.columns;
    levels_.push_back(std::move(level));
    if (cell >= 2.0 * max_radius * (1.0 - kLevelSlack)) break;
    cell *= 2.0;
  }
}

void DiskGrid::insert(std::int32_t id, double x, double y, double radius) {
  std::size_t l = 0;
  while (l + 1 < levels_.size() &&
         2.0 * radius > levels_[l].cell_height * (1.0 + kLevelSlack)) {
    ++l;
  }
  Level& level = levels_[l];
  const int row = std::max(0, static_cast<int>(std::floor(y / level.cell_height)));
  if (row >= level.rows) {
    // Grow by at least half again so a rising pile reallocates O(log height) times.
    const int rows = std::max(row + 1, level.rows + level.rows / 2 + 1);
    level.cells.resize(static_cast<std::size_t>(rows) *
                       static_cast<std::size_t>(level.columns));
    level.rows = rows;
  }
  level.cells[level.index(level.column(x), row)].push_back(id);
  level.top_row = std::max(level.top_row, row);
  level.max_radius = std::max(level.max_radius, radius);
  ++level.count;
}

}  // namespace crater
