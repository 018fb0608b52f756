// Numbers in text columns (io/number_columns.hpp): 17 significant digits read back to the
// same bits for any double; the tables' 12 digits round 0.1 + 0.2 to "0.3".
#include "io/number_columns.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace crater {
namespace {

std::string text(double v, int digits) {
  std::string out;
  appendNumber(out, v, digits);
  return out;
}

TEST(NumberColumns, ExactDigitsReadBackToTheSameBits) {
  std::mt19937_64 bits(7);
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    const double v = std::bit_cast<double>(bits());
    if (!std::isfinite(v)) continue;
    const std::string t = text(v, kExactDigits);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(std::strtod(t.c_str(), nullptr)), std::bit_cast<std::uint64_t>(v)) << t;
    ++checked;
  }
  EXPECT_GT(checked, 19000);
  for (double v : {0.0, -0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()}) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(std::strtod(text(v, kExactDigits).c_str(), nullptr)),
              std::bit_cast<std::uint64_t>(v));
  }
}

TEST(NumberColumns, TableDigitsAreTwelveSignificant) {
  EXPECT_EQ(text(0.1 + 0.2, kTableDigits), "0.3");
  EXPECT_EQ(text(0.1 + 0.2, kExactDigits), "0.30000000000000004");
  EXPECT_EQ(text(1.0 / 3.0, kTableDigits), "0.333333333333");
  EXPECT_EQ(text(-2.5e-7, kTableDigits), "-2.5e-07");
}

TEST(NumberColumns, RowsTakeTheSeparatorAndEndTheLine) {
  std::string out = "x:";
  appendRow(out, ' ', {1.0, -0.5, 2e10}, kTableDigits);
  appendRow(out, ',', {0.25}, kTableDigits);
  EXPECT_EQ(out, "x:1 -0.5 20000000000\n0.25\n");
}

}  // namespace
}  // namespace crater
