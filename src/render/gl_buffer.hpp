// A GL buffer object owned by one pass, refilled every frame (orphaning the old storage, so
// llvmpipe never waits for the previous frame's draws).
#pragma once

#include <vector>

#include "render/gl_api.hpp"

namespace crater {

class GlBuffer {
 public:
  GlBuffer() { gl::GenBuffers(1, &id_); }
  ~GlBuffer() { gl::DeleteBuffers(1, &id_); }
  GlBuffer(const GlBuffer&) = delete;
  GlBuffer& operator=(const GlBuffer&) = delete;

  /// Replaces the contents with `records` and binds the buffer to `target`.
  template <typename Record>
  void fill(GLenum target, const std::vector<Record>& records) {
    gl::BindBuffer(target, id_);
    gl::BufferData(target, static_cast<GLsizeiptr>(records.size() * sizeof(Record)),
                   records.data(), GL_STREAM_DRAW);
  }
  /// Fills it as shader storage at binding `index` (binding::kInstanceBuffer, ...).
  template <typename Record>
  void fillStorage(GLuint index, const std::vector<Record>& records) {
    fill(GL_SHADER_STORAGE_BUFFER, records);
    gl::BindBufferBase(GL_SHADER_STORAGE_BUFFER, index, id_);
  }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

/// The empty vertex array object that core profile requires bound for any draw.
class GlVertexArray {
 public:
  GlVertexArray() { gl::GenVertexArrays(1, &id_); }
  ~GlVertexArray() { gl::DeleteVertexArrays(1, &id_); }
  GlVertexArray(const GlVertexArray&) = delete;
  GlVertexArray& operator=(const GlVertexArray&) = delete;
  void bind() const { gl::BindVertexArray(id_); }

 private:
  GLuint id_ = 0;
};

}  // namespace crater
