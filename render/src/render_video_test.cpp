// media::VideoWriter fed the renderer's images: the MP4 has exactly the frames given, at 1/fps
// each, within codec loss, with an AAC audio stream as long as the audio given; an unfinished
// writer leaves no file.
#include <cmath>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/media/video_writer.hpp"
#include "visemelab/render/image.hpp"

namespace vl::render {
namespace {

using media::VideoSettings;
using media::VideoWriter;

// A moving gradient with a bright square so frames differ from each other.
Image pattern(int w, int h, int k) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>((x * 255) / w);
      p[1] = static_cast<std::uint8_t>((y * 255) / h);
      p[2] = static_cast<std::uint8_t>(60 + 40 * (k % 4));  // neighbours differ clearly
      if (std::abs(x - 20 - 4 * k) < 12 && std::abs(y - h / 2) < 12) p[0] = p[1] = p[2] = 240;
    }
  }
  return img;
}

std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("vl_render_video_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(RenderVideo, FramesComeBackExactlyInOrderWithAudio) {
  const auto dir = temp_dir("frames");
  VideoSettings settings;
  settings.width_px = 160;
  settings.height_px = 120;
  settings.fps = 30.0;
  const int rate = 22050;
  std::vector<std::int16_t> audio(static_cast<std::size_t>(1.2 * rate));
  for (std::size_t i = 0; i < audio.size(); ++i) audio[i] = static_cast<std::int16_t>(8000 * std::sin(i * 0.05));
  const int n = 37;  // past frame 30, where missing packet durations used to shift frames
  std::vector<Image> frames;
  {
    VideoWriter out(dir / "clip.mp4", settings, audio, rate);
    for (int k = 0; k < n; ++k) {
      frames.push_back(pattern(160, 120, k));
      out.add_frame(frames.back().view());
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "clip.mp4"));  // not before finish()
    out.finish();
  }
  const media::AudioFormat mono{22050, 1};
  const media::DecodedClip clip = media::decode_clip(dir / "clip.mp4", &mono);
  ASSERT_EQ(clip.frames.size(), static_cast<std::size_t>(n));
  EXPECT_NEAR(clip.fps, 30.0, 1e-6);
  for (int k = 0; k < n; ++k) {
    EXPECT_LT(mean_abs_difference(image_from(clip.frame(k)), frames[k]), 4.0) << "frame " << k;
    EXPECT_NEAR(clip.frame_pts_s[k], k / 30.0, 1e-3) << "frame " << k;
    // Each decoded frame is closest to its own source frame, not a neighbour.
    if (k > 0) {
      EXPECT_LT(mean_abs_difference(image_from(clip.frame(k)), frames[k]), mean_abs_difference(image_from(clip.frame(k)), frames[k - 1]));
    }
  }
  EXPECT_FALSE(clip.audio.empty());
  EXPECT_EQ(clip.audio_codec, "aac");
  EXPECT_NEAR(clip.audio_source_duration_s, 1.2, 0.05);
  // Nothing but the clip in the folder: the temporary was renamed.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(RenderVideo, UnfinishedWriterLeavesNothing) {
  const auto dir = temp_dir("unfinished");
  {
    VideoSettings settings;
    settings.width_px = 64;
    settings.height_px = 48;
    VideoWriter out(dir / "clip.mp4", settings, {}, 0);
    out.add_frame(pattern(64, 48, 0).view());
  }  // destroyed without finish(), as when rendering throws
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(RenderVideo, WrongFrameSizeIsRejected) {
  const auto dir = temp_dir("size");
  VideoSettings settings;
  settings.width_px = 64;
  settings.height_px = 48;
  VideoWriter out(dir / "clip.mp4", settings, {}, 0);
  EXPECT_THROW(out.add_frame(pattern(32, 48, 0).view()), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vl::render
