#include "gl_functions.hpp"

#include <mutex>
#include <stdexcept>
#include <string>

namespace vl::render::gl {

#define VL_GL_DEFINE(type, name) type name = nullptr;
VL_GL_FUNCTIONS(VL_GL_DEFINE)
#undef VL_GL_DEFINE

void load_functions(ProcAddressFn get_proc_address) {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
#define VL_GL_LOAD(type, name)                                                        \
  name = reinterpret_cast<type>(get_proc_address("gl" #name));                        \
  if (name == nullptr) throw std::runtime_error("OpenGL entry point gl" #name " is missing");
  VL_GL_FUNCTIONS(VL_GL_LOAD)
#undef VL_GL_LOAD
}

void check_error(const char* what) {
  const GLenum error = GetError();
  if (error != GL_NO_ERROR) {
    throw std::runtime_error(std::string("OpenGL error ") + std::to_string(error) + " in " + what);
  }
}

}  // namespace vl::render::gl
