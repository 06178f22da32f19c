#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <mutex>
#include <vector>
#include <stdexcept>
#include <string>

#include "gl_functions.hpp"
#include "visemelab/render/gl_context.hpp"

namespace vl::render {
namespace {

void* glfw_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

void ensure_glfw() {
  static std::once_flag once;
  static bool ok = false;
  std::call_once(once, [] { ok = glfwInit() == GLFW_TRUE; });
  if (!ok) {
    const char* description = nullptr;
    glfwGetError(&description);
    throw std::runtime_error(std::string("glfwInit failed (is DISPLAY set?): ") +
                             (description ? description : "no description"));
  }
}

}  // namespace

WindowContext::WindowContext(int width_px, int height_px, const std::string& title, bool visible) {
  ensure_glfw();
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width_px, height_px, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const char* description = nullptr;
    glfwGetError(&description);
    throw std::runtime_error(std::string("glfwCreateWindow (OpenGL 3.3 core) failed: ") +
                             (description ? description : "no description"));
  }
  make_current();
  gl::load_functions(&glfw_proc);
}

WindowContext::~WindowContext() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
}

void WindowContext::make_current() { glfwMakeContextCurrent(window_); }
void WindowContext::swap_buffers() { glfwSwapBuffers(window_); }
bool WindowContext::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void WindowContext::framebuffer_size(int& width_px, int& height_px) const {
  glfwGetFramebufferSize(window_, &width_px, &height_px);
}
void WindowContext::bind_default_framebuffer() { gl::BindFramebuffer(GL_FRAMEBUFFER, 0); }

Image WindowContext::read_back_buffer() {
  int width = 0, height = 0;
  framebuffer_size(width, height);
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::ReadBuffer(GL_BACK);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(width) * height * 3);
  gl::ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  gl::check_error("WindowContext::read_back_buffer");
  Image image(width, height);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::copy_n(rows.data() + row * (height - 1 - y), row, image.rgb.data() + row * y);
  }
  return image;
}

}  // namespace vl::render
