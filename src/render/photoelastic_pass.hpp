// Render pass: the disks in the synthetic photoelastic mode, light computed per pixel from
// each disk's contact loads (see photoelastic.hpp).
#pragma once

#include "core/snapshot.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/gl_buffer.hpp"
#include "render/shader_program.hpp"

namespace crater {

class PhotoelasticPass {
 public:
  PhotoelasticPass();
  ~PhotoelasticPass();
  PhotoelasticPass(const PhotoelasticPass&) = delete;
  PhotoelasticPass& operator=(const PhotoelasticPass&) = delete;

  /// Draws every non-projectile body; fringe_value is f_sigma [N/m].
  void draw(const View& view, const Snapshot& snapshot, const Colormap& colormap,
            double fringe_value);

 private:
  ShaderProgram program_{"photoelastic"};
  GlVertexArray vao_;
  GlBuffer instances_;     ///< one DiskRecord per disk
  GlBuffer loads_;         ///< ContactLoad, grouped by disk
  unsigned colormap_ = 0;  ///< 256 x 1 texture of the colour map in use
  std::string colormap_name_;
};

}  // namespace crater
