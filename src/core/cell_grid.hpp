// A uniform grid of square cells over the small bodies, filled by counting sort. Cells are
// at least one cut-off wide, so every pair within the cut-off lies in the same or an
// adjacent cell. Bodies outside the grid are clamped into its edge cells, which keeps that
// property while a grain flies far away.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace crater {

class CellGrid {
 public:
  /// Bins the bodies listed in `members` (indices into x, y). The grid covers their
  /// bounding box with cells of side >= cell_size [m], at most max_cells of them, on up to
  /// `threads` threads: the same grid for any number.
  void build(std::span<const double> x, std::span<const double> y,
             const std::vector<std::uint32_t>& members, double cell_size, std::size_t max_cells,
             int threads = 1);

  int columns() const { return nx_; }
  int rows() const { return ny_; }
  int columnOf(double x) const;
  int rowOf(double y) const;
  /// Bodies in cell (cx, cy), in members' order.
  const std::uint32_t* begin(int cx, int cy) const { return &items_[start_[cellIndex(cx, cy)]]; }
  const std::uint32_t* end(int cx, int cy) const { return &items_[start_[cellIndex(cx, cy) + 1]]; }
  /// Calls run(first, last) for the bodies of the cells [x_lo, x_hi] x [y_lo, y_hi] (within
  /// the grid), as few runs of contiguous cells as the cells' order gives: a run a row, or,
  /// in a grid stored column by column, a run a column.
  template <class Run>
  void forEachRun(int x_lo, int x_hi, int y_lo, int y_hi, const Run& run) const {
    if (column_major_) {
      for (int gx = x_lo; gx <= x_hi; ++gx) run(begin(gx, y_lo), end(gx, y_hi));
    } else {
      for (int gy = y_lo; gy <= y_hi; ++gy) run(begin(x_lo, gy), end(x_hi, gy));
    }
  }
  /// Whether the cells are stored column by column (a grid wider than high), not row by row:
  /// the bodies are sorted in strips across the bed's shorter side (World::sortSpatially),
  /// and so consecutive bodies fall in consecutive cells either way.
  bool columnMajor() const { return column_major_; }
  /// Bytes the grid holds between builds: cell starts, binned bodies and scratch.
  std::size_t bytes() const {
    return (start_.capacity() + items_.capacity() + cell_of_.capacity()) * sizeof(std::uint32_t);
  }

 private:
  std::size_t cellIndex(int cx, int cy) const {
    const auto x = static_cast<std::size_t>(cx), y = static_cast<std::size_t>(cy);
    return column_major_ ? x * static_cast<std::size_t>(ny_) + y : y * static_cast<std::size_t>(nx_) + x;
  }
  double x0_ = 0.0, y0_ = 0.0, inv_h_ = 1.0;
  int nx_ = 1, ny_ = 1;
  bool column_major_ = false;
  std::vector<std::uint32_t> start_;   ///< size cells + 1
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> cell_of_;  ///< scratch
};

}  // namespace crater
