// The text of shaders/*.vert, shaders/*.frag and gl_bindings.hpp, embedded into the binary at
// build time by cmake/render.cmake (which generates the definition), so a program using the
// renderer needs no files beside it.
#pragma once

#include <string_view>

namespace crater {

/// The embedded file with this name ("disks.vert", "gl_bindings.hpp"); empty when none.
std::string_view embeddedShader(std::string_view file_name);

}  // namespace crater
