// The stimulus manifest: pinned columns, round trip, verification of a tampered/missing clip.
#include "visemelab/stimuli/manifest.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl {
namespace {

struct ManifestFixture : ::testing::Test {
  std::filesystem::path dir = std::filesystem::path(VISEMELAB_BINARY_DIR) / "test_scratch" /
                              ("manifest_" + std::to_string(::getpid()));
  void SetUp() override {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "bin");
    std::filesystem::create_directories(dir / "dip");
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  void write(const std::filesystem::path& rel, const std::string& bytes) {
    std::ofstream(dir / rel, std::ios::binary) << bytes;
  }
  ManifestEntry entry(const std::string& word, const std::string& talker) {
    const std::filesystem::path clip = std::filesystem::path(word) / "clip.mp4";
    write(clip, "fake mp4 of " + word);
    write(std::filesystem::path(word) / "speech.wav", "fake wav of " + word);
    return ManifestEntry{word, talker, clip, std::filesystem::path(word) / "speech.wav", sha256_file(dir / clip),
                         0.6, 18, 30.0, "data/parameter_sets/baseline.json", std::string(64, 'e'), "0.1.0+gtest"};
  }
};

TEST_F(ManifestFixture, WritesThePinnedColumnsAndReadsBackEveryField) {
  StimulusManifest m(dir);
  m.add(entry("dip", "baseline"));
  m.add(entry("bin", "baseline"));
  m.save();
  const std::string text = read_file(dir / "manifest.csv");
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header,
            "word,talker,clip,audio,sha256,duration_s,frames,fps,parameter_set,parameter_set_sha256,software_version");
  // Sorted: bin before dip, whatever the order of add().
  EXPECT_EQ(text.substr(header.size() + 1, 34), "bin,baseline,bin/clip.mp4,bin/spee");
  EXPECT_EQ(m.sha256(), sha256_hex(text));

  const StimulusManifest back = StimulusManifest::load(dir);  // folder or file both work
  ASSERT_EQ(back.entries().size(), 2u);
  const ManifestEntry* e = back.find("DIP", "baseline");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->clip, std::filesystem::path("dip/clip.mp4"));
  EXPECT_EQ(e->audio, std::filesystem::path("dip/speech.wav"));
  EXPECT_EQ(e->sha256, sha256_hex("fake mp4 of dip"));
  EXPECT_EQ(e->duration_s, 0.6);
  EXPECT_EQ(e->frames, 18);
  EXPECT_EQ(e->fps, 30.0);
  EXPECT_EQ(e->parameter_set_sha256, std::string(64, 'e'));
  EXPECT_EQ(e->software_version, "0.1.0+gtest");
  EXPECT_EQ(back.find("dip", "revised"), nullptr);
  EXPECT_EQ(back.clip_path(*e), dir / "dip" / "clip.mp4");
  EXPECT_EQ(back.sha256(), m.sha256());
  EXPECT_TRUE(back.verify().empty());
  EXPECT_EQ(StimulusManifest::load(dir / "manifest.csv").entries().size(), 2u);
}

TEST_F(ManifestFixture, VerificationNamesTamperedAndMissingFiles) {
  StimulusManifest m(dir);
  m.add(entry("bin", "baseline"));
  m.add(entry("dip", "baseline"));
  m.save();
  write("bin/clip.mp4", "fake mp4 of bin, re-encoded by someone");
  std::filesystem::remove(dir / "dip" / "speech.wav");
  const StimulusManifest back = StimulusManifest::load(dir);
  const auto problems = back.verify();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].file, dir / "bin" / "clip.mp4");
  EXPECT_NE(problems[0].problem.find("sha256 is " + sha256_hex("fake mp4 of bin, re-encoded by someone")),
            std::string::npos) << problems[0].to_string();
  EXPECT_EQ(problems[1].file, dir / "dip" / "speech.wav");
  EXPECT_NE(problems[1].problem.find("missing"), std::string::npos);

  // Preflight over several sets for the (word, talker) pairs of a session.
  std::vector<StimulusManifest> sets{back};
  const std::vector<std::pair<std::string, std::string>> needed = {{"dip", "baseline"}, {"sing", "baseline"}};
  const auto pre = verify_stimuli(sets, needed);
  ASSERT_EQ(pre.size(), 2u);
  EXPECT_NE(pre[0].problem.find("missing"), std::string::npos);  // dip's audio
  EXPECT_NE(pre[1].problem.find("no clip for word 'sing'"), std::string::npos) << pre[1].to_string();
  std::filesystem::remove(dir / "bin" / "clip.mp4");
  const auto gone = back.verify();
  EXPECT_EQ(gone[0].file, dir / "bin" / "clip.mp4");
  EXPECT_NE(gone[0].problem.find("missing"), std::string::npos);
}

