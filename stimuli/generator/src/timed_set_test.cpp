// Synthetic clips timed to the natural talker (natural_timing.hpp, synthetic_set.hpp with
// timing_from): Festival speaks the words (a real, independent talker), ffmpeg makes each a
// video recording of an exact length with that sound, build_video_set indexes them as the
// natural set, and the synthetic set is timed from it. Everything is checked on the written
// files: clip.json, timing.csv, tracks.csv, manifest.csv and the MP4 through the media decoder.
// Skipped when festival or its voice is not installed.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "visemelab/alignment/aligner.hpp"
#include "visemelab/alignment/natural_recordings.hpp"
#include "visemelab/alignment/testing/festival.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/render/clip_metadata.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/stimuli/natural_timing.hpp"
#include "visemelab/stimuli/synthetic_set.hpp"
#include "visemelab/stimuli/video_set.hpp"
#include "visemelab/test/clip_maker.hpp"
#include "visemelab/test/error_of.hpp"
#include "visemelab/test/temp_dir.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

constexpr double kFps = 30.0;

class TimedSet : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!align::testing::festival_available()) GTEST_SKIP() << "festival or festvox-kallpc16k not installed";
    fs::create_directories(root / "rec");
  }
  /// Festival's `spoken` as the natural recording of `word`: FOLDER/<word>.mov, `seconds` long
  /// (its sound padded with silence), H.264 at 30 fps + 16-bit PCM (an exact length).
  void record(const std::string& spoken, const std::string& word, double seconds) {
    const auto said = align::testing::speak_with_festival({spoken}, 1.0, root / "festival" / word);
    test::make_test_clip(root / "rec" / (word + ".mov"),
                         {.seconds = seconds, .audio_wav = said.front().wav, .pcm_audio = true});
  }
  void natural_set(const std::vector<std::string>& words) {
    VideoSetOptions vo;
    vo.quiet = true;
    build_video_set(words, TalkerSpec{"natural", TalkerKind::Video, root / "rec"}, vo, root / "natural");
  }
  SyntheticSetOptions timed_options(bool audio) const {
    SyntheticSetOptions o;
    o.width_px = 160;
    o.height_px = 120;
    o.fps = kFps;
    o.quiet = true;
    o.timing_from = root / "natural";
    o.audio_from_recording = audio;
    return o;
  }
  SyntheticSetReport timed_set(const std::vector<std::string>& words, bool audio = true) {
    return build_synthetic_set(words, TalkerSpec{"syn", TalkerKind::Synthetic, baseline}, timed_options(audio),
                               root / "syn");
  }
  test::TempDir dir{"timed_set"};
  fs::path root = dir.path();
  std::string baseline = std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json";
};

