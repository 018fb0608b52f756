// summary.json's `projectile` object: where the projectile struck, how deep it went, when
// and by which criterion it came to rest, and its depth at fixed times after impact.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/projectile_tracker.hpp"

namespace crater {

/// The keys of projectile.depth_at: kDepthTimes as formatNumber writes them ("0.001",
/// "0.002", "0.005", "0.01", "0.02"), then "rest".
std::vector<std::string> depthAtKeys();

/// Depths and times in SI units; a figure the run did not reach (NaN) is null.
nlohmann::json projectileSummary(const ProjectileOutcome& outcome);

}  // namespace crater
