// --set KEY=VALUE: one scene value replaced in the YAML tree before it is read, so a value
// from the command line meets exactly the checks a value in the file meets.
// Internal to src/scene.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scene/yaml_node_reader.hpp"

namespace crater {

/// Applies each "KEY=VALUE" in order to `root` (a map). KEY is a dotted path
/// ("projectile.velocity", "bodies.0.vx" or "bodies[0].vx"); VALUE is read as YAML. Missing
/// maps on the way are created (so output.frames.interval=1e-3 turns frames on); list
/// entries must exist. VALUE `null` (or `~`) removes KEY from its map, as if the file never
/// had it (output.frames=null turns frames off; a value takes its default). Every node written is recorded in `source`, so messages about it
/// say "--set KEY" and unknown keys are reported when the tree is read.
void applyOverrides(YAML::Node& root, const std::vector<std::string>& overrides,
                    SceneSource& source);

}  // namespace crater
