// The runner's preflight over a synthetic set timed to the natural talker (docs/formats.md §6.1,
// "timing" columns): with both sets given, the natural clip of each word must be the recording
// the synthetic clip was timed from; a changed hash refuses the session naming the clip, the
// column and both hashes.
#include "visemelab/runner/preflight.hpp"

#include <gtest/gtest.h>

#include "visemelab/common/sha256.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::runner {
namespace {

namespace fs = std::filesystem;

struct TimedSets : ::testing::Test {
  test::TempDir dir{"preflight"};
  StimulusManifest natural{dir / "natural"}, synthetic{dir / "syn"};
  std::vector<PlanTrial> trials = {{"P01", "A", 1, 1, false, "bin", "syn"}, {"P01", "A", 1, 2, false, "bin", "natural"}};

  void SetUp() override {
    const fs::path rec = dir.write("natural/bin.mov", "the natural recording of bin");
    natural.add({"bin", "natural", "bin.mov", "", sha256_file(rec), 0.9, 27, 30.0, "", "", "0.1.0+gtest"});
    natural.save();
    const fs::path clip = dir.write("syn/bin/clip.mp4", "a synthetic clip of bin");
    const fs::path timing = dir.write("syn/bin/timing.csv", "phoneme,start_s,end_s,confidence\n");
    dir.write("syn/bin/speech.wav", "its sound");
    ManifestEntry e{"bin", "syn", "bin/clip.mp4", "bin/speech.wav", sha256_file(clip), 0.9, 27, 30.0, "baseline",
                    std::string(64, 'e'), "0.1.0+gtest"};
    e.timing_set = "../natural";
    e.timing_talker = "natural";
    e.timing_recording_sha256 = sha256_file(rec);
    e.timing_alignment_sha256 = sha256_file(timing);
    synthetic.add(e);
    synthetic.save();
  }
  std::vector<std::string> preflight() {
    const std::vector<StimulusManifest> sets = {StimulusManifest::load(dir / "natural"),
                                                StimulusManifest::load(dir / "syn")};
    return preflight_stimuli(sets, trials);
  }
};

TEST_F(TimedSets, PassWhenTheNaturalClipIsTheRecordingThatTimedTheSyntheticOne) {
  EXPECT_TRUE(preflight().empty());
}

TEST_F(TimedSets, RefuseANaturalRecordingChangedAfterTheTimingNamingClipFieldAndBothHashes) {
  const std::string timed_from = sha256_file(dir / "natural" / "bin.mov");
  const fs::path rec = dir.write("natural/bin.mov", "a new take of bin");
  ManifestEntry row = *natural.find("bin", "natural");
  row.sha256 = sha256_file(rec);  // the natural set was rebuilt; the synthetic one was not
  natural.add(row);
  natural.save();
  const auto problems = preflight();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], (dir / "syn" / "bin" / "clip.mp4").string() +
                             ": timed from a different recording than the natural talker's clip: column "
                             "'timing_recording_sha256' is " + timed_from + ", but " +
                             (dir / "natural" / "manifest.csv").string() + " gives 'bin', talker 'natural' sha256 " +
                             row.sha256 + " (the recording changed after the clip was timed from it: rebuild the "
                             "synthetic set timed from this natural set)");
}

TEST_F(TimedSets, RefuseAChangedAlignmentAndSkipTheNaturalCheckWhenItsSetIsNotGiven) {
  dir.write("syn/bin/timing.csv", "phoneme,start_s,end_s,confidence\nsil,0,0.9,1.000\n");
  const std::vector<StimulusManifest> only_synthetic = {StimulusManifest::load(dir / "syn")};
  const std::vector<PlanTrial> synthetic_trials = {trials[0]};
  const auto problems = preflight_stimuli(only_synthetic, synthetic_trials);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("timing.csv: sha256 is "), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find("manifest column 'timing_alignment_sha256' says"), std::string::npos) << problems[0];
}

}  // namespace
}  // namespace vl::runner
