#include "visemelab/runner/decoded_clip.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "harness.hpp"
#include "visemelab/common/error.hpp"

namespace vl::runner {
namespace {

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

TEST(RunnerDecodedClip, DecodesEveryFrameAndTheToneAtTheOutputRate) {
  const auto dir = test::fresh_dir("decode");
  test::make_clip(dir / "tone.mp4", 1.0, 30, 320, 240, 440);

  const DecodedClip silent = decode_clip(dir / "tone.mp4", nullptr);
  EXPECT_EQ(silent.frames.size(), 30u);
  EXPECT_DOUBLE_EQ(silent.fps, 30.0);
  EXPECT_EQ(silent.width, 320);
  EXPECT_EQ(silent.height, 240);
  ASSERT_EQ(silent.frames[0].size(), 320u * 240u * 3u);
  EXPECT_TRUE(silent.audio.empty());
  EXPECT_NE(silent.frames[0], silent.frames[15]) << "testsrc moves: frames must differ";

  const AudioFormat mono{22050, 1};
  const DecodedClip a = decode_clip(dir / "tone.mp4", &mono);
  // AAC frames are 1024 samples: the decoded length is the tone's, to within one frame.
  EXPECT_NEAR(static_cast<double>(a.audio_frames()), 22050.0, 1024.0);
  EXPECT_NEAR(tone_hz(a, 0), 440.0, 3.0);

  const AudioFormat stereo{48000, 2};
  const DecodedClip b = decode_clip(dir / "tone.mp4", &stereo);
  EXPECT_NEAR(static_cast<double>(b.audio_frames()), 48000.0, 48000.0 * 1024 / 22050);
  EXPECT_NEAR(tone_hz(b, 0), 440.0, 3.0);
  EXPECT_NEAR(tone_hz(b, 1), 440.0, 3.0);
  EXPECT_NEAR(b.audio_source_duration_s, a.audio_source_duration_s, 1e-9);

  const std::vector<float> only = decode_audio(dir / "tone.mp4", mono);
  EXPECT_EQ(only.size(), a.audio.size());
}

TEST(RunnerDecodedClip, DecodesASeparateAudioFile) {
  // A manifest row may name a separate `audio` file (e.g. a WAV): feedback then plays that.
  const auto dir = test::fresh_dir("decode_wav");
  ASSERT_EQ(test::run_program({"ffmpeg", "-y", "-loglevel", "error", "-f", "lavfi", "-i",
                               "sine=frequency=500:sample_rate=44100:duration=0.8", "-ac", "2",
                               (dir / "word.wav").string()})
                .exit_code,
            0);
  const AudioFormat mono{22050, 1};
  const std::vector<float> pcm = decode_audio(dir / "word.wav", mono);
  EXPECT_NEAR(static_cast<double>(pcm.size()), 0.8 * 22050, 2.0);
  DecodedClip c;
  c.audio = pcm;
  c.audio_format = mono;
  EXPECT_NEAR(tone_hz(c, 0), 500.0, 3.0);
}

TEST(RunnerDecodedClip, NamesTheFileWhenItCannotDecode) {
  const auto dir = test::fresh_dir("decode_bad");
  try {
    decode_clip(dir / "absent.mp4", nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.mp4"), std::string::npos);
  }
  // Video without audio: fine silently, refused when feedback audio is needed.
  ASSERT_EQ(test::run_program({"ffmpeg", "-y", "-loglevel", "error", "-f", "lavfi", "-i",
                               "testsrc=size=160x120:rate=25:duration=0.4", "-c:v", "libx264", "-bf", "0",
                               (dir / "mute.mp4").string()})
                .exit_code,
            0);
  EXPECT_EQ(decode_clip(dir / "mute.mp4", nullptr).frames.size(), 10u);
  const AudioFormat mono{22050, 1};
  EXPECT_THROW(decode_clip(dir / "mute.mp4", &mono), InputError);
}

}  // namespace
}  // namespace vl::runner
