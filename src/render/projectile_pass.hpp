// Render pass: projectiles, in a colour of their own with a marker that turns with them.
#pragma once

#include "core/snapshot.hpp"
#include "render/camera.hpp"
#include "render/gl_buffer.hpp"
#include "render/shader_program.hpp"

namespace crater {

class ProjectilePass {
 public:
  /// Draws every body of kind kProjectile at its angle.
  void draw(const View& view, const Snapshot& snapshot);

 private:
  ShaderProgram program_{"projectile"};
  GlVertexArray vao_;
  GlBuffer instances_;
};

}  // namespace crater
