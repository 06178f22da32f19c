// Test clips from the ffmpeg program: its testsrc pattern (moving, so frames differ) and a sine
// tone, encoded by an encoder independent of media::VideoWriter.
//   vl::test::make_test_clip(dir / "bin.mp4", {.seconds = 0.5});
//   vl::test::make_test_clip(dir / "fin.mov", {.seconds = 0.4, .audio = false});
//   vl::test::make_test_clip(dir / "bin.mov", {.seconds = 0.9, .audio_wav = "bin.wav", .pcm_audio = true});
#pragma once
#include <filesystem>

namespace vl::test {

struct TestClip {
  double seconds = 1.0;
  int fps = 30;
  int width_px = 160;
  int height_px = 120;
  bool audio = true;   ///< an AAC sine tone at 22050 Hz
  int tone_hz = 440;
  /// The sound of this WAV file instead of the tone, padded with silence or cut to `seconds`.
  std::filesystem::path audio_wav{};
  bool pcm_audio = false;  ///< 16-bit PCM instead of AAC (exact length; .mov, .mkv)
};

/// H.264 (yuv420p, no B-frames) + AAC (or PCM) in the container the file name says. Throws
/// std::runtime_error with the command if ffmpeg fails.
void make_test_clip(const std::filesystem::path& out, const TestClip& clip = {});

}  // namespace vl::test
