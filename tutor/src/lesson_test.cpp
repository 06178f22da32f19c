// Lessons (lesson.hpp): "sash" carries /s/'s instruction, then the vowel's (none), then /sh/'s;
// slowed to 1/4 it has four times the frames; the peaks are in their segments; the lesson clip
// decodes with FFmpeg to the lesson's frame count, with the speech at speed 1 and slowed (time-
// stretched: twice as long at 1/2, at the same level);
// a word outside the lexicon and a speed the tutor does not offer are refused by name.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"
#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/test/temp_dir.hpp"
#include "visemelab/tutor/lesson.hpp"

namespace vl::tutor {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(ParameterSet::bundled_path("baseline"));
  return set;
}
const InternalVisemes& visemes() {
  static const InternalVisemes v = InternalVisemes::load(InternalVisemes::bundled_path());
  return v;
}

TEST(Lesson, SashCarriesEachSegmentsInstructionInTurn) {
  const Lesson l = Lesson::of_word("Sash", baseline(), visemes(), {});
  EXPECT_EQ(l.word(), "sash");
  std::string order;
  const InternalViseme* last = reinterpret_cast<const InternalViseme*>(1);
  for (std::size_t k = 0; k < l.frames(); ++k) {
    const InternalViseme* v = l.viseme_at(k);
    if (v == last) continue;
    last = v;
    order += (v ? v->name : std::string("-")) + ";";
  }
  EXPECT_EQ(order, "-;alveolar fricative;-;postalveolar fricative;-;") << "silence, /s/, the vowel, /sh/, silence";
  std::size_t s_frame = 0;
  while (l.viseme_at(s_frame) == nullptr) ++s_frame;
  EXPECT_NE(l.caption(s_frame).find("sash: /s/, alveolar fricative. Point the tip"), std::string::npos) << l.caption(s_frame);
  EXPECT_EQ(l.caption(0), "sash");
  // The views: /s/'s and /sh/'s preferred (the side cut) and their second (top), with the lips
  // (/sh/ rounds them).
  ASSERT_EQ(l.views().size(), 2u);
  EXPECT_EQ(l.views()[0].view, TutorView::SideCut);
  EXPECT_EQ(l.views()[1].view, TutorView::Top);
  EXPECT_TRUE(l.views()[0].lips);
  // One peak per segment, inside it.
  ASSERT_EQ(l.peak_frames().size(), l.segments().size());
  for (std::size_t i = 1; i + 1 < l.segments().size(); ++i) EXPECT_EQ(l.segment_at(l.peak_frames()[i]), i) << i;
}

TEST(Lesson, AQuarterSpeedLessonHasFourTimesTheFrames) {
  LessonOptions quarter;
  quarter.speed = 0.25;
  const Lesson normal = Lesson::of_word("sit", baseline(), visemes(), {});
  const Lesson slow = Lesson::of_word("sit", baseline(), visemes(), quarter);
  const double end_s = normal.segments().back().end_s;
  EXPECT_EQ(normal.frames(), static_cast<std::size_t>(std::floor(end_s * 30 + 1e-9)) + 1);
  EXPECT_EQ(slow.frames(), static_cast<std::size_t>(std::floor(end_s * 120 + 1e-9)) + 1);
  EXPECT_DOUBLE_EQ(slow.time_s(4), normal.time_s(1));
  // The same movement, sampled four times as densely.
  for (std::size_t k = 0; k < normal.frames(); ++k) {
    const auto a = normal.values(k), b = slow.values(4 * k);
    for (std::size_t j = 0; j < a.size(); ++j) EXPECT_DOUBLE_EQ(a[j], b[j]);
  }
}

TEST(Lesson, TheClipDecodesToItsFramesWithTheSpeechAtSpeedOne) {
  ::unsetenv("DISPLAY");
  render::OffscreenContext gl;
  SceneOptions so;
  so.view_width_px = 240;
  so.view_height_px = 180;
  Scene scene(baseline(), so);
  const test::TempDir dir("tutor_lesson_clip");
  LessonOptions half;
  half.speed = 0.5;
  const Lesson normal = Lesson::of_word("tie", baseline(), visemes(), {});
  const Lesson slow = Lesson::of_word("tie", baseline(), visemes(), half);
  EXPECT_EQ(write_lesson_clip(scene, normal, dir / "tie.mp4"), normal.frames());
  EXPECT_EQ(write_lesson_clip(scene, slow, dir / "tie-half.mp4"), slow.frames());
  const media::AudioFormat mono{22050, 1};
  const media::DecodedClip a = media::decode_clip(dir / "tie.mp4", &mono);
  const media::DecodedClip b = media::decode_clip(dir / "tie-half.mp4", &mono);
  // Slowed, the speech time-stretched by 2: twice as long (to within an AAC frame, 1024 samples),
  // at its level (RMS over the clip: the silences are stretched too).
  auto rms = [](const std::vector<float>& x) {
    double s = 0;
    for (const float v : x) s += double(v) * v;
    return std::sqrt(s / double(std::max<std::size_t>(x.size(), 1)));
  };
  std::printf("tie: sound %.3f s, RMS %.4f at speed 1; %.3f s, RMS %.4f at 1/2\n", a.audio_source_duration_s, rms(a.audio),
              b.audio_source_duration_s, rms(b.audio));
  // (The decoded sound is longer than the speech by the AAC encoder's padding, under a frame:
  // measured +40 ms at speed 1, +34 ms at 1/2.)
  EXPECT_NEAR(b.audio_source_duration_s, 2 * normal.speech().audio_duration_s(), 0.046);
  EXPECT_NEAR(a.audio_source_duration_s, normal.speech().audio_duration_s(), 0.046);
  EXPECT_NEAR(rms(b.audio), rms(a.audio), 0.3 * rms(a.audio));
  EXPECT_EQ(a.frames.size(), normal.frames());
  EXPECT_EQ(b.frames.size(), slow.frames());
  EXPECT_EQ(a.width, 2 * 240 + 8);
  EXPECT_EQ(a.height, 180 + 84);
  EXPECT_EQ(a.audio_codec, "aac");
  EXPECT_GT(a.audio.size(), 10000u) << "the speech";
  // The caption band: white text on black below the views, in the frame of /t/'s peak.
  const std::vector<std::uint8_t>& f = a.frames[normal.peak_frames()[1]];
  int white = 0;
  for (int y = 180; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) white += f[(static_cast<std::size_t>(y) * a.width + x) * 3] > 200;
  EXPECT_GT(white, 200) << "the instruction for /t/";
}

TEST(Lesson, BadInputIsRefusedByName) {
  try {
    Lesson::of_word("xqzv", baseline(), visemes(), {});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("xqzv"), std::string::npos) << e.what();
  }
  LessonOptions o;
  o.speed = 0.3;
  try {
    o.validate();
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "speed");
  }
}

}  // namespace
}  // namespace vl::tutor
