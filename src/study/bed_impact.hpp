// One impact into a prepared bed at a chosen step and integrator, run in-process. The bed
// is prepared once (with the scene's own step, so its cache key is the scene's) and the
// same grains are copied into every world of the ladder: the runs differ only in how the
// impact is integrated, not in the bed it hits.
#pragma once

#include <cstdint>
#include <string>

#include "run/simulation.hpp"
#include "scene/scene_def.hpp"

namespace crater {

struct BedImpactResult {
  std::string status = "done";  ///< "done" or "failed" (NumericalFailure, exit-3 kind)
  std::string message;
  double dt = 0.0;              ///< [s]
  std::int64_t steps = 0;
  double wall_s = 0.0;          ///< stepping only, no bed preparation [s]
  double max_depth = 0.0;       ///< [m] (ProjectileTracker)
  double final_depth = 0.0;     ///< [m]
  double stop_time = 0.0;       ///< [s]
  double residual = 0.0;        ///< |energy balance residual| / energy moved, at the end [-]
  double max_overlap = 0.0;     ///< largest overlap / smaller radius [-]
};

/// Runs `scene`'s impact (its time, integrator, dt) on the bodies of `bed` (a world built by
/// buildSceneWorld, not started, left untouched). The scene must have a projectile.
BedImpactResult runBedImpact(const SceneDef& scene, const SceneWorld& bed);

/// Copies every body of an unstarted world into another (same ids, states, masses).
void copyBodies(const World& from, World& to);

}  // namespace crater
