#include "core/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel_chunks.hpp"

namespace crater {

void CellGrid::build(std::span<const double> x, std::span<const double> y,
                     const std::vector<std::uint32_t>& members, double cell_size,
                     std::size_t max_cells, int threads) {
  // The two passes over the members run in fixed chunks (kBodyChunk), on up to `threads`
  // threads: the chunks depend on the members alone, so the grid is the same for any team.
  const std::size_t m = members.size();

  // The bounding box: a minimum and a maximum are exact in any order.
  struct Box {
    double xmin = std::numeric_limits<double>::max(), xmax = -std::numeric_limits<double>::max();
    double ymin = std::numeric_limits<double>::max(), ymax = -std::numeric_limits<double>::max();
  };
  std::vector<Box> boxes(chunkCount(m, kBodyChunk));
  forEachChunk(threads, m, kBodyChunk, [&](std::size_t begin, std::size_t end, std::size_t c) {
    Box b;
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t q = members[k];
      b.xmin = std::min(b.xmin, x[q]);
      b.xmax = std::max(b.xmax, x[q]);
      b.ymin = std::min(b.ymin, y[q]);
      b.ymax = std::max(b.ymax, y[q]);
    }
    boxes[c] = b;
  });
  Box box;
  for (const Box& b : boxes) {
    box.xmin = std::min(box.xmin, b.xmin);
    box.xmax = std::max(box.xmax, b.xmax);
    box.ymin = std::min(box.ymin, b.ymin);
    box.ymax = std::max(box.ymax, b.ymax);
  }
  if (members.empty()) box.xmin = box.xmax = box.ymin = box.ymax = 0.0;
  // Cells of side h; the last row and column take the remainder (clamping keeps every
  // pair within h in the same or adjacent cells). Widen h until the grid fits the budget,
  // so that a far-flung grain costs no memory.
  double h = cell_size;
  auto count = [&](double extent) { return std::max(1.0, std::floor(extent / h)); };
  while (count(box.xmax - box.xmin) * count(box.ymax - box.ymin) > static_cast<double>(max_cells)) h *= 1.5;
  nx_ = static_cast<int>(count(box.xmax - box.xmin));
  ny_ = static_cast<int>(count(box.ymax - box.ymin));
  column_major_ = nx_ > ny_;
  x0_ = box.xmin;
  y0_ = box.ymin;
  inv_h_ = 1.0 / h;

  // Counting sort. The cells are found on the threads (the floors and clamps are most of
  // the work); the counts and the placing stay serial, which keeps each cell's bodies in
  // members' order and needs no count per thread.
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  cell_of_.resize(m);
  forEachChunk(threads, m, kBodyChunk, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t q = members[k];
      cell_of_[k] = static_cast<std::uint32_t>(cellIndex(columnOf(x[q]), rowOf(y[q])));
    }
  });
  start_.assign(cells + 1, 0);
  for (std::size_t k = 0; k < m; ++k) ++start_[cell_of_[k] + 1];
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  items_.resize(m);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < m; ++k) items_[fill[cell_of_[k]]++] = members[k];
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
