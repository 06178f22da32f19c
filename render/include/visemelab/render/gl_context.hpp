// OpenGL 3.3 core contexts: the thin platform layer under the one drawing path (HeadRenderer).
//
// OffscreenContext needs no display at all: EGL on Mesa's surfaceless platform
// (eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA), EGL_OPENGL_API, core 3.3), drawing
// into a FrameTarget (an FBO). WindowContext is a GLFW window (needs DISPLAY, e.g. Xvfb) for the
// experiment runner and previews; it draws into the default framebuffer and presents with
// swap_buffers(). Both load the GL entry points the renderer uses when they are created.
// A context is current on the thread that created it; use it from that thread only.
//
//   vl::render::OffscreenContext gl;                  // throws std::runtime_error if no EGL
//   vl::render::HeadRenderer renderer(mesh);           // ... see head_renderer.hpp
#pragma once
#include <memory>
#include <string>

#include "visemelab/render/image.hpp"

struct GLFWwindow;

namespace vl::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes this context current on the calling thread.
  virtual void make_current() = 0;
  /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6".
  std::string description() const;
};

/// EGL surfaceless (Mesa) context with no default framebuffer.
class OffscreenContext final : public GlContext {
 public:
  OffscreenContext();
  ~OffscreenContext() override;
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;
  void make_current() override;

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

/// A GLFW window with a core 3.3 context (4x multisampled default framebuffer).
class WindowContext final : public GlContext {
 public:
  WindowContext(int width_px, int height_px, const std::string& title, bool visible = true);
  ~WindowContext() override;
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;
  void make_current() override;

  GLFWwindow* window() const { return window_; }
  void swap_buffers();
  bool should_close() const;
  /// Size of the default framebuffer in pixels.
  void framebuffer_size(int& width_px, int& height_px) const;
  /// Binds the default framebuffer as the draw target (after drawing into a FrameTarget).
  void bind_default_framebuffer();
  /// The back buffer as drawn so far (call before swap_buffers()); for screenshots and tests.
  Image read_back_buffer();

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace vl::render
