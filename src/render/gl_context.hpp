// An off-screen OpenGL 4.5 core context through OSMesa (llvmpipe), drawing into memory we own.
// Created only when a frame is actually drawn, so a run without frames or movie creates none;
// contextsCreated() lets tests check that.
#pragma once

#include <cstdint>
#include <vector>

struct osmesa_context;  // OSMesaContext, without pulling GL headers into every includer

namespace crater {

class GlContext {
 public:
  /// Creates the context with a width x height RGBA colour buffer, makes it current and
  /// loads the GL functions. Throws std::runtime_error when OSMesa cannot give 4.5 core.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current on the calling thread (cheap when it already is).
  void makeCurrent();

  int width() const { return width_; }
  int height() const { return height_; }

  /// Waits for drawing to end and copies the colour buffer out, row 0 first. GL's row 0 is
  /// the bottom; the renderer draws with y flipped so that row 0 here is the image's top.
  void readPixels(std::vector<std::uint8_t>& rgba);

  /// Number of contexts created in this process so far.
  static int contextsCreated();

 private:
  osmesa_context* context_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;  ///< OSMesa's colour buffer, RGBA8
};

}  // namespace crater
