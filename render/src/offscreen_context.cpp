#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

#include "gl_functions.hpp"
#include "visemelab/render/gl_context.hpp"

namespace vl::render {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("offscreen OpenGL (EGL surfaceless): " + what + " failed, EGL error 0x" +
                           [] {
                             char buf[16];
                             std::snprintf(buf, sizeof buf, "%04x", static_cast<unsigned>(eglGetError()));
                             return std::string(buf);
                           }());
}

void* egl_proc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

// Context creation and destruction are serialised across the process. Stimulus workers each
// create their own context at the same moment, and Mesa's EGL keeps its list of displays (and
// each display's state) under locks of its own (futexes) that ThreadSanitizer cannot see: it
// reported the display that one worker allocated in eglInitialize "racing" with the next
// worker's lookup of the same display. A mutex of ours makes the order visible; it is taken once
// per context, around calls that take milliseconds anyway, so it costs nothing measurable.
std::mutex& egl_setup_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::string GlContext::description() const {
  const auto* renderer = reinterpret_cast<const char*>(gl::GetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(gl::GetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + "; " + (version ? version : "?");
}

OffscreenContext::OffscreenContext() {
  const std::lock_guard<std::mutex> lock(egl_setup_mutex());
  // Plain eglGetDisplay(EGL_DEFAULT_DISPLAY) fails without EGL_PLATFORM=surfaceless
  // (docs/architecture.md, Pitfalls); ask for the surfaceless platform explicitly.
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) fail("eglInitialize");
  display_ = display;
  if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
  // Without EGL_PBUFFER_BIT eglChooseConfig returns nothing on this platform (docs/architecture.md, Pitfalls).
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_RED_SIZE,     8,               EGL_GREEN_SIZE,      8,
                                   EGL_BLUE_SIZE,    8,               EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count < 1) fail("eglChooseConfig");
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    fail("eglCreateContext(OpenGL 3.3 core)");
  }
  context_ = context;
  make_current();
  gl::load_functions(&egl_proc);
}

OffscreenContext::~OffscreenContext() {
  const std::lock_guard<std::mutex> lock(egl_setup_mutex());
  auto display = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
  // eglTerminate is not called: the display is shared by every context of the process (EGL
  // returns the same display handle), and terminating it would destroy the others.
}

void OffscreenContext::make_current() {
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_))) {
    fail("eglMakeCurrent");
  }
}

}  // namespace vl::render
