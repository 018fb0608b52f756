// The OpenGL entry points the renderer calls, loaded through OSMesaGetProcAddress. libepoxy
// does not work with OSMesa, and linking libGL beside libOSMesa makes glGetString return
// NULL, so we load exactly what we use. Call them as gl::Clear(...), never glClear(...).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

/// Every GL function used anywhere in src/render, with its pointer type: gl.h declares the
/// OpenGL 1.1 ones, glext.h gives a PFN...PROC type for the rest. Add a line before calling
/// a new one.
#define CRATER_GL_FUNCTIONS(X) \
  X(BindTexture, decltype(&::glBindTexture)) X(Clear, decltype(&::glClear)) \
  X(ClearColor, decltype(&::glClearColor)) X(DeleteTextures, decltype(&::glDeleteTextures)) \
  X(Disable, decltype(&::glDisable)) X(DrawArrays, decltype(&::glDrawArrays)) \
  X(Enable, decltype(&::glEnable)) X(Finish, decltype(&::glFinish)) \
  X(GenTextures, decltype(&::glGenTextures)) X(GetError, decltype(&::glGetError)) \
  X(GetIntegerv, decltype(&::glGetIntegerv)) X(GetString, decltype(&::glGetString)) \
  X(PixelStorei, decltype(&::glPixelStorei)) X(ReadPixels, decltype(&::glReadPixels)) \
  X(Scissor, decltype(&::glScissor)) \
  X(TexImage2D, decltype(&::glTexImage2D)) X(TexParameteri, decltype(&::glTexParameteri)) \
  X(Viewport, decltype(&::glViewport)) \
  X(ActiveTexture, PFNGLACTIVETEXTUREPROC) X(AttachShader, PFNGLATTACHSHADERPROC) \
  X(BindBuffer, PFNGLBINDBUFFERPROC) X(BindBufferBase, PFNGLBINDBUFFERBASEPROC) \
  X(BindVertexArray, PFNGLBINDVERTEXARRAYPROC) \
  X(BlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC) X(BufferData, PFNGLBUFFERDATAPROC) \
  X(CompileShader, PFNGLCOMPILESHADERPROC) X(CreateProgram, PFNGLCREATEPROGRAMPROC) \
  X(CreateShader, PFNGLCREATESHADERPROC) X(DeleteBuffers, PFNGLDELETEBUFFERSPROC) \
  X(DeleteProgram, PFNGLDELETEPROGRAMPROC) X(DeleteShader, PFNGLDELETESHADERPROC) \
  X(DeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC) \
  X(EnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC) \
  X(GenBuffers, PFNGLGENBUFFERSPROC) X(GenVertexArrays, PFNGLGENVERTEXARRAYSPROC) \
  X(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC) X(GetProgramiv, PFNGLGETPROGRAMIVPROC) \
  X(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC) X(GetShaderiv, PFNGLGETSHADERIVPROC) \
  X(LinkProgram, PFNGLLINKPROGRAMPROC) X(ShaderSource, PFNGLSHADERSOURCEPROC) \
  X(Uniform1f, PFNGLUNIFORM1FPROC) X(UseProgram, PFNGLUSEPROGRAMPROC) \
  X(VertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)

namespace crater::gl {

#define CRATER_GL_DECLARE(name, type) inline type name = nullptr;
CRATER_GL_FUNCTIONS(CRATER_GL_DECLARE)
#undef CRATER_GL_DECLARE

/// Loads every function above from the current OSMesa context (once per process; Mesa's
/// entry points are the same for every context). Throws std::runtime_error naming a
/// missing one.
void loadFunctions();

/// Throws std::runtime_error naming `what` when glGetError reports an error.
void checkError(const char* what);

}  // namespace crater::gl
