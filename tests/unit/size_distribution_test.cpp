// Grain size sampling: each kind's moments, exact discrete counts, the truncation window,
// the analytic means, and the errors a scene author sees.
#include "bed/size_distribution.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>

#include "core/errors.hpp"

namespace crater {
namespace {

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double variance(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return s / static_cast<double>(v.size());
}

SizeDistributionDef discrete(std::vector<double> d, std::vector<double> f) {
  SizeDistributionDef size;
  size.kind = SizeKind::kDiscrete;
  size.diameters = std::move(d);
  size.fractions = std::move(f);
  return size;
}

TEST(SizeDistribution, MonoGivesOneDiameter) {
  SizeDistributionDef size;  // mono, 1.5 mm
  Rng rng(1);
  const auto d = sampleDiameters(size, 100, rng);
  ASSERT_EQ(d.size(), 100u);
  for (double x : d) EXPECT_EQ(x, 1.5e-3);
  EXPECT_EQ(meanDiameter(size), 1.5e-3);
  EXPECT_EQ(maxDiameter(size), 1.5e-3);
  EXPECT_TRUE(sampleDiameters(size, 0, rng).empty());
}

TEST(SizeDistribution, UniformMomentsAndBounds) {
  SizeDistributionDef size;
  size.kind = SizeKind::kUniform;
  size.min = 1.0e-3;
  size.max = 2.0e-3;
  Rng rng(2);
  const int n = 100000;
  const auto d = sampleDiameters(size, n, rng);
  for (double x : d) {
    ASSERT_GE(x, size.min);
    ASSERT_LE(x, size.max);
  }
  const double width = size.max - size.min;
  const double sigma_mean = width / std::sqrt(12.0 * n);
  EXPECT_NEAR(mean(d), meanDiameter(size), 5.0 * sigma_mean);
  EXPECT_NEAR(variance(d), width * width / 12.0, 0.02 * width * width / 12.0);
  EXPECT_DOUBLE_EQ(meanDiameter(size), 1.5e-3);
}

TEST(SizeDistribution, DiscreteCountsAreExactAndShuffled) {
  const auto size = discrete({0.5e-3, 10.0e-3, 2.0e-3}, {0.5, 0.2, 0.3});
  Rng rng(3);
  const auto d = sampleDiameters(size, 1000, rng);
  std::map<double, int> counts;
  for (double x : d) ++counts[x];
  EXPECT_EQ(counts[0.5e-3], 500);
  EXPECT_EQ(counts[10.0e-3], 200);
  EXPECT_EQ(counts[2.0e-3], 300);
  // Shuffled: the first 50 are not all of the first class.
  EXPECT_FALSE(std::all_of(d.begin(), d.begin() + 50, [](double x) { return x == 0.5e-3; }));
  EXPECT_DOUBLE_EQ(meanDiameter(size), 0.5 * 0.5e-3 + 0.2 * 10.0e-3 + 0.3 * 2.0e-3);
  EXPECT_EQ(maxDiameter(size), 10.0e-3);
}

TEST(SizeDistribution, LargestRemainderRounding) {
  // Thirds of 7: quotas 2.33 each, one seat left, lowest index first on a tie.
  EXPECT_EQ(discreteCounts({1.0 / 3, 1.0 / 3, 1.0 / 3}, 7),
            (std::vector<std::int64_t>{3, 2, 2}));
  // Quotas 6.5, 2.6, 0.9: floors 6, 2, 0 and remainders .5 .6 .9 take the one seat left.
  EXPECT_EQ(discreteCounts({0.65, 0.26, 0.09}, 10), (std::vector<std::int64_t>{6, 3, 1}));
  // Every count is the floor or ceiling of its quota and they sum to the total.
  const std::vector<double> f = {0.137, 0.291, 0.004, 0.568};
  for (std::int64_t n : {1, 2, 3, 17, 999, 16000, 1000001}) {
    const auto c = discreteCounts(f, n);
    EXPECT_EQ(std::accumulate(c.begin(), c.end(), std::int64_t{0}), n);
    for (std::size_t k = 0; k < f.size(); ++k) {
      const double quota = f[k] * static_cast<double>(n);
      EXPECT_GE(static_cast<double>(c[k]), std::floor(quota) - 1e-9);
      EXPECT_LE(static_cast<double>(c[k]), std::ceil(quota) + 1e-9);
    }
  }
}

TEST(SizeDistribution, TruncatedNormalRespectsWindowAndAnalyticMean) {
  SizeDistributionDef size;
  size.kind = SizeKind::kNormal;
  size.mean = 1.5e-3;
  size.sigma = 0.5e-3;
  size.min = 1.0e-3;  // one sigma below
  size.max = 2.5e-3;  // two sigma above: the truncated mean moves up
  Rng rng(4);
  const int n = 100000;
  const auto d = sampleDiameters(size, n, rng);
  for (double x : d) {
    ASSERT_GE(x, size.min);
    ASSERT_LE(x, size.max);
  }
  // Truncated to [-1, 2] sigma: mean shift phi(-1) - phi(2) over Phi(2) - Phi(-1).
  const double phi1 = std::exp(-0.5) / std::sqrt(2.0 * std::numbers::pi);
  const double phi2 = std::exp(-2.0) / std::sqrt(2.0 * std::numbers::pi);
  const double z = 0.5 * (std::erf(2.0 / std::sqrt(2.0)) + std::erf(1.0 / std::sqrt(2.0)));
  const double expected = size.mean + size.sigma * (phi1 - phi2) / z;
  EXPECT_NEAR(meanDiameter(size), expected, 1e-15);
  EXPECT_GT(meanDiameter(size), size.mean);
  const double sigma_mean = size.sigma / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(mean(d), expected, 5.0 * sigma_mean);
  EXPECT_EQ(maxDiameter(size), size.max);
}

TEST(SizeDistribution, SameSeedSameDiameters) {
  SizeDistributionDef size;
  size.kind = SizeKind::kNormal;
  Rng a(8), b(8), c(9);
  const auto da = sampleDiameters(size, 500, a);
  EXPECT_EQ(da, sampleDiameters(size, 500, b));
  EXPECT_NE(da, sampleDiameters(size, 500, c));
}

TEST(SizeDistribution, InvalidDefinitionsAreInputErrors) {
  Rng rng;
  SizeDistributionDef size;
  size.kind = static_cast<SizeKind>(7);  // no such kind
  EXPECT_THROW(sampleDiameters(size, 10, rng), InputError);
  size.kind = SizeKind::kMono;
  size.diameter = -1.0;
  EXPECT_THROW(sampleDiameters(size, 10, rng), InputError);
  size = SizeDistributionDef{};
  EXPECT_THROW(sampleDiameters(size, -1, rng), InputError);
  size.kind = SizeKind::kUniform;
  size.min = 3.0e-3;
  EXPECT_THROW(meanDiameter(size), InputError);
  EXPECT_THROW(sampleDiameters(discrete({1e-3, 2e-3}, {0.5}), 10, rng), InputError);
  EXPECT_THROW(sampleDiameters(discrete({1e-3, 2e-3}, {0.5, 0.6}), 10, rng), InputError);
  EXPECT_THROW(sampleDiameters(discrete({1e-3, 2e-3}, {1.5, -0.5}), 10, rng), InputError);
  EXPECT_THROW(sampleDiameters(discrete({}, {}), 10, rng), InputError);
  size.kind = SizeKind::kNormal;
  size.min = 1.0e-3;
  size.max = 1.1e-3;
  size.mean = 5.0e-3;  // 17 sigma away: the window holds nothing
  EXPECT_THROW(sampleDiameters(size, 10, rng), InputError);
  size.mean = 1.05e-3;
  size.sigma = 0.0;
  EXPECT_THROW(sampleDiameters(size, 10, rng), InputError);
}

}  // namespace
}  // namespace crater
