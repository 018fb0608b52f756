// CellGrid::build on several threads bins the bodies exactly as on one: the same grid, and
// every cell the same bodies in the same order (the order the neighbour search meets them
// in, which fixes the order of the pair list and so the bits of a run). Checked on a bed
// with a far-flung grain (the grid widens its cells to its budget) and on a subset of the
// bodies out of index order, each against a brute-force binning of its own.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/cell_grid.hpp"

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
  const std::size_t n = 3 * CellGrid::kThreadedBuildMin;
  const Cloud c = randomCloud(n, 7);
  std::vector<std::uint32_t> all(n);
  for (std::uint32_t k = 0; k < n; ++k) all[k] = k;
  expectSameGridOnThreads(c, all, 1.6e-3, 4 * n);
}

TEST(CellGrid, ThreadsKeepTheOrderOfAnyMemberList) {
  const std::size_t n = 3 * CellGrid::kThreadedBuildMin;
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

}  // namespace
}  // namespace crater