TEST_F(ManifestFixture, TimingColumnsOnlyInASetWithATimedClipAndRefusedHalfFilled) {
  StimulusManifest m(dir);
  m.add(entry("dip", "baseline"));
  ManifestEntry timed = entry("bin", "baseline");
  timed.timing_set = "../natural";
  timed.timing_talker = "natural";
  timed.timing_recording_sha256 = std::string(64, 'b');
  timed.timing_alignment_sha256 = std::string(64, 'c');
  m.add(timed);
  m.save();
  const std::string text = read_file(dir / "manifest.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "word,talker,clip,audio,sha256,duration_s,frames,fps,parameter_set,parameter_set_sha256,software_version,"
            "timing_set,timing_talker,timing_recording_sha256,timing_alignment_sha256");
  const StimulusManifest back = StimulusManifest::load(dir);
  const ManifestEntry* e = back.find("bin", "baseline");
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->timed());
  EXPECT_EQ(e->timing_set, std::filesystem::path("../natural"));
  EXPECT_EQ(e->timing_recording_sha256, std::string(64, 'b'));
  EXPECT_EQ(e->timing_alignment_sha256, std::string(64, 'c'));
  EXPECT_FALSE(back.find("dip", "baseline")->timed());
  EXPECT_EQ(back.timing_alignment_path(*e), dir / "bin" / "timing.csv");
  // Its alignment file is missing: verify() says so.
  const auto problems = back.verify();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].file, dir / "bin" / "timing.csv");

  // Half a timing record is refused, naming the column.
  timed.timing_alignment_sha256 = "";
  StimulusManifest half(dir);
  EXPECT_THROW(half.add(timed), InputError);
  timed.timing_alignment_sha256 = std::string(64, 'c');
  timed.timing_talker = "";
  try {
    half.add(timed);
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("columns 'timing_set', 'timing_talker'"), std::string::npos) << err.what();
  }
}

// A clip of a reshaped talker adds head_sha256, last, after the timing columns when there are
// any; a set without one is written as before.
TEST_F(ManifestFixture, HeadColumnOnlyInASetWithAReshapedTalker) {
  StimulusManifest m(dir);
  m.add(entry("dip", "baseline"));
  ManifestEntry ann = entry("bin", "ann");
  ann.head_sha256 = std::string(64, 'd');
  m.add(ann);
  m.save();
  std::string text = read_file(dir / "manifest.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "word,talker,clip,audio,sha256,duration_s,frames,fps,parameter_set,parameter_set_sha256,software_version,head_sha256");
  StimulusManifest back = StimulusManifest::load(dir);
  EXPECT_EQ(back.find("bin", "ann")->head_sha256, std::string(64, 'd'));
  EXPECT_EQ(back.find("dip", "baseline")->head_sha256, "");
  // With a timed clip too: the timing columns, then head_sha256.
  ManifestEntry timed = entry("dip", "ann");
  timed.timing_set = "../natural";
  timed.timing_talker = "natural";
  timed.timing_recording_sha256 = std::string(64, 'b');
  timed.timing_alignment_sha256 = std::string(64, 'c');
  timed.head_sha256 = std::string(64, 'd');
  back.add(timed);
  back.save();
  text = read_file(dir / "manifest.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "word,talker,clip,audio,sha256,duration_s,frames,fps,parameter_set,parameter_set_sha256,software_version,"
            "timing_set,timing_talker,timing_recording_sha256,timing_alignment_sha256,head_sha256");
  EXPECT_EQ(StimulusManifest::load(dir).find("dip", "ann")->head_sha256, std::string(64, 'd'));
  ann.head_sha256 = "not-a-hash";
  StimulusManifest bad(dir);
  EXPECT_THROW(bad.add(ann), InputError);
}

TEST_F(ManifestFixture, BadManifestsAreRefusedWithFileAndLine) {
  write("manifest.csv", "word,talker,clip\nbin,baseline,bin/clip.mp4\n");
  EXPECT_THROW(StimulusManifest::load(dir), InputError);
  const std::string header =
      "word,talker,clip,audio,sha256,duration_s,frames,fps,parameter_set,parameter_set_sha256,software_version\n";
  const std::string good_hash(64, 'a');
  write("manifest.csv", header + "bin,baseline,bin/clip.mp4,,nothex,0.5,15,30,,,v\n");
  try {
    StimulusManifest::load(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.csv:2: column 'sha256'"), std::string::npos) << e.what();
  }
  write("manifest.csv", header + "bin,baseline,/abs/clip.mp4,," + good_hash + ",0.5,15,30,,,v\n");
  EXPECT_THROW(StimulusManifest::load(dir), InputError);
  write("manifest.csv", header + "bin,baseline,bin/clip.mp4,," + good_hash + ",0.5,15,30,,,v\n" +
                            "bin,baseline,bin/clip2.mp4,," + good_hash + ",0.5,15,30,,,v\n");
  try {
    StimulusManifest::load(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.csv:3: duplicate row"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vl
