#include "run/projectile_summary.hpp"

#include <cmath>

#include "scene/number_text.hpp"

namespace crater {
namespace {

nlohmann::json orNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

}  // namespace

std::vector<std::string> depthAtKeys() {
  std::vector<std::string> keys;
  for (double t : kDepthTimes) keys.push_back(formatNumber(t));
  keys.push_back("rest");
  return keys;
}

nlohmann::json projectileSummary(const ProjectileOutcome& o) {
  const std::vector<std::string> keys = depthAtKeys();
  nlohmann::json depth_at = nlohmann::json::object();
  for (std::size_t i = 0; i < kDepthTimes.size(); ++i) depth_at[keys[i]] = orNull(o.depth_at[i]);
  depth_at[keys.back()] = orNull(o.rest_depth);
  return {{"impacted", o.impacted},
          {"impact_time", o.impact_time},
          {"impact_x", o.impact_x},
          {"impact_speed", o.impact_speed},
          {"surface_y", o.surface_y},
          {"max_depth", o.max_depth},
          {"final_depth", o.final_depth},
          {"final_x_offset", o.final_x_offset},
          {"stopped", o.stopped},
          {"stop_criterion", stopCriterionName(o.stop_criterion)},
          {"stop_time", o.stop_time},
          {"depth_at", depth_at}};
}

}  // namespace crater
