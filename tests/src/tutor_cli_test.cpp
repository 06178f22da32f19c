// `visemelab tutor --pictures` end to end: every view of each phoneme at its targets as PNG files
// of the asked size, the contact in yellow where the tongue touches the palate (/t/) and nowhere
// at /aa/, /ch/'s two phases; --export's lesson clips; bad input exits 2, names the flag, the
// phoneme or the word, and writes nothing.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/render/image.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl {
namespace {

std::string tutor(const std::string& args) { return "env -u DISPLAY " + std::string(VISEMELAB_CLI) + " tutor " + args; }

int yellow_pixels(const std::filesystem::path& png) {
  const render::Image img = render::read_png(png);
  int n = 0;
  for (int y = 0; y < img.height_px; ++y)
    for (int x = 0; x < img.width_px; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      n += p[0] > 200 && p[1] > 170 && p[2] < 60;
    }
  return n;
}

TEST(TutorCli, PicturesShowEachViewAndTheContact) {
  const test::TempDir dir("tutor_cli_pictures");
  const auto out = dir / "pictures";
  const test::CommandResult r =
      test::run_command(tutor("--pictures " + out.string() + " --phoneme t --phoneme aa --phoneme ch --size 320x240"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* ph : {"t", "aa", "ch"})
    for (const char* view : {"front", "side", "side-cut", "top", "views"})
      EXPECT_TRUE(std::filesystem::exists(out / (std::string(ph) + "-" + view + ".png"))) << ph << " " << view;
  for (const char* f : {"ch-closure-side-cut.png", "ch-closure-top.png", "ch-release-side-cut.png", "ch-release-top.png", "ch-phases.png"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const render::Image one = render::read_png(out / "t-top.png"), grid = render::read_png(out / "t-views.png");
  EXPECT_EQ(one.width_px, 320);
  EXPECT_EQ(one.height_px, 240);
  EXPECT_EQ(grid.width_px, 2 * 320 + 8);
  EXPECT_EQ(grid.height_px, 2 * 240 + 8);
  const int t = yellow_pixels(out / "t-top.png"), aa = yellow_pixels(out / "aa-top.png");
  std::printf("top view, yellow contact pixels: /t/ %d, /aa/ %d\n", t, aa);
  EXPECT_GT(t, 2000);
  EXPECT_EQ(aa, 0);
  EXPECT_GT(yellow_pixels(out / "ch-closure-top.png"), yellow_pixels(out / "ch-release-top.png"))
      << "the closure touches more of the palate than its release into /sh/";
}

// --export: lesson clips that decode with FFmpeg to the frames lessons.csv states, a quarter-speed
// clip of a word with four times the frames of the normal one and its sound four times as long
// (the speech time-stretched), both listed.
TEST(TutorCli, ExportedLessonClipsDecodeToTheirFrames) {
  const test::TempDir dir("tutor_cli_export");
  const auto words = dir.write("words.txt", "tie\nsash\n");
  const auto out = dir / "lessons";
  for (const char* speed : {"1", "0.25"}) {
    const test::CommandResult r = test::run_command(tutor("--export " + out.string() + " --words " + words.string() +
                                                          " --speed " + speed + " --size 240x180"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const CsvTable index = read_csv(out / "lessons.csv");
  ASSERT_EQ(index.rows.size(), 4u);
  std::map<std::string, std::size_t> frames;
  std::map<std::string, double> duration_s;  // lessons.csv: the word's duration / speed
  for (const auto& row : index.rows) {
    const std::string clip = index.text(row, "clip");
    const media::DecodedClip d = media::decode_clip(out / clip, nullptr);
    EXPECT_EQ(d.frames.size(), static_cast<std::size_t>(index.number(row, "frames"))) << clip;
    EXPECT_EQ(d.width, 2 * 240 + 8) << clip;
    EXPECT_EQ(index.text(row, "sha256"), sha256_file(out / clip)) << clip;
    frames[clip] = d.frames.size();
    duration_s[clip] = index.number(row, "duration_s");
  }
  for (const char* w : {"tie", "sash"}) {
    const std::size_t n = frames.at(std::string(w) + ".mp4"), q = frames.at(std::string(w) + "-slow4.mp4");
    std::printf("%s: %zu frames at speed 1, %zu at 1/4\n", w, n, q);
    EXPECT_NEAR(double(q), 4.0 * double(n - 1) + 1.0, 4.0) << w;
  }
  const media::AudioFormat mono{22050, 1};
  const media::DecodedClip normal = media::decode_clip(out / "tie.mp4", &mono);
  const media::DecodedClip quarter = media::decode_clip(out / "tie-slow4.mp4", &mono);
  EXPECT_GT(normal.audio.size(), 10000u) << "the speech at speed 1";
  std::printf("tie: sound %.3f s at speed 1 (the word %.3f s), %.3f s at 1/4 (the word x 4 %.3f s)\n",
              normal.audio_source_duration_s, duration_s.at("tie.mp4"), quarter.audio_source_duration_s,
              duration_s.at("tie-slow4.mp4"));
  // The slowed clip's sound is the speech stretched by 4: four times the word, as the speed-1
  // clip's is the word, to within an AAC frame (1024 samples, 46 ms: the encoder pads the last
  // one; measured +40 ms at speed 1, +21 ms at 1/4). Unstretched it would last 0.61 s.
  EXPECT_NEAR(normal.audio_source_duration_s, duration_s.at("tie.mp4"), 0.046);
  EXPECT_NEAR(quarter.audio_source_duration_s, duration_s.at("tie-slow4.mp4"), 0.046);
}

TEST(TutorCli, BadInputExitsTwoNamingItAndWritesNothing) {
  const test::TempDir dir("tutor_cli_bad");
  const auto out = dir / "pictures";
  const test::CommandResult bad_phoneme = test::run_command(tutor("--pictures " + out.string() + " --phoneme zz"));
  EXPECT_EQ(bad_phoneme.exit_code, 2);
  EXPECT_NE(bad_phoneme.err.find("'zz'"), std::string::npos) << bad_phoneme.err;
  const test::CommandResult bad_size = test::run_command(tutor("--pictures " + out.string() + " --size 321x240"));
  EXPECT_EQ(bad_size.exit_code, 2);
  EXPECT_NE(bad_size.err.find("--size"), std::string::npos) << bad_size.err;
  const test::CommandResult bad_set = test::run_command(tutor("--pictures " + out.string() + " --params /nonexistent.json"));
  EXPECT_EQ(bad_set.exit_code, 2);
  EXPECT_NE(bad_set.err.find("/nonexistent.json"), std::string::npos) << bad_set.err;
  const auto words = dir.write("words.txt", "tie\nxqzv\n");
  const test::CommandResult bad_word = test::run_command(tutor("--export " + out.string() + " --words " + words.string()));
  EXPECT_EQ(bad_word.exit_code, 2);
  EXPECT_NE(bad_word.err.find("xqzv"), std::string::npos) << bad_word.err;
  const test::CommandResult bad_speed = test::run_command(tutor("--export " + out.string() + " --words " + words.string() + " --speed 0.3"));
  EXPECT_EQ(bad_speed.exit_code, 2);
  EXPECT_NE(bad_speed.err.find("--speed"), std::string::npos) << bad_speed.err;
  // Neither: the window, which needs a display.
  const test::CommandResult neither = test::run_command(tutor(""));
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_NE(neither.err.find("DISPLAY"), std::string::npos) << neither.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace vl
