// The OpenGL 3.3 core entry points the renderer uses, loaded at run time through the current
// platform's GetProcAddress (eglGetProcAddress or glfwGetProcAddress), so one drawing path works
// in both contexts. A minimal loader instead of GLEW/epoxy: the list below is all we call.
// Private to vl_render: include it only from the library's .cpp files.
#pragma once
#include <GL/glcorearb.h>

namespace vl::render::gl {

#define VL_GL_FUNCTIONS(X)                                                         \
  X(PFNGLGETSTRINGPROC, GetString)                                                 \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                             \
  X(PFNGLGETERRORPROC, GetError)                                                   \
  X(PFNGLVIEWPORTPROC, Viewport)                                                   \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                               \
  X(PFNGLCLEARPROC, Clear)                                                         \
  X(PFNGLENABLEPROC, Enable)                                                       \
  X(PFNGLDISABLEPROC, Disable)                                                     \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                                 \
  X(PFNGLFINISHPROC, Finish)                                                       \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                               \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                             \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                               \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                     \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                               \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                               \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                               \
  X(PFNGLBUFFERDATAPROC, BufferData)                                               \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                         \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                         \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                             \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer)                           \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                     \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                           \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                               \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                                 \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                                 \
  X(PFNGLCULLFACEPROC, CullFace)                                                   \
  X(PFNGLCREATESHADERPROC, CreateShader)                                           \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                           \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                         \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                             \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                   \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                           \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                         \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                           \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                               \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                             \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                           \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                 \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                               \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                               \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                                   \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                                   \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                               \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                               \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                                               \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                                 \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                     \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                     \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                     \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                               \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                   \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                   \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)       \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                             \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)

#define VL_GL_DECLARE(type, name) extern type name;
VL_GL_FUNCTIONS(VL_GL_DECLARE)
#undef VL_GL_DECLARE

using ProcAddressFn = void* (*)(const char* name);

/// Resolves every entry point above, once per process; throws std::runtime_error naming the
/// first one missing. Called by each context after it is made current: the pointers are
/// context-independent dispatch stubs (libglvnd's, whether EGL or GLFW resolved them), so the
/// first context's serve every later one, on any thread.
void load_functions(ProcAddressFn get_proc_address);

/// Throws std::runtime_error with `what` and the GL error code if glGetError reports one.
void check_error(const char* what);

}  // namespace vl::render::gl
