// A linked GLSL program made from one pass's shaders/<pass>.vert and shaders/<pass>.frag.
#pragma once

#include <string>

namespace crater {

class ShaderProgram {
 public:
  /// Compiles and links the embedded <pass>.vert and <pass>.frag, with gl_bindings.hpp pasted
  /// after each #version line. Throws std::runtime_error with the compiler's log.
  explicit ShaderProgram(const std::string& pass);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  unsigned id() const { return program_; }

 private:
  unsigned program_ = 0;
};

}  // namespace crater
