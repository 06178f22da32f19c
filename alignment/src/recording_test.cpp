#include "visemelab/alignment/recording.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_wav.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/test/error_of.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::align {
namespace {

using ::testing::HasSubstr;

std::string header_error(const std::string& bytes) {
  return vl::test::error_of([&] { check_wav_header(bytes, "rec.wav"); });
}

TEST(Recording, ReadsSamplesAndRate) {
  vl::test::TempDir dir("recording");
  const std::vector<float> samples{0.0f, 0.5f, -0.5f, 0.25f};
  const auto path = dir.write("a.wav", test::wav_bytes(samples, 16000));
  const Recording r = read_recording(path);
  EXPECT_EQ(r.sample_rate_hz, 16000);
  ASSERT_EQ(r.samples.size(), 4u);
  EXPECT_NEAR(r.samples[1], 0.5f, 1e-4f);
  EXPECT_NEAR(r.samples[2], -0.5f, 1e-4f);
  EXPECT_DOUBLE_EQ(r.duration_s(), 4.0 / 16000.0);
}

TEST(Recording, AveragesChannels) {
  vl::test::TempDir dir("recording");
  // Interleaved stereo: left 0.5, right -0.1 in every frame.
  const auto path = dir.write("s.wav", test::wav_bytes({0.5f, -0.1f, 0.5f, -0.1f}, 22050, 2));
  const Recording r = read_recording(path);
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_NEAR(r.samples[0], 0.2f, 1e-4f);
}

TEST(Recording, HeaderErrorsNameTheField) {
  const std::string good = test::wav_bytes({0.1f, 0.2f}, 16000);
  EXPECT_EQ(header_error(good), "(accepted)");
  EXPECT_THAT(header_error("RIFF"), HasSubstr("rec.wav: RIFF header: the file is 4 bytes"));
  std::string bad = good;
  bad.replace(0, 4, "RIFX");
  EXPECT_THAT(header_error(bad), HasSubstr("RIFF header: chunk id is not 'RIFF'"));
  bad = good;
  bad.replace(8, 4, "AVI ");
  EXPECT_THAT(header_error(bad), HasSubstr("form type is not 'WAVE'"));
  bad = good;
  bad[22] = 0;  // channels
  EXPECT_THAT(header_error(bad), HasSubstr("rec.wav: fmt chunk: channels is 0"));
  bad = good;
  bad[24] = bad[25] = bad[26] = bad[27] = 0;  // sample rate
  EXPECT_THAT(header_error(bad), HasSubstr("fmt chunk: sample_rate is 0 Hz"));
  bad = good;
  bad[20] = 7;  // audio format
  EXPECT_THAT(header_error(bad), HasSubstr("fmt chunk: audio_format is 7"));
  bad = good;
  bad[32] = 4;  // block align
  EXPECT_THAT(header_error(bad), HasSubstr("fmt chunk: block_align is 4"));
  bad = good;
  bad.replace(36, 4, "junk");
  EXPECT_THAT(header_error(bad), HasSubstr("data chunk: missing"));
  EXPECT_THAT(header_error(good.substr(0, 12)), HasSubstr("fmt chunk: missing"));
  // A chunk whose size is near 4 GiB ends the search (it once wrapped to a step of 0 and looped).
  std::string huge = good.substr(0, 12) + "JUNK";
  test::put32(huge, 0xFFFFFFF8u);
  EXPECT_THAT(header_error(huge + good.substr(12)), HasSubstr("fmt chunk: missing"));
}

TEST(Recording, UnreadableFilesAreInputErrors) {
  vl::test::TempDir dir("recording");
  EXPECT_THROW(read_recording(dir / "none.wav"), InputError);
  const auto text = dir.write("text.wav", "phoneme,start_s,end_s\n");
  EXPECT_THAT(vl::test::error_of([&] { read_recording(text); }), HasSubstr("text.wav: RIFF header"));
}

}  // namespace
}  // namespace vl::align
