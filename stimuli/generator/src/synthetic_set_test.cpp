// A three-word synthetic set: rendered, hashed, and incremental on rerun.
#include "visemelab/stimuli/synthetic_set.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/synthesis/parameter_set.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

TEST(SyntheticSet, RendersHashesAndRerendersOnlyWhatChanged) {
  const fs::path root = fs::temp_directory_path() / ("vl_synth_set_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string baseline = std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json";
  SyntheticSetOptions o;
  o.width_px = 160;
  o.height_px = 120;
  o.quiet = true;
  const std::vector<std::string> words = {"bin", "stew", "fin"};
  auto r1 = build_synthetic_set(words, TalkerSpec{"baseline", TalkerKind::Synthetic, baseline}, o, root);
  EXPECT_EQ(r1.rendered, 3u);
  EXPECT_EQ(r1.reused, 0u);

  StimulusManifest m = StimulusManifest::load(root);
  ASSERT_EQ(m.entries().size(), 3u);
  const std::string set_hash = sha256_file(baseline);
  for (const auto& e : m.entries()) {
    EXPECT_EQ(e.sha256, sha256_file(m.clip_path(e))) << e.word;
    EXPECT_EQ(e.parameter_set_sha256, set_hash);
    EXPECT_EQ(e.talker, "baseline");
    EXPECT_NEAR(e.frames, e.duration_s * 30.0, 1.0) << e.word;
    EXPECT_TRUE(fs::exists(m.audio_path(e)));
  }
  EXPECT_TRUE(m.verify().empty());

  // Same command again: nothing to render.
  auto r2 = build_synthetic_set(words, TalkerSpec{"baseline", TalkerKind::Synthetic, baseline}, o, root);
  EXPECT_EQ(r2.rendered, 0u);
  EXPECT_EQ(r2.reused, 3u);

  // A damaged clip and a new word are rendered; the rest is kept.
  fs::resize_file(root / "stew" / "clip.mp4", 100);
  auto r3 = build_synthetic_set({"bin", "stew", "fin", "pot"}, TalkerSpec{"baseline", TalkerKind::Synthetic, baseline}, o, root);
  EXPECT_EQ(r3.rendered, 2u);
  EXPECT_EQ(r3.reused, 2u);
  EXPECT_TRUE(StimulusManifest::load(root).verify().empty());

  // A changed parameter set re-renders everything; a word that left the list leaves the manifest.
  ParameterSet revised = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/revised.json");
  auto r4 = build_synthetic_set({"bin", "fin"}, TalkerSpec{"baseline", TalkerKind::Synthetic, revised.source_path()}, o, root);
  EXPECT_EQ(r4.rendered, 2u);
  StimulusManifest m4 = StimulusManifest::load(root);
  EXPECT_EQ(m4.entries().size(), 2u);
  EXPECT_EQ(m4.find("pot", "baseline"), nullptr);
  EXPECT_EQ(m4.find("bin", "baseline")->parameter_set_sha256, revised.sha256());
  fs::remove_all(root);
}

TEST(SyntheticSet, BadOptionsAndFilesAreNamed) {
  SyntheticSetOptions o;
  o.quiet = true;
  o.width_px = 641;
  const fs::path root = fs::temp_directory_path() / "vl_synth_bad";
  try {
    build_synthetic_set({"bin"}, TalkerSpec{"b", TalkerKind::Synthetic, "/nonexistent.json"}, o, root);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "width_px");  // the field, not a command-line flag
    EXPECT_STREQ(e.what(), "width_px: must be even and between 16 and 4096 (H.264 with yuv420p), got 641");
  }
  o.width_px = 640;
  o.view = "bottom";
  EXPECT_THROW(o.validate(), OptionError);
  o.view = "front";
  o.workers = 0;
  try {
    o.validate();
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "workers");
  }
  o.workers = 1;
  try {
    build_synthetic_set({"bin"}, TalkerSpec{"b", TalkerKind::Synthetic, "/nonexistent.json"}, o, root);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent.json"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(root));
}

}  // namespace
}  // namespace vl
