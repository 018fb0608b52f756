// OSMesa context creation. Facts measured on Debian 12 (Mesa 22.3, llvmpipe): 4.5 core works,
// 4.6 does not; glibc trimming the heap after each frame makes llvmpipe several times slower.
#include "render/gl_context.hpp"

#include <GL/osmesa.h>
#include <malloc.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>

#include "render/gl_api.hpp"

namespace crater {
namespace {

std::atomic<int> g_contexts_created{0};

// llvmpipe allocates and frees large tiles every frame; with the default thresholds glibc
// returns them to the kernel each time and the page faults dominate.
void tuneHeapOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
  });
}

}  // namespace

GlContext::GlContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::runtime_error("image size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is out of range (1..16384)");
  }
  tuneHeapOnce();
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            4,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            5,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error("OSMesa could not create an OpenGL 4.5 core context");
  }
  ++g_contexts_created;
  buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  gl::loadFunctions();
  gl::Viewport(0, 0, width, height);
}

GlContext::~GlContext() {
  if (OSMesaGetCurrentContext() == context_) {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }
  OSMesaDestroyContext(context_);
}

void GlContext::makeCurrent() {
  if (OSMesaGetCurrentContext() != context_) {
    OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
  }
}

void GlContext::readPixels(std::vector<std::uint8_t>& rgba) {
  makeCurrent();
  rgba.resize(buffer_.size());
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl::ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl::checkError("glReadPixels");
}

int GlContext::contextsCreated() { return g_contexts_created.load(); }

}  // namespace crater
