// Reading the `bed:` section of a scene (README, "Beds"). Internal to src/scene.
#pragma once

#include "scene/material_reader.hpp"
#include "scene/scene_def.hpp"
#include "scene/yaml_node_reader.hpp"

namespace crater {

/// `bed:` into a BedDef, and where its `material` and `density` were (`use`): the size
/// distribution checked for what it can deposit (min < max, the mean within them, one
/// fraction per discrete diameter summing to 1), the grain count up to 1e8, and the keys of
/// a given bed refused without bed.file.
BedDef readBed(const NodeRef& ref, MaterialUse& use);

}  // namespace crater
