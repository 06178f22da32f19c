// `visemelab tutor --pictures` end to end: every view of each phoneme at its targets as PNG files
// of the asked size, the contact in yellow where the tongue touches the palate (/t/) and nowhere
// at /aa/, /ch/'s two phases; bad input exits 2, names the flag or the phoneme, and writes nothing.
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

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
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace vl
