// An offscreen framebuffer to draw into: 4x multisampled colour + depth, resolved into a
// single-sampled FBO before glReadPixels (reading a multisampled buffer directly is an error).
//
//   vl::render::FrameTarget target(640, 480);   // with a context current
//   target.bind();  renderer.draw(cam, 640, 480);
//   vl::render::Image img = target.read();     // or target.read(img) to reuse the buffer
#pragma once
#include <cstdint>

#include "visemelab/render/image.hpp"

namespace vl::render {

class FrameTarget {
 public:
  FrameTarget(int width_px, int height_px, int samples = 4);
  ~FrameTarget();
  FrameTarget(const FrameTarget&) = delete;
  FrameTarget& operator=(const FrameTarget&) = delete;

  int width_px() const { return width_; }
  int height_px() const { return height_; }
  int samples() const { return samples_; }
  /// Makes the multisampled buffer the draw target.
  void bind();
  /// Resolves the samples and reads the picture back (top row first).
  Image read();
  void read(Image& into);

 private:
  int width_, height_, samples_;
  std::uint32_t ms_fbo_ = 0, ms_colour_ = 0, ms_depth_ = 0, resolve_fbo_ = 0, resolve_colour_ = 0;
};

}  // namespace vl::render
