#include "visemelab/render/frame_target.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "gl_functions.hpp"

namespace vl::render {
namespace {

void check_complete(const char* which) {
  const GLenum status = gl::CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string("offscreen framebuffer (") + which + ") incomplete: status " +
                             std::to_string(status));
  }
}

}  // namespace

FrameTarget::FrameTarget(int width_px, int height_px, int samples)
    : width_(width_px), height_(height_px), samples_(samples) {
  if (width_px < 16 || height_px < 16 || width_px > 8192 || height_px > 8192 || width_px % 2 || height_px % 2) {
    throw std::invalid_argument("FrameTarget: size must be even and between 16 and 8192 pixels");
  }
  GLint max_samples = 0;
  gl::GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::max(0, std::min(samples, static_cast<int>(max_samples)));

  gl::GenRenderbuffers(1, &ms_colour_);
  gl::BindRenderbuffer(GL_RENDERBUFFER, ms_colour_);
  gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
  gl::GenRenderbuffers(1, &ms_depth_);
  gl::BindRenderbuffer(GL_RENDERBUFFER, ms_depth_);
  gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width_, height_);
  gl::GenFramebuffers(1, &ms_fbo_);
  gl::BindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_colour_);
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_depth_);
  check_complete("multisampled");

  gl::GenRenderbuffers(1, &resolve_colour_);
  gl::BindRenderbuffer(GL_RENDERBUFFER, resolve_colour_);
  gl::RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  gl::GenFramebuffers(1, &resolve_fbo_);
  gl::BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour_);
  check_complete("resolve");
  gl::BindRenderbuffer(GL_RENDERBUFFER, 0);
  gl::BindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
  gl::check_error("FrameTarget setup");
}

FrameTarget::~FrameTarget() {
  const GLuint fbos[] = {ms_fbo_, resolve_fbo_};
  const GLuint rbs[] = {ms_colour_, ms_depth_, resolve_colour_};
  gl::DeleteFramebuffers(2, fbos);
  gl::DeleteRenderbuffers(3, rbs);
}

void FrameTarget::bind() { gl::BindFramebuffer(GL_FRAMEBUFFER, ms_fbo_); }

Image FrameTarget::read() {
  Image image;
  read(image);
  return image;
}

void FrameTarget::read(Image& into) {
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  gl::BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  gl::ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  if (into.width_px != width_ || into.height_px != height_) into = Image(width_, height_);
  // RGBA is the framebuffer's own layout (a plain copy in llvmpipe; GL_RGB takes a slower
  // conversion path); drop alpha and flip GL's bottom-to-top rows while copying out.
  const std::size_t width = static_cast<std::size_t>(width_);
  thread_local std::vector<std::uint8_t> scratch;
  scratch.resize(width * 4 * height_);
  gl::ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, scratch.data());
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = scratch.data() + width * 4 * (height_ - 1 - y);
    std::uint8_t* dst = into.rgb.data() + width * 3 * y;
    for (std::size_t x = 0; x < width; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  gl::BindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
  gl::check_error("FrameTarget::read");
}

}  // namespace vl::render
