// `visemelab render` end to end: --text bin writes frames, speech.wav, clip.mp4 and clip.json
// that agree with each other; bad input exits 2 and leaves no clip behind.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/render/image.hpp"

namespace vl::render {
namespace {

int run(const std::string& args) {
  const std::string command = "env -u DISPLAY " + std::string(VISEMELAB_CLI) + " render " + args + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::filesystem::path fresh(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("vl_render_cli_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(RenderCli, TextBinWritesAConsistentClip) {
  const auto dir = fresh("bin");
  ASSERT_EQ(run("--text bin -o " + dir.string()), 0);
  for (const char* f : {"clip.json", "clip.mp4", "speech.wav", "tracks.csv"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / f)) << f;
  }
  const auto meta = nlohmann::json::parse(vl::read_file(dir / "clip.json"));
  for (const char* key : {"word", "segments", "parameter_set", "parameter_set_sha256", "fps", "frames", "duration_s",
                          "software_version"}) {
    EXPECT_TRUE(meta.contains(key)) << key;
  }
  EXPECT_EQ(meta["word"], "bin");
  EXPECT_EQ(meta["audio_source"], "espeak-ng");
  EXPECT_EQ(meta["parameter_set_sha256"].get<std::string>().size(), 64u);
  const double duration = meta["duration_s"].get<double>();
  const std::size_t frames = meta["frames"].get<std::size_t>();
  EXPECT_GT(duration, 0.4);
  EXPECT_LE(std::abs(double(frames) - std::round(duration * 30.0)), 1.0);
  // The segments are sil b ih n sil, ending at the clip's end.
  std::string phones;
  for (const auto& s : meta["segments"]) phones += s["phoneme"].get<std::string>() + " ";
  EXPECT_EQ(phones, "sil b ih n sil ");
  EXPECT_NEAR(meta["segments"].back()["end_s"].get<double>(), duration, 1e-9);

  std::size_t pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "frames")) {
    EXPECT_EQ(e.path().extension(), ".png");
    ++pngs;
  }
  EXPECT_EQ(pngs, frames);
  const media::AudioFormat mono{22050, 1};
  const media::DecodedClip clip = media::decode_clip(dir / "clip.mp4", &mono);
  EXPECT_EQ(clip.frames.size(), pngs);
  EXPECT_NEAR(clip.fps, 30.0, 1e-6);
  EXPECT_FALSE(clip.audio.empty());
  EXPECT_EQ(clip.audio_codec, "aac");
  EXPECT_NEAR(clip.audio_source_duration_s, duration, 0.06);
  ASSERT_FALSE(clip.frames.empty());
  for (std::size_t k : {std::size_t{0}, pngs / 2, pngs - 1}) {
    char name[16];
    std::snprintf(name, sizeof name, "%05zu.png", k);
    const Image png = read_png(dir / "frames" / name);
    EXPECT_EQ(png.width_px, 640);
    EXPECT_EQ(png.height_px, 480);
    EXPECT_LT(mean_abs_difference(image_from(clip.frame(k)), png), 6.0) << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(RenderCli, SegmentsFileGivesSilentSoundTrack) {
  const auto dir = fresh("segments");
  std::filesystem::create_directories(dir);
  vl::write_file_atomically(dir / "ma.csv", "phoneme,start_s,end_s\nsil,0,0.15\nm,0.15,0.25\naa,0.25,0.5\nsil,0.5,0.65\n");
  ASSERT_EQ(run("--segments " + (dir / "ma.csv").string() + " --size 320x240 --view three-quarter --still aa -o " +
                (dir / "out").string()),
            0);
  const auto meta = nlohmann::json::parse(vl::read_file(dir / "out/clip.json"));
  EXPECT_EQ(meta["audio_source"], "silence");
  EXPECT_EQ(meta["view"], "three-quarter");
  EXPECT_EQ(meta["frames"], 20);
  EXPECT_TRUE(std::filesystem::exists(dir / "out/still-aa.png"));
  EXPECT_EQ(read_png(dir / "out/still-aa.png").width_px, 320);
  std::filesystem::remove_all(dir);
}

// A set given per side: clip.json records the midline compromise it was drawn with, and the
// compromise changes the picture; a symmetric set's clip.json has no such key.
TEST(RenderCli, SidedSetRecordsItsMidlineBlend) {
  const auto dir = fresh("sides");
  std::filesystem::create_directories(dir);
  vl::write_file_atomically(dir / "ma.csv", "phoneme,start_s,end_s\nsil,0,0.15\nm,0.15,0.25\naa,0.25,0.5\nsil,0.5,0.65\n");
  const std::string segs = "--segments " + (dir / "ma.csv").string() + " --size 320x240 --still aa --no-frames ";
  ASSERT_EQ(run(segs + "--params asymmetric-example -o " + (dir / "blend").string()), 0);
  ASSERT_EQ(run(segs + "--params asymmetric-example --midline-blend 0 -o " + (dir / "torn").string()), 0);
  ASSERT_EQ(run(segs + "-o " + (dir / "symmetric").string()), 0);
  EXPECT_EQ(nlohmann::json::parse(vl::read_file(dir / "blend/clip.json"))["midline_blend_mm"], 8.0);
  EXPECT_EQ(nlohmann::json::parse(vl::read_file(dir / "torn/clip.json"))["midline_blend_mm"], 0.0);
  EXPECT_FALSE(nlohmann::json::parse(vl::read_file(dir / "symmetric/clip.json")).contains("midline_blend_mm"));
  const Image a = read_png(dir / "blend/still-aa.png"), b = read_png(dir / "torn/still-aa.png");
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) differ += a.rgb[k] != b.rgb[k];
  EXPECT_GT(differ, 100u);
  EXPECT_EQ(run(segs + "--params asymmetric-example --midline-blend -1 -o " + (dir / "bad").string()), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad/clip.json"));
  std::filesystem::remove_all(dir);
}

// The views inside the mouth: the top view at the /t/ of "tea" shows the tongue's contact with
// the palate in yellow and the 62 electrodes of the Reading palate, the touched ones filled black;
// clip.json says which view, with or without the lips, and how many electrodes.
TEST(RenderCli, TopViewShowsTheContactAndTheElectrodes) {
  const auto dir = fresh("top");
  ASSERT_EQ(run("--text tea --view top --still t --no-frames -o " + (dir / "top").string()), 0);
  ASSERT_EQ(run("--text tea --view side-cut --no-lips --no-frames -o " + (dir / "cut").string()), 0);
  const auto top = nlohmann::json::parse(vl::read_file(dir / "top/clip.json"));
  const auto cut = nlohmann::json::parse(vl::read_file(dir / "cut/clip.json"));
  EXPECT_EQ(top["view"], "top");
  EXPECT_EQ(top["lips"], true);
  EXPECT_EQ(top["electrodes"], 62);
  EXPECT_EQ(cut["view"], "side-cut");
  EXPECT_EQ(cut["lips"], false);
  EXPECT_FALSE(cut.contains("electrodes"));
  const Image still = read_png(dir / "top/still-t.png");
  int yellow = 0, black = 0;
  for (int y = 0; y < still.height_px; ++y)
    for (int x = 0; x < still.width_px; ++x) {
      const std::uint8_t* p = still.pixel(x, y);
      yellow += p[0] > 200 && p[1] > 170 && p[2] < 60;
      black += std::max({p[0], p[1], p[2]}) < 25;  // fill 0.05; the open dots' rims are 0.15
    }
  std::printf("top view at the /t/ of tea: %d yellow (contact) and %d black (touched electrodes) pixels\n", yellow, black);
  EXPECT_GT(yellow, 5000);  // measured 13,000-odd: the horseshoe of an alveolar stop
  EXPECT_GT(black, 150);    // about 35 px per touched electrode dot
  std::filesystem::remove_all(dir);
}

TEST(RenderCli, BadInputExitsTwoAndWritesNothing) {
  const auto dir = fresh("bad");
  EXPECT_EQ(run("--text bin --size 641x480 -o " + dir.string()), 2);
  EXPECT_EQ(run("--text bin --view bottom -o " + dir.string()), 2);
  EXPECT_EQ(run("--text bin --view top --epg-layout nosuch -o " + dir.string()), 2);
  EXPECT_EQ(run("--text bin --still zz -o " + dir.string()), 2);
  EXPECT_EQ(run("--text bin --still aa -o " + dir.string()), 2);  // no /aa/ in "bin"
  EXPECT_EQ(run("--text b1n -o " + dir.string()), 2);
  EXPECT_EQ(run("-o " + dir.string()), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "clip.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "clip.mp4"));
}

}  // namespace
}  // namespace vl::render
