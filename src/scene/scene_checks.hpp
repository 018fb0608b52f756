// Checks that relate one part of a scene to another (walls and bed need a domain, disks lie
// inside the box and do not overlap), run once every field has been read and checked alone.
// Internal to src/scene.
#pragma once

#include <optional>
#include <vector>

#include "scene/scene_def.hpp"
#include "scene/yaml_node_reader.hpp"

namespace crater {

/// A disk's nodes, so a message points at the line of the offending body.
struct DiskNodes {
  NodeRef self;
  std::optional<NodeRef> x;
  std::optional<NodeRef> y;
};

/// The nodes the cross-field checks point at, kept while the tree is read.
struct SceneNodes {
  std::optional<NodeRef> walls;
  std::optional<NodeRef> bed;
  std::vector<DiskNodes> projectiles;  ///< one per SceneDef::projectiles entry
  std::vector<DiskNodes> bodies;       ///< one per SceneDef::bodies entry
};

/// Throws InputError at the offending node when the parts of `scene` do not fit together.
void checkScene(const SceneDef& scene, const SceneNodes& nodes);

}  // namespace crater
