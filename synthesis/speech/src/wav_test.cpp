#include <gtest/gtest.h>
#include <sndfile.h>

#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/common/version.hpp"
#include "visemelab/speech/speech.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

TEST(SpeechWav, LengthAndSamplesReadBackAndMatchTheSegments) {
  const Speech s = synthesize_word("bite", &Lexicon::bundled());
  const fs::path dir = fs::path(::testing::TempDir()) / "speech_wav";
  fs::create_directories(dir);
  const fs::path path = dir / "bite.wav";
  write_wav(path, s);

  SF_INFO info{};
  SNDFILE* f = sf_open(path.c_str(), SFM_READ, &info);
  ASSERT_NE(f, nullptr) << sf_strerror(nullptr);
  EXPECT_EQ(info.samplerate, 22050);
  EXPECT_EQ(info.channels, 1);
  EXPECT_EQ(info.format, SF_FORMAT_WAV | SF_FORMAT_PCM_16);
  std::vector<short> back(static_cast<std::size_t>(info.frames));
  EXPECT_EQ(sf_read_short(f, back.data(), info.frames), info.frames);
  const char* software = sf_get_string(f, SF_STR_SOFTWARE);
  const char* comment = sf_get_string(f, SF_STR_COMMENT);
  ASSERT_NE(software, nullptr);
  EXPECT_NE(std::string(software).find(software_version()), std::string::npos);
  ASSERT_NE(comment, nullptr);
  EXPECT_NE(std::string(comment).find("phonemes: b ay t"), std::string::npos) << comment;
  EXPECT_NE(std::string(comment).find(Lexicon::bundled().sha256()), std::string::npos) << comment;
  sf_close(f);

  EXPECT_EQ(back, std::vector<short>(s.samples.begin(), s.samples.end()));
  const double file_s = static_cast<double>(info.frames) / info.samplerate;
  EXPECT_NEAR(file_s, to_segments(s).back().end_s, 0.020);
  EXPECT_NEAR(file_s, s.phonemes.back().end_s + kSpeechEdgeSilence_s, 0.020);
  // No temporary left beside the output.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
}

TEST(SpeechWav, UnwritableDirectoryThrowsAndLeavesNothing) {
  const Speech s = synthesize_word("bite", nullptr);
  EXPECT_THROW(write_wav("/nonexistent-dir/bite.wav", s), std::runtime_error);
  EXPECT_FALSE(fs::exists("/nonexistent-dir/bite.wav"));
}

}  // namespace
}  // namespace vl
