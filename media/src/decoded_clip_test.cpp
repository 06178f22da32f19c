// Decodes clips made by the ffmpeg program (vl::test::make_test_clip, an encoder independent of
// video_writer.cpp): testsrc video and sine tones, so frames and pitch can be checked.
#include "visemelab/media/decoded_clip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "visemelab/common/error.hpp"
#include "visemelab/test/clip_maker.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::media {
namespace {

/// Runs the ffmpeg program quietly with `args` (files that are not test clips); true on success.
bool ffmpeg(const std::string& args) {
  return std::system(("ffmpeg -y -loglevel error " + args).c_str()) == 0;
}

// Zero crossings per second of channel `ch` = 2 x the tone frequency.
double tone_hz(const DecodedClip& c, int ch) {
  const int n = c.audio_format.channels;
  int crossings = 0;
  const std::size_t frames = c.audio_frames();
  // Skip the first and last 50 ms (encoder ramp-up and padding).
  const std::size_t skip = c.audio_format.sample_rate_hz / 20;
  for (std::size_t i = skip + 1; i + skip < frames; ++i) {
    if ((c.audio[(i - 1) * n + ch] < 0) != (c.audio[i * n + ch] < 0)) ++crossings;
  }
  return crossings / 2.0 / (static_cast<double>(frames - 2 * skip) / c.audio_format.sample_rate_hz);
}

// swscale writes whole blocks of pixels: a width that is not a multiple of 16 (488, a lesson clip
// of two 240 px views and a gap) ran the last row past the picture's bytes and corrupted the heap
// (seen as a crash in a later malloc; the AddressSanitizer suite reports the write).
TEST(MediaDecodedClip, DecodesWidthsThatAreNotAMultipleOfTheConvertersBlock) {
  const test::TempDir dir("media_decode_odd_width");
  for (const int width : {488, 330, 18}) {
    const auto clip = dir / ("w" + std::to_string(width) + ".mp4");
    test::make_test_clip(clip, {.seconds = 0.2, .fps = 30, .width_px = width, .height_px = 66});
    for (int round = 0; round < 3; ++round) {
      const DecodedClip c = decode_clip(clip, nullptr);
      ASSERT_EQ(c.width, width);
      ASSERT_EQ(c.frames.size(), 6u);
      for (const auto& f : c.frames) EXPECT_EQ(f.size(), static_cast<std::size_t>(width) * 66 * 3);
    }
  }
}

TEST(MediaDecodedClip, DecodesEveryFrameAndTheToneAtTheOutputRate) {
  const test::TempDir dir("media_decode");
  test::make_test_clip(dir / "tone.mp4", {.seconds = 1.0, .fps = 30, .width_px = 320, .height_px = 240});

  const DecodedClip silent = decode_clip(dir / "tone.mp4", nullptr);
  EXPECT_EQ(silent.frames.size(), 30u);
  EXPECT_DOUBLE_EQ(silent.fps, 30.0);
  EXPECT_EQ(silent.width, 320);
  EXPECT_EQ(silent.height, 240);
  ASSERT_EQ(silent.frames[0].size(), 320u * 240u * 3u);
  EXPECT_TRUE(silent.audio.empty());
  EXPECT_NE(silent.frames[0], silent.frames[15]) << "testsrc moves: frames must differ";
  ASSERT_EQ(silent.frame_pts_s.size(), 30u);
  for (std::size_t k = 0; k < 30; ++k) EXPECT_NEAR(silent.frame_pts_s[k], k / 30.0, 1e-3) << "frame " << k;
  EXPECT_TRUE(silent.audio_codec.empty());  // audio not asked for

  const AudioFormat mono{22050, 1};
  const DecodedClip a = decode_clip(dir / "tone.mp4", &mono);
  // AAC frames are 1024 samples: the decoded length is the tone's, to within one frame.
  EXPECT_NEAR(static_cast<double>(a.audio_frames()), 22050.0, 1024.0);
  EXPECT_NEAR(tone_hz(a, 0), 440.0, 3.0);
  EXPECT_EQ(a.audio_codec, "aac");

  const AudioFormat stereo{48000, 2};
  const DecodedClip b = decode_clip(dir / "tone.mp4", &stereo);
  EXPECT_NEAR(static_cast<double>(b.audio_frames()), 48000.0, 48000.0 * 1024 / 22050);
  EXPECT_NEAR(tone_hz(b, 0), 440.0, 3.0);
  EXPECT_NEAR(tone_hz(b, 1), 440.0, 3.0);
  EXPECT_NEAR(b.audio_source_duration_s, a.audio_source_duration_s, 1e-9);

  const std::vector<float> only = decode_audio(dir / "tone.mp4", mono);
  EXPECT_EQ(only.size(), a.audio.size());
}

TEST(MediaDecodedClip, DecodesASeparateAudioFile) {
  // A manifest row may name a separate `audio` file (e.g. a WAV): feedback then plays that.
  const test::TempDir dir("media_decode_wav");
  ASSERT_TRUE(ffmpeg("-f lavfi -i sine=frequency=500:sample_rate=44100:duration=0.8 -ac 2 '" +
                     (dir / "word.wav").string() + "'"));
  const AudioFormat mono{22050, 1};
  const std::vector<float> pcm = decode_audio(dir / "word.wav", mono);
  EXPECT_NEAR(static_cast<double>(pcm.size()), 0.8 * 22050, 2.0);
  DecodedClip c;
  c.audio = pcm;
  c.audio_format = mono;
  EXPECT_NEAR(tone_hz(c, 0), 500.0, 3.0);
}

TEST(MediaDecodedClip, NamesTheFileWhenItCannotDecode) {
  const test::TempDir dir("media_decode_bad");
  try {
    decode_clip(dir / "absent.mp4", nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.mp4"), std::string::npos);
  }
  // Video without audio: fine silently, refused when feedback audio is needed.
  test::make_test_clip(dir / "mute.mp4", {.seconds = 0.4, .fps = 25, .audio = false});
  EXPECT_EQ(decode_clip(dir / "mute.mp4", nullptr).frames.size(), 10u);
  const AudioFormat mono{22050, 1};
  EXPECT_THROW(decode_clip(dir / "mute.mp4", &mono), InputError);
}

}  // namespace
}  // namespace vl::media
