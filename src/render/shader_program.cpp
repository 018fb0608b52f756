#include "render/shader_program.hpp"

#include <stdexcept>
#include <string_view>

#include "render/gl_api.hpp"
#include "render/shader_sources.hpp"

namespace crater {
namespace {

// The shader's text with the shared bindings header inserted after its first (#version)
// line; "#line 2" keeps the compiler's line numbers those of the file.
std::string withBindings(std::string_view file_name) {
  const std::string_view text = embeddedShader(file_name);
  if (text.empty()) {
    throw std::runtime_error("no embedded shader " + std::string(file_name) +
                             " (is it in shaders/ and was CMake rerun?)");
  }
  const std::size_t end_of_version = text.find('\n');
  if (text.substr(0, 8) != "#version" || end_of_version == std::string_view::npos) {
    throw std::runtime_error("shader " + std::string(file_name) +
                             " must start with a #version line");
  }
  std::string source(text.substr(0, end_of_version + 1));
  source += embeddedShader("gl_bindings.hpp");
  source += "\n#line 2\n";
  source += text.substr(end_of_version + 1);
  return source;
}

GLuint compile(GLenum stage, const std::string& file_name) {
  const std::string source = withBindings(file_name);
  const GLuint shader = gl::CreateShader(stage);
  const char* text = source.c_str();
  gl::ShaderSource(shader, 1, &text, nullptr);
  gl::CompileShader(shader);
  GLint ok = 0;
  gl::GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl::GetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl::DeleteShader(shader);
    throw std::runtime_error("shader " + file_name + " does not compile:\n" + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& pass) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, pass + ".vert");
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, pass + ".frag");
  program_ = gl::CreateProgram();
  gl::AttachShader(program_, vertex);
  gl::AttachShader(program_, fragment);
  gl::LinkProgram(program_);
  gl::DeleteShader(vertex);
  gl::DeleteShader(fragment);
  GLint ok = 0;
  gl::GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl::GetProgramInfoLog(program_, sizeof log, nullptr, log);
    gl::DeleteProgram(program_);
    throw std::runtime_error("shaders of pass " + pass + " do not link:\n" + log);
  }
}

ShaderProgram::~ShaderProgram() { gl::DeleteProgram(program_); }

void ShaderProgram::use() const { gl::UseProgram(program_); }

}  // namespace crater
