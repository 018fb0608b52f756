// The world a scene describes at t = 0, bed included (prepared or taken from the cache),
// with the projectiles placed just above the free surface where the scene leaves them open.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/world.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// A scene's world at t = 0, not started, and what the run needs to know of it.
struct SceneWorld {
  std::unique_ptr<World> world;
  std::vector<std::uint32_t> projectile_ids;
  double surface_y = 0.0;          ///< free surface near the first projectile [m] (NaN: none)
  std::string bed_json;            ///< the bed's figures, a JSON object, or "null"
};
/// Builds the world a scene describes. `interrupted` is polled while the bed settles; when it answers true, Interrupted is thrown.
/// `threads` steps the bed's settling and the world (WorldConfig::threads).
SceneWorld buildSceneWorld(const SceneDef& scene, const std::filesystem::path& bed_cache_dir,
                           bool quiet, const std::function<bool()>& interrupted = {},
                           int threads = 1);

}  // namespace crater
