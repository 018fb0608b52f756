// A hierarchical uniform grid over the deposited disks of a box [0, width] x [0, inf), so
// that each drop or roll looks only at nearby disks (O(1) per query for a flat pile).
//
// Disks are binned by size into levels whose cell side is h_L = 2 r_min 2^L, each disk in
// the first level with 2 r <= h_L. A query pads its box, per level, by the largest radius
// stored there, so a small disk near a big one finds it through the big disks' coarse
// level, while a small disk among small ones scans only small cells. Monodisperse beds use
// one level with cells one diameter wide.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace crater {

class DiskGrid {
 public:
  /// width of the box [m]; min_radius <= max_radius: the range of radii to be stored [m].
  DiskGrid(double width, double min_radius, double max_radius);

  void insert(std::int32_t id, double x, double y, double radius);

  /// Calls visit(id) for every disk whose centre may lie within its own radius of the box
  /// [x0, x1] x [y0, y1] (a superset: exact tests are the caller's).
  template <typename Visit>
  void forEachNear(double x0, double x1, double y0, double y1, Visit&& visit) const {
    for (const Level& level : levels_) {
      if (level.count == 0) continue;
      const double pad = level.max_radius;
      const int c0 = level.column(x0 - pad), c1 = level.column(x1 + pad);
      const int r0 = level.row(y0 - pad), r1 = level.row(y1 + pad);
      for (int row = r0; row <= r1; ++row) {
        for (int col = c0; col <= c1; ++col) {
          for (std::int32_t id : level.cells[level.index(col, row)]) visit(id);
        }
      }
    }
  }

  /// Calls visit(id) for the disks whose centres lie in the columns [x0 - r_j, x1 + r_j]
  /// at or below height y_start, row by row from the top, and stops a level once no disk
  /// further down can reach above `best`: a centre in row k is below (k + 1) h, so
  /// anything it supports lies below (k + 1) h + reach + r_max. visit may raise best.
  template <typename Visit>
  void forEachBelow(double x0, double x1, double y_start, double reach, const double& best,
                    Visit&& visit) const {
    for (const Level& level : levels_) {
      if (level.count == 0) continue;
      const double pad = level.max_radius;
      const int c0 = level.column(x0 - pad), c1 = level.column(x1 + pad);
      for (int row = level.row(y_start); row >= 0; --row) {
        if ((row + 1) * level.cell_height + reach + pad <= best) break;
        for (int col = c0; col <= c1; ++col) {
          for (std::int32_t id : level.cells[level.index(col, row)]) visit(id);
        }
      }
    }
  }

 private:
  struct Level {
    double cell_height = 0.0;  ///< h_L [m]
    double cell_width = 0.0;   ///< width / columns >= h_L [m]
    int columns = 1;
    int rows = 0;              ///< rows allocated so far; the pile grows upward
    int top_row = -1;          ///< highest row holding a disk; queries stop there
    double max_radius = 0.0;   ///< largest radius stored here [m]
    std::int64_t count = 0;
    std::vector<std::vector<std::int32_t>> cells;  ///< row-major, index(col, row)

    int column(double x) const {
      const double c = std::floor(x / cell_width);
      return c <= 0.0 ? 0 : (c >= columns - 1 ? columns - 1 : static_cast<int>(c));
    }
    /// Clamped to the rows holding disks, so +inf and heights above the pile are fine.
    int row(double y) const {
      const double r = std::floor(y / cell_height);
      return r <= 0.0 ? 0 : (r >= top_row ? top_row : static_cast<int>(r));
    }
    std::size_t index(int col, int row) const {
      return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) +
             static_cast<std::size_t>(col);
    }
  };

  std::vector<Level> levels_;
};

}  // namespace crater
