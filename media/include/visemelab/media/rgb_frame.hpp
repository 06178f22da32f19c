// A video frame in memory, borrowed: tightly packed RGB, 8 bits per channel, top row first.
// The one picture type the media code shares with its users (the renderer's images, the
// runner's window), so that neither has to know the other's.
//
//   vl::media::RgbFrameView f{image.rgb.data(), image.width_px, image.height_px};
#pragma once
#include <cstdint>

namespace vl::media {

struct RgbFrameView {
  const std::uint8_t* pixels = nullptr;
  int width = 0;
  int height = 0;
};

}  // namespace vl::media
