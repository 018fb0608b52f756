// Grain diameters drawn from a bed's size distribution (scene key bed.size).
#pragma once

#include <cstdint>
#include <vector>

#include "bed/random.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// Throws InputError naming the bed.size key at fault: an unknown kind, a diameter <= 0,
/// min > max, a discrete list whose lengths differ or whose fractions do not sum to 1
/// (within 1e-3), or a normal whose window [min, max] holds less than 1e-4 of its mass.
void validateSizeDistribution(const SizeDistributionDef& size);

/// count diameters [m], in the order grains are to be deposited:
///  - mono: all equal to diameter;
///  - uniform: uniform in [min, max];
///  - discrete: exact counts n_k = count * f_k rounded by largest remainder (so the counts
///    sum to count and each is floor or ceil of its quota), then shuffled;
///  - normal: N(mean, sigma^2) truncated to [min, max] by rejection.
/// Throws InputError for an invalid distribution or count < 0.
std::vector<double> sampleDiameters(const SizeDistributionDef& size, std::int64_t count,
                                    Rng& rng);

/// The number-weighted mean diameter [m] of the distribution itself:
///  - mono: diameter; uniform: (min + max) / 2;
///  - discrete: sum_k f_k d_k / sum_k f_k;
///  - normal truncated to [a, b]: mean + sigma (phi(alpha) - phi(beta)) / (Phi(beta) -
///    Phi(alpha)), alpha = (a - mean) / sigma, beta = (b - mean) / sigma.
double meanDiameter(const SizeDistributionDef& size);

/// The largest diameter the distribution can give [m] (sizes the deposition grid).
double maxDiameter(const SizeDistributionDef& size);

/// The exact per-class counts sampleDiameters uses for a discrete distribution.
std::vector<std::int64_t> discreteCounts(const std::vector<double>& fractions,
                                         std::int64_t count);

}  // namespace crater
