// Render pass: grains and other bodies (not the projectile) as flat-coloured disks.
#pragma once

#include <vector>

#include "core/snapshot.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/gl_buffer.hpp"
#include "render/shader_program.hpp"

namespace crater {

class DiskPass {
 public:
  /// Draws every non-projectile body of the snapshot in colours[i] (one per body).
  void draw(const View& view, const Snapshot& snapshot, const std::vector<Rgb8>& colours);

 private:
  ShaderProgram program_{"disks"};
  GlVertexArray vao_;
  GlBuffer instances_;  ///< one DiskRecord per disk, read by disks.vert
};

}  // namespace crater