TEST_F(TimedSet, ClipTimedToA09sRecordingLasts09sWithTheAlignmentsBoundaries) {
  record("bin", "bin", 0.9);
  natural_set({"bin"});
  const SyntheticSetReport r = timed_set({"bin"});
  EXPECT_EQ(r.rendered, 1u);

  // The alignment of the recording, made here as `visemelab align` makes it.
  const align::Aligner aligner(Lexicon::bundled());
  const align::WordAlignment a = aligner.align("bin", align::read_word_recording(root / "rec" / "bin.mov"));
  ASSERT_EQ(a.status, align::AlignStatus::Ok) << a.problem;
  ASSERT_NEAR(a.segments.back().end_s, 0.9, 1.0 / 16000);  // the recording's length

  // clip.json: the alignment's segments, boundary for boundary, and the recording's length.
  const fs::path clip = root / "syn" / "bin";
  const render::ClipMetadata m = render::read_clip_metadata(clip / "clip.json");
  ASSERT_EQ(m.segments.size(), a.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    EXPECT_EQ(m.segments[i].phoneme, a.segments[i].phoneme) << i;
    EXPECT_NEAR(m.segments[i].start_s, a.segments[i].start_s, 1e-9) << i;
    EXPECT_NEAR(m.segments[i].end_s, a.segments[i].end_s, 1e-9) << i;
  }
  EXPECT_NEAR(m.duration_s, 0.9, 1.0 / 16000);
  EXPECT_EQ(m.frames, 27u);  // round(0.9 s x 30 fps), as many as the natural video
  EXPECT_EQ(m.audio_source, "recording");
  // timing.csv beside the clip is that alignment too, and clip.json names it with its hash.
  const Segments written = read_segments(clip / "timing.csv");
  ASSERT_EQ(written.size(), a.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) EXPECT_NEAR(written[i].end_s, a.segments[i].end_s, 1e-9) << i;
  ASSERT_TRUE(m.timing);
  EXPECT_EQ(m.timing->talker, "natural");
  EXPECT_EQ(m.timing->recording_sha256, sha256_file(root / "rec" / "bin.mov"));
  EXPECT_EQ(m.timing->alignment_sha256, sha256_file(clip / "timing.csv"));
  EXPECT_NEAR(m.timing->confidence, a.word_confidence, 1e-12);

  // tracks.csv: one row per frame, frame k at k / fps.
  const CsvTable tracks = parse_csv(read_file(clip / "tracks.csv"), "tracks.csv");
  ASSERT_EQ(tracks.rows.size(), 27u);
  EXPECT_NEAR(tracks.number(tracks.rows.back(), "time_s"), 26.0 / kFps, 1e-9);
  // The lips close for /b/ where the recording has it: the lower lip is highest within one
  // frame of the aligned b segment.
  std::size_t highest = 0;
  for (std::size_t k = 1; k < tracks.rows.size(); ++k)
    if (tracks.number(tracks.rows[k], "lower_lip_raise") > tracks.number(tracks.rows[highest], "lower_lip_raise"))
      highest = k;
  ASSERT_EQ(a.segments[1].phoneme, *phoneme_from_arpabet("b"));
  EXPECT_GE(highest / kFps, a.segments[1].start_s - 1.0 / kFps);
  EXPECT_LE(highest / kFps, a.segments[1].end_s + 1.0 / kFps);

  // The MP4 as the runner decodes it: 27 frames at 30 fps = 0.9 s, and the recording's sound.
  const media::AudioFormat mono{22050, 1};
  const media::DecodedClip mp4 = media::decode_clip(clip / "clip.mp4", &mono);
  EXPECT_EQ(mp4.frames.size(), 27u);
  EXPECT_NEAR(mp4.video_duration_s(), 0.9, 1.0 / kFps);
  EXPECT_NEAR(static_cast<double>(mp4.audio_frames()) / 22050, 0.9, 1.0 / kFps);
  const std::vector<float> natural = media::decode_audio(root / "rec" / "bin.mov", mono);
  // Same sound: the loudness envelopes (10 ms windows) of the clip's AAC and the recording's PCM agree.
  auto envelope = [](const std::vector<float>& x) {
    std::vector<double> e;
    for (std::size_t i = 0; i + 220 <= x.size(); i += 220) {
      double s = 0;
      for (std::size_t k = i; k < i + 220; ++k) s += double(x[k]) * x[k];
      e.push_back(std::sqrt(s / 220));
    }
    return e;
  };
  const auto e1 = envelope(mp4.audio), e2 = envelope(natural);
  const std::size_t n = std::min(e1.size(), e2.size());
  ASSERT_GT(n, 80u);
  double num = 0, d1 = 0, d2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    num += e1[i] * e2[i];
    d1 += e1[i] * e1[i];
    d2 += e2[i] * e2[i];
  }
  EXPECT_GT(num / std::sqrt(d1 * d2), 0.95);

  // The manifest records the timing source; the natural set's row is that recording.
  const StimulusManifest syn = StimulusManifest::load(root / "syn");
  const StimulusManifest nat = StimulusManifest::load(root / "natural");
  const ManifestEntry* e = syn.find("bin", "syn");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->timing_talker, "natural");
  EXPECT_EQ(e->timing_set, fs::path("../natural"));
  EXPECT_EQ(e->timing_recording_sha256, nat.find("bin", "natural")->sha256);
  EXPECT_EQ(e->timing_alignment_sha256, sha256_file(clip / "timing.csv"));
  EXPECT_EQ(e->frames, 27);
  const std::vector<StimulusManifest> sets = {nat, syn};
  const std::vector<std::pair<std::string, std::string>> needed = {{"bin", "syn"}, {"bin", "natural"}};
  EXPECT_TRUE(verify_stimuli(sets, needed).empty());

  // The same command again keeps the clip.
  EXPECT_EQ(timed_set({"bin"}).reused, 1u);
}

