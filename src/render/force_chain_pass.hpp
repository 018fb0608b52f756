// Render pass: force chains, one segment per contact between the centres of the two bodies
// (or from the centre to the wall), wider and darker the larger its normal force.
#pragma once

#include "core/snapshot.hpp"
#include "render/camera.hpp"
#include "render/gl_buffer.hpp"
#include "render/shader_program.hpp"

namespace crater {

/// Largest contact normal force of the snapshot [N] (0 with no contacts).
double largestNormalForce(const Snapshot& snapshot);

class ForceChainPass {
 public:
  /// Draws every contact with |F_n| > 0; reference_force [N] gets the widest, darkest line.
  void draw(const View& view, const Snapshot& snapshot, double reference_force);

 private:
  ShaderProgram program_{"force_chains"};
  GlVertexArray vao_;
  GlBuffer instances_;
};

}  // namespace crater
