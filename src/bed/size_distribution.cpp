#include "bed/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "core/errors.hpp"

namespace crater {

namespace {

constexpr double kFractionSumTolerance = 1.0e-3;
/// Below this accepted mass the rejection loop would take more than ~1e4 tries a grain.
constexpr double kMinNormalAcceptance = 1.0e-4;
/// A hard stop for the rejection loop, far beyond 1 / kMinNormalAcceptance tries.
constexpr std::int64_t kMaxRejectionTries = 100'000'000;

double standardPdf(double z) {
  return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
}
double standardCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

/// Phi(beta) - Phi(alpha): the part of N(mean, sigma^2) inside [min, max].
double normalAcceptance(const SizeDistributionDef& size) {
  const double alpha = (size.min - size.mean) / size.sigma;
  const double beta = (size.max - size.mean) / size.sigma;
  return standardCdf(beta) - standardCdf(alpha);
}

void requirePositive(double value, const char* key) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(std::string("bed.size.") + key + " must be a positive length [m], got " +
                     std::to_string(value));
  }
}

void requireWindow(const SizeDistributionDef& size) {
  requirePositive(size.min, "min");
  requirePositive(size.max, "max");
  if (size.min > size.max) {
    throw InputError("bed.size.min (" + std::to_string(size.min) +
                     ") must not exceed bed.size.max (" + std::to_string(size.max) + ")");
  }
}

}  // namespace

void validateSizeDistribution(const SizeDistributionDef& size) {
  if (size.kind == SizeKind::kMono) {
    requirePositive(size.diameter, "diameter");
  } else if (size.kind == SizeKind::kUniform) {
    requireWindow(size);
  } else if (size.kind == SizeKind::kDiscrete) {
    if (size.diameters.empty() || size.diameters.size() != size.fractions.size()) {
      throw InputError("bed.size.diameters and bed.size.fractions must be non-empty lists of "
                       "the same length (got " + std::to_string(size.diameters.size()) +
                       " and " + std::to_string(size.fractions.size()) + ")");
    }
    for (double d : size.diameters) requirePositive(d, "diameters[i]");
    double sum = 0.0;
    for (double f : size.fractions) {
      if (!(f >= 0.0) || !std::isfinite(f)) {
        throw InputError("bed.size.fractions must be >= 0, got " + std::to_string(f));
      }
      sum += f;
    }
    if (std::abs(sum - 1.0) > kFractionSumTolerance) {
      throw InputError("bed.size.fractions must sum to 1 (number fractions), they sum to " +
                       std::to_string(sum));
    }
  } else if (size.kind == SizeKind::kNormal) {
    requireWindow(size);
    requirePositive(size.sigma, "sigma");
    if (!std::isfinite(size.mean)) throw InputError("bed.size.mean must be finite");
    const double acceptance = normalAcceptance(size);
    if (!(acceptance >= kMinNormalAcceptance)) {
      throw InputError("bed.size: the window [min, max] = [" + std::to_string(size.min) +
                       ", " + std::to_string(size.max) + "] holds only " +
                       std::to_string(acceptance) + " of N(mean, sigma^2); widen it or move "
                       "the mean inside it");
    }
  } else {
    throw InputError("bed.size.kind must be mono, uniform, discrete or normal, got value " +
                     std::to_string(static_cast<int>(size.kind)));
  }
}

std::vector<std::int64_t> discreteCounts(const std::vector<double>& fractions,
                                         std::int64_t count) {
  // Hare-Niemeyer (largest remainder): floor every quota, then hand the seats left over to
  // the largest fractional parts, lower index first on ties, so the result is exact and
  // does not depend on sort stability.
  const double sum = std::accumulate(fractions.begin(), fractions.end(), 0.0);
  std::vector<std::int64_t> counts(fractions.size(), 0);
  std::vector<double> remainders(fractions.size(), 0.0);
  std::int64_t assigned = 0;
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    const double quota = static_cast<double>(count) * fractions[k] / sum;
    counts[k] = static_cast<std::int64_t>(std::floor(quota));
    remainders[k] = quota - static_cast<double>(counts[k]);
    assigned += counts[k];
  }
  std::vector<std::size_t> order(fractions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return remainders[a] != remainders[b] ? remainders[a] > remainders[b] : a < b;
  });
  // Rounding of the quotas can leave assigned a little above or below count; the loop
  // settles both ways so the counts always sum to count.
  for (std::size_t i = 0; assigned < count; i = (i + 1) % order.size()) {
    ++counts[order[i]];
    ++assigned;
  }
  for (std::size_t i = order.size(); assigned > count;) {
    i = (i == 0 ? order.size() : i) - 1;
    if (counts[order[i]] > 0) {
      --counts[order[i]];
      --assigned;
    }
  }
  return counts;
}

std::vector<double> sampleDiameters(const SizeDistributionDef& size, std::int64_t count,
                                    Rng& rng) {
  validateSizeDistribution(size);
  if (count < 0) throw InputError("bed.count must be >= 0, got " + std::to_string(count));
  const auto n = static_cast<std::size_t>(count);
  std::vector<double> diameters;
  diameters.reserve(n);
  if (size.kind == SizeKind::kMono) {
    diameters.assign(n, size.diameter);
  } else if (size.kind == SizeKind::kUniform) {
    for (std::size_t i = 0; i < n; ++i) diameters.push_back(rng.uniform(size.min, size.max));
  } else if (size.kind == SizeKind::kDiscrete) {
    const std::vector<std::int64_t> counts = discreteCounts(size.fractions, count);
    for (std::size_t k = 0; k < counts.size(); ++k) {
      diameters.insert(diameters.end(), static_cast<std::size_t>(counts[k]),
                       size.diameters[k]);
    }
    rng.shuffle(diameters);
  } else {  // normal, truncated
    std::int64_t tries = 0;
    while (diameters.size() < n) {
      const double d = rng.normal(size.mean, size.sigma);
      if (d >= size.min && d <= size.max) diameters.push_back(d);
      if (++tries > kMaxRejectionTries) {
        throw NumericalFailure("bed.size: truncated normal rejection gave up after " +
                               std::to_string(kMaxRejectionTries) + " tries");
      }
    }
  }
  return diameters;
}

double meanDiameter(const SizeDistributionDef& size) {
  validateSizeDistribution(size);
  if (size.kind == SizeKind::kMono) return size.diameter;
  if (size.kind == SizeKind::kUniform) return 0.5 * (size.min + size.max);
  if (size.kind == SizeKind::kDiscrete) {
    double weighted = 0.0, sum = 0.0;
    for (std::size_t k = 0; k < size.diameters.size(); ++k) {
      weighted += size.fractions[k] * size.diameters[k];
      sum += size.fractions[k];
    }
    return weighted / sum;
  }
  const double alpha = (size.min - size.mean) / size.sigma;
  const double beta = (size.max - size.mean) / size.sigma;
  return size.mean +
         size.sigma * (standardPdf(alpha) - standardPdf(beta)) / normalAcceptance(size);
}

double maxDiameter(const SizeDistributionDef& size) {
  validateSizeDistribution(size);
  if (size.kind == SizeKind::kMono) return size.diameter;
  if (size.kind == SizeKind::kDiscrete) {
    double largest = 0.0;
    for (std::size_t k = 0; k < size.diameters.size(); ++k) {
      if (size.fractions[k] > 0.0) largest = std::max(largest, size.diameters[k]);
    }
    return largest;
  }
  return size.max;
}

}  // namespace crater