TEST_F(TimedSet, WithoutAudioFromTheClipIsSilentAndStillTimed) {
  record("fin", "fin", 1.1);
  natural_set({"fin"});
  timed_set({"fin"}, false);
  const render::ClipMetadata m = render::read_clip_metadata(root / "syn" / "fin" / "clip.json");
  EXPECT_EQ(m.audio_source, "silence");
  EXPECT_NEAR(m.duration_s, 1.1, 1.0 / 16000);
  EXPECT_EQ(m.frames, 33u);
  const media::AudioFormat mono{22050, 1};
  const media::DecodedClip mp4 = media::decode_clip(root / "syn" / "fin" / "clip.mp4", &mono);
  float peak = 0;
  for (float x : mp4.audio) peak = std::max(peak, std::abs(x));
  EXPECT_LT(peak, 1e-3f);
}

TEST_F(TimedSet, RefusesAMissingSetAMissingWordAndALowConfidenceNamingEachAndWritesNothing) {
  // No natural set at all.
  const std::string no_set = test::error_of<InputError>([&] { timed_set({"bin"}); });
  EXPECT_NE(no_set.find((root / "natural").string()), std::string::npos) << no_set;
  EXPECT_NE(no_set.find("does not exist"), std::string::npos) << no_set;

  // A word without a recording: named with the folder.
  record("bin", "bin", 0.9);
  record("bad", "shoe", 0.9);  // a recording of "bad" filed as "shoe": the wrong word
  natural_set({"bin", "shoe"});
  const std::string missing = test::error_of<InputError>([&] { timed_set({"bin", "moon"}); });
  EXPECT_NE(missing.find("no recording of 'moon' in the natural set " + (root / "natural").string()),
            std::string::npos) << missing;
  EXPECT_FALSE(fs::exists(root / "syn"));

  // The wrong word aligns with a low confidence: refused, naming the word and its confidence.
  const std::string low = test::error_of<InputError>([&] { timed_set({"bin", "shoe"}); });
  EXPECT_NE(low.find("'shoe': alignment of"), std::string::npos) << low;
  EXPECT_NE(low.find("refused (low_confidence, confidence 0."), std::string::npos) << low;
  EXPECT_THROW(timed_set({"bin", "shoe"}), LowTimingConfidenceError);
  EXPECT_EQ(low.find("'bin'"), std::string::npos) << low;
  EXPECT_FALSE(fs::exists(root / "syn"));

  // A recording changed after the natural set was made.
  record("bin", "bin", 1.0);
  const std::string changed = test::error_of<InputError>([&] { timed_set({"bin"}); });
  EXPECT_NE(changed.find("the recording changed after the natural set was made"), std::string::npos) << changed;
  EXPECT_FALSE(fs::exists(root / "syn"));
}

TEST_F(TimedSet, PreflightRefusesATamperedTimingHashNamingClipFieldAndBothHashes) {
  record("bin", "bin", 0.9);
  natural_set({"bin"});
  timed_set({"bin"});
  StimulusManifest syn = StimulusManifest::load(root / "syn");
  ManifestEntry e = *syn.find("bin", "syn");
  const std::string recorded = e.timing_recording_sha256;
  e.timing_recording_sha256 = std::string(64, 'a');
  syn.add(e);
  syn.save();
  const std::vector<StimulusManifest> sets = {StimulusManifest::load(root / "natural"),
                                              StimulusManifest::load(root / "syn")};
  const std::vector<std::pair<std::string, std::string>> needed = {{"bin", "syn"}, {"bin", "natural"}};
  const auto problems = verify_stimuli(sets, needed);
  ASSERT_EQ(problems.size(), 1u);
  const std::string p = problems[0].to_string();
  EXPECT_NE(p.find((root / "syn" / "bin" / "clip.mp4").string()), std::string::npos) << p;
  EXPECT_NE(p.find("'timing_recording_sha256' is " + std::string(64, 'a')), std::string::npos) << p;
  EXPECT_NE(p.find("sha256 " + recorded), std::string::npos) << p;
}

}  // namespace
}  // namespace vl
