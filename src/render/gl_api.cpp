// Loading the GL entry points by name from OSMesa (see gl_api.hpp for why not a loader library).
#include "render/gl_api.hpp"

#include <GL/osmesa.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace crater::gl {

void loadFunctions() {
  static std::once_flag once;
  std::call_once(once, [] {
#define CRATER_GL_LOAD(name, type)                                                        \
  name = reinterpret_cast<decltype(name)>(OSMesaGetProcAddress("gl" #name));           \
  if (name == nullptr) {                                                               \
    throw std::runtime_error("OSMesa does not provide gl" #name                        \
                             " (needs OpenGL 4.5 core; is libOSMesa from Mesa >= 20?)"); \
  }
    CRATER_GL_FUNCTIONS(CRATER_GL_LOAD)
#undef CRATER_GL_LOAD
  });
}

void checkError(const char* what) {
  const GLenum error = GetError();
  if (error != GL_NO_ERROR) {
    throw std::runtime_error(std::string("OpenGL error 0x") + std::to_string(error) + " in " +
                             what);
  }
}

}  // namespace crater::gl
