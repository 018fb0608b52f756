// Render pass: the box's flat walls, as bands just outside the box.
#pragma once

#include "core/snapshot.hpp"
#include "render/camera.hpp"
#include "render/shader_program.hpp"

namespace crater {

class WallPass {
 public:
  WallPass();
  ~WallPass();
  WallPass(const WallPass&) = delete;
  WallPass& operator=(const WallPass&) = delete;

  /// Draws each wall the snapshot has (nothing in free space).
  void draw(const View& view, const Snapshot& snapshot);

 private:
  ShaderProgram program_{"walls"};
  unsigned vao_ = 0;
  unsigned vertices_ = 0;
};

}  // namespace crater
