// CellGrid::build on several threads bins the bodies exactly as on one: the same grid, and
// every cell the same bodies in the same order (the order the neighbour search meets them
// in, which fixes the order of the pair list and so the bits of a run). Checked on a bed
// with a far-flung grain (the grid widens its cells to its budget) and on a subset of the
// bodies out of index order, each against a brute-force binning of its own; and the runs
// of cells a search walks cover exactly the cells asked for.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/parallel_chunks.hpp"

namespace crater {
namespace {

struct Cloud {
  std::vector<double> x, y;
};

// n points in a 0.3 m x 0.1 m box, from a fixed linear congruential sequence.
Cloud randomCloud(std::size_t n, std::uint64_t seed) {
  Cloud c;
  auto uniform = [&seed] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed >> 11) * (1.0 / 9007199254740992.0);
  };
  for (std::size_t k = 0; k < n; ++k) {
    c.x.push_back(0.3 * uniform());
    c.y.push_back(0.1 * uniform());
  }
  return c;
}

// The cells' contents, cell by cell in index order.
std::vector<std::vector<std::uint32_t>> contents(const CellGrid& g) {
  std::vector<std::vector<std::uint32_t>> out;
  for (int cy = 0; cy < g.rows(); ++cy) {
    for (int cx = 0; cx < g.columns(); ++cx) out.emplace_back(g.begin(cx, cy), g.end(cx, cy));
  }
  return out;
}

// What a binning must give: each member in the cell of its position, in members' order.
std::vector<std::vector<std::uint32_t>> bruteForce(const CellGrid& g, const Cloud& c,
                                                   const std::vector<std::uint32_t>& members) {
  std::vector<std::vector<std::uint32_t>> out(static_cast<std::size_t>(g.columns() * g.rows()));
  for (std::uint32_t m : members) {
    out[static_cast<std::size_t>(g.rowOf(c.y[m]) * g.columns() + g.columnOf(c.x[m]))].push_back(m);
  }
  return out;
}

void expectSameGridOnThreads(const Cloud& c, const std::vector<std::uint32_t>& members,
                             double cell_size, std::size_t max_cells) {
  CellGrid serial, threaded;
  serial.build(c.x, c.y, members, cell_size, max_cells, 1);
  const auto expected = bruteForce(serial, c, members);
  EXPECT_EQ(contents(serial), expected);
  for (int threads : {2, 3}) {
    threaded.build(c.x, c.y, members, cell_size, max_cells, threads);
    ASSERT_EQ(threaded.columns(), serial.columns()) << threads << " threads";
    ASSERT_EQ(threaded.rows(), serial.rows()) << threads << " threads";
    EXPECT_EQ(contents(threaded), expected) << threads << " threads";
    for (double x : {-1.0, 0.0, 0.1234, 0.3, 5.0}) EXPECT_EQ(threaded.columnOf(x), serial.columnOf(x));
    for (double y : {-1.0, 0.0, 0.0567, 0.1, 5.0}) EXPECT_EQ(threaded.rowOf(y), serial.rowOf(y));
  }
}

TEST(CellGrid, ThreadsBinEveryBodyAsOneThreadDoes) {
  const std::size_t n = 24 * kBodyChunk;  // many chunks: every thread gets some
  const Cloud c = randomCloud(n, 7);
  std::vector<std::uint32_t> all(n);
  for (std::uint32_t k = 0; k < n; ++k) all[k] = k;
  expectSameGridOnThreads(c, all, 1.6e-3, 4 * n);
}

TEST(CellGrid, ThreadsKeepTheOrderOfAnyMemberList) {
  const std::size_t n = 24 * kBodyChunk;  // many chunks: every thread gets some
  Cloud c = randomCloud(n, 11);
  c.x[17] = 40.0;  // a grain flung far away: the cells widen to fit the budget
  c.y[17] = 25.0;
  // Every other body, from the last to the first: not the index order.
  std::vector<std::uint32_t> members;
  for (std::size_t k = n; k-- > 0;) {
    if (k % 2 == 1) members.push_back(static_cast<std::uint32_t>(k));
  }
  expectSameGridOnThreads(c, members, 1.6e-3, 4 * members.size());
}

// forEachRun gives, for any block of cells, their bodies and no others: cell by cell, in
// the order the grid stores them (row by row, or column by column in a grid wider than
// high, whose bodies are sorted in columns).
void expectRunsCoverBlocks(const Cloud& c, bool column_major) {
  std::vector<std::uint32_t> all(c.x.size());
  for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
  CellGrid g;
  g.build(c.x, c.y, all, 1.6e-3, 4 * all.size(), 1);
  ASSERT_EQ(g.columnMajor(), column_major);
  const int nx = g.columns(), ny = g.rows();
  for (const auto& [x_lo, x_hi, y_lo, y_hi] : std::vector<std::array<int, 4>>{
           {0, 1, 0, 1}, {0, 2, 0, 2}, {nx / 2, nx / 2 + 2, ny / 3, ny / 3 + 2}, {nx - 3, nx - 1, ny - 2, ny - 1},
           {1, nx - 2, 0, 0}, {0, 0, 1, ny - 2}}) {
    std::vector<std::uint32_t> got, want;
    g.forEachRun(x_lo, x_hi, y_lo, y_hi, [&](const std::uint32_t* from, const std::uint32_t* to) {
      got.insert(got.end(), from, to);
    });
    auto cell = [&](int cx, int cy) { want.insert(want.end(), g.begin(cx, cy), g.end(cx, cy)); };
    if (column_major) {
      for (int cx = x_lo; cx <= x_hi; ++cx) for (int cy = y_lo; cy <= y_hi; ++cy) cell(cx, cy);
    } else {
      for (int cy = y_lo; cy <= y_hi; ++cy) for (int cx = x_lo; cx <= x_hi; ++cx) cell(cx, cy);
    }
    EXPECT_EQ(got, want) << "cells [" << x_lo << ", " << x_hi << "] x [" << y_lo << ", " << y_hi << "]";
    EXPECT_FALSE(want.empty());
  }
}

TEST(CellGrid, RunsCoverEveryBlockOfCellsRowByRowOrColumnByColumn) {
  const Cloud wide = randomCloud(20000, 3);  // 0.3 m x 0.1 m
  expectRunsCoverBlocks(wide, /*column_major=*/true);
  Cloud tall = wide;
  std::swap(tall.x, tall.y);
  expectRunsCoverBlocks(tall, /*column_major=*/false);
}

}  // namespace
}  // namespace crater
