// Reading the `output:` section of a scene (README, "Scene files"). Internal to src/scene.
#pragma once

#include "scene/scene_def.hpp"
#include "scene/yaml_node_reader.hpp"

namespace crater {

/// `output:` into an OutputDef: interval, states, checkpoint, frames, movie and sheet, each
/// key checked against what it allows (positive even image sizes up to 8192 px, the colour
/// modes, maps, scales and camera modes by name).
OutputDef readOutput(const NodeRef& ref);

}  // namespace crater
