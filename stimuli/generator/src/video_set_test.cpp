// The natural-talker set: clips the test encodes itself (testsrc video + sine audio, H.264 +
// AAC), one deliberately truncated, one missing.
#include "visemelab/stimuli/video_set.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/test/clip_maker.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

class VideoSet : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(root / "rec");
    test::make_test_clip(root / "rec" / "bin.mp4", {.seconds = 0.5});
    test::make_test_clip(root / "rec" / "fin.mov", {.seconds = 0.4});
  }
  test::TempDir dir{"video_set"};
  fs::path root = dir.path();
};

TEST_F(VideoSet, IndexesSoundRecordingsWithHashes) {
  VideoSetOptions o;
  o.quiet = true;
  auto report = build_video_set({"bin", "fin"}, TalkerSpec{"natural", TalkerKind::Video, root / "rec"}, o, root / "set");
  EXPECT_EQ(report.clips, 2u);
  StimulusManifest m = StimulusManifest::load(root / "set");
  const ManifestEntry* bin = m.find("bin", "natural");
  ASSERT_NE(bin, nullptr);
  EXPECT_EQ(bin->sha256, sha256_file(root / "rec" / "bin.mp4"));
  EXPECT_EQ(bin->frames, 15);
  EXPECT_NEAR(bin->fps, 30.0, 1e-6);
  EXPECT_TRUE(bin->parameter_set_sha256.empty());
  EXPECT_TRUE(m.verify().empty());
  EXPECT_TRUE(fs::equivalent(m.clip_path(*bin), root / "rec" / "bin.mp4"));  // referenced in place
}

TEST_F(VideoSet, RefusesTruncatedSilentAndMissingNamingEach) {
  test::make_test_clip(root / "rec" / "pot.mp4", {.seconds = 0.5});
  fs::resize_file(root / "rec" / "pot.mp4", fs::file_size(root / "rec" / "pot.mp4") / 2);
  test::make_test_clip(root / "rec" / "stew.mp4", {.seconds = 0.5, .audio = false});
  VideoSetOptions o;
  o.quiet = true;
  try {
    build_video_set({"bin", "fin", "pot", "stew", "thin"}, TalkerSpec{"natural", TalkerKind::Video, root / "rec"}, o,
                    root / "set");
    FAIL() << "set accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("pot.mp4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("stew.mp4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("thin"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("bin.mp4"), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(root / "set"));  // nothing written
  // Missing words alone: the error names the option that would build the set.
  try {
    build_video_set({"bin", "thin"}, TalkerSpec{"natural", TalkerKind::Video, root / "rec"}, o, root / "set");
    FAIL() << "set accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "allow_missing");
    EXPECT_NE(std::string(e.what()).find("1 word(s): thin"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root / "set"));
  // allow_missing tolerates the missing word, never the broken files.
  o.allow_missing = true;
  EXPECT_THROW(build_video_set({"bin", "pot", "thin"}, TalkerSpec{"natural", TalkerKind::Video, root / "rec"}, o, root / "set"),
               InputError);
  auto report = build_video_set({"bin", "fin", "thin"}, TalkerSpec{"natural", TalkerKind::Video, root / "rec"}, o, root / "set");
  EXPECT_EQ(report.clips, 2u);
  EXPECT_EQ(report.missing_words, std::vector<std::string>{"thin"});
}

TEST_F(VideoSet, CopyPutsClipsInsideTheSet) {
  VideoSetOptions o;
  o.quiet = true;
  o.copy = true;
  build_video_set({"bin"}, TalkerSpec{"natural", TalkerKind::Video, root / "rec"}, o, root / "set");
  StimulusManifest m = StimulusManifest::load(root / "set");
  EXPECT_EQ(m.find("bin", "natural")->clip, fs::path("bin/bin.mp4"));
  EXPECT_TRUE(m.verify().empty());
}

TEST(Talker, ValidateNamesTheField) {
  EXPECT_NO_THROW((TalkerSpec{"baseline", TalkerKind::Synthetic, "baseline.json"}.validate()));
  try {
    TalkerSpec{"two words", TalkerKind::Video, "rec"}.validate();
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "name");
  }
  try {
    TalkerSpec{"natural", TalkerKind::Video, ""}.validate();
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "source");
  }
}

}  // namespace
}  // namespace vl
