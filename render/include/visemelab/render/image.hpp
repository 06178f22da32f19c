// An 8-bit RGB picture (top row first) and its PNG input/output through OpenImageIO.
//
//   vl::render::Image frame = target.read();
//   vl::render::write_png("frames/00000.png", frame);          // atomically: complete or absent
//   vl::render::Image back = vl::render::read_png("frames/00000.png");
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "visemelab/media/rgb_frame.hpp"

namespace vl::render {

struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;  ///< width*height*3 bytes, rows top to bottom

  Image() = default;
  Image(int width, int height) : width_px(width), height_px(height), rgb(static_cast<std::size_t>(width) * height * 3, 0) {}
  const std::uint8_t* pixel(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width_px + x) * 3; }
  std::uint8_t* pixel(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width_px + x) * 3; }
  /// The picture as the media code takes it (the video writer); valid while the image lives.
  media::RgbFrameView view() const { return {rgb.data(), width_px, height_px}; }
};

/// PNG compression level 0..9; frames use a fast level (1) because PNG writing runs once per
/// frame beside the encoder (zlib at level 6 costs ~3x the time for ~10% smaller files).
inline constexpr int kFastPngCompression = 1;

/// Writes through a temporary and commit_file(); throws std::runtime_error on failure.
void write_png(const std::filesystem::path& path, const Image& image, int compression = kFastPngCompression);
/// Writes straight to `path`, for files inside a folder that is itself committed by renaming
/// it (the clip's frames): no per-file temporary and fsync.
void write_png_in_place(const std::filesystem::path& path, const Image& image, int compression = kFastPngCompression);
/// Reads any 8-bit picture OpenImageIO opens, as RGB; throws InputError naming the file.
Image read_png(const std::filesystem::path& path);

/// A copy of a tightly packed RGB24 picture (a decoded clip's frame, media::DecodedClip::frame).
Image image_from(media::RgbFrameView view);

/// Mean over all channels of |a - b| in 0..255 units; the sizes must match.
double mean_abs_difference(const Image& a, const Image& b);

}  // namespace vl::render
