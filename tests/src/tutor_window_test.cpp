// `visemelab tutor`'s window under Xvfb, driven as a user would (xdotool keys), its pictures
// judged on screenshots of the window (ImageMagick's import), its timing on the events it prints:
//   - top view at /t/: yellow contact pixels; at /aa/: none;
//   - the transparent front view at /th/: the tongue (pink-red) shows between the incisors, where
//     at /m/ (the tongue behind closed teeth) it does not;
//   - the side cut at /k/: the contact (yellow) on the back of the palate, the dorsum's; at /aa/
//     none;
//   - a word at speed 1 (Space) lasts its duration, and at 1/4 (keys 4 then Space) four times
//     the word's duration, within a frame;
//   - with audio (a JACK dummy server), the word at 1/4 sounds its speech time-stretched by 4:
//     starting with the frames' schedule and lasting four times the word.
// Each screenshot is written to the test's folder to be looked at.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "visemelab/render/image.hpp"
#include "visemelab/test/desktop.hpp"
#include "visemelab/test/process.hpp"

namespace vl::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kCli = VISEMELAB_CLI;

class TutorWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fresh_dir(std::string("tutor_window_") + info->name());
    display_ = std::make_unique<VirtualDisplay>();
  }

  /// Starts the tutor with `args`, waits for its first picture, and returns the screenshot of
  /// the window (and the "shown" event in `shown`).
  render::Image show(const std::vector<std::string>& args, const std::string& name, json* shown = nullptr) {
    std::vector<std::string> argv = {kCli, "tutor", "--no-audio", "--events", "-", "--window", "1200x700", "--size", "320x240"};
    argv.insert(argv.end(), args.begin(), args.end());
    Process tutor(argv, {{"DISPLAY", display_->name()}}, /*capture_stdout=*/true, dir_ / (name + ".stderr"));
    EventFollower ev(tutor);
    ev.wait_for("tutor_ready", 60);
    const json s = ev.wait_for("shown", 30);
    if (shown) *shown = s;
    Typist kb(display_->name(), "visemelab tutor");
    std::this_thread::sleep_for(std::chrono::milliseconds(400));  // the picture presented
    const fs::path png = dir_ / (name + ".png");
    screenshot(display_->name(), kb.window_id(), png);
    kb.key("Escape");
    EXPECT_EQ(tutor.wait(10), 0) << name;
    return render::read_png(png);
  }

  /// Pixels matching `is` inside the picture's box (fractions of the first view: the picture
  /// starts right of the 420 px panel, 8 px down, each view 320x240).
  template <typename F>
  static int count_in_view(const render::Image& shot, F is, float x0 = 0, float y0 = 0, float x1 = 1, float y1 = 1) {
    const int left = 420 + 8, top = 8, w = 320, h = 240;
    int n = 0;
    for (int y = top + int(y0 * h); y < top + int(y1 * h) && y < shot.height_px; ++y)
      for (int x = left + int(x0 * w); x < left + int(x1 * w) && x < shot.width_px; ++x) n += is(shot.pixel(x, y));
    return n;
  }
  static bool yellow(const std::uint8_t* p) { return p[0] > 200 && p[1] > 170 && p[2] < 60; }
  static bool pink_red(const std::uint8_t* p) { return p[0] > 120 && p[0] > p[1] + 50 && p[0] > p[2] + 40; }

  /// Chooses the speed (a key, unless it is "") and plays the word (Space); returns the
  /// playback_start and playback_end events.
  static std::pair<json, json> play(Typist& kb, EventFollower& ev, const std::string& speed_key, double speed) {
    if (!speed_key.empty()) {
      kb.key(speed_key);
      ev.wait_for("shown", 30, [&](const json& j) { return j["speed"] == speed; });
    }
    kb.key("space");
    const json start = ev.wait_for("playback_start", 30);
    return {start, ev.wait_for("playback_end", 60)};
  }

  fs::path dir_;
  std::unique_ptr<VirtualDisplay> display_;
};

TEST_F(TutorWindow, TopViewShowsContactAtTAndNoneAtAa) {
  json shown;
  const render::Image t = show({"--phoneme", "t", "--views", "top", "--no-lips"}, "top-t", &shown);
  EXPECT_EQ(shown["views"], json::array({"top"}));
  const render::Image aa = show({"--phoneme", "aa", "--views", "top", "--no-lips"}, "top-aa");
  const int at_t = count_in_view(t, yellow), at_aa = count_in_view(aa, yellow);
  std::printf("top view in the window: yellow pixels /t/ %d, /aa/ %d\n", at_t, at_aa);
  EXPECT_GT(at_t, 1500);
  EXPECT_EQ(at_aa, 0);
}

TEST_F(TutorWindow, TransparentFrontViewShowsTheTongueBetweenTheIncisorsAtTh) {
  const render::Image th = show({"--phoneme", "th", "--views", "front", "--no-lips"}, "front-th");
  const render::Image m = show({"--phoneme", "m", "--views", "front", "--no-lips"}, "front-m");
  // The mouth region: the middle fifth of the view across, around the incisors' meeting.
  const int at_th = count_in_view(th, pink_red, 0.4f, 0.3f, 0.6f, 0.6f);
  const int at_m = count_in_view(m, pink_red, 0.4f, 0.3f, 0.6f, 0.6f);
  std::printf("front view, pink-red (tongue) pixels between the incisors: /th/ %d, /m/ %d\n", at_th, at_m);
  EXPECT_GT(at_th, at_m + 300);
}

TEST_F(TutorWindow, SideCutShowsTheDorsumAgainstTheBackOfThePalateAtK) {
  const render::Image k = show({"--phoneme", "k", "--views", "side-cut", "--no-lips"}, "side-cut-k");
  const render::Image aa = show({"--phoneme", "aa", "--views", "side-cut", "--no-lips"}, "side-cut-aa");
  // In the side cut the lips are on the left and the pharynx on the right: the back of the
  // palate is right of the view's middle.
  const int back = count_in_view(k, yellow, 0.45f, 0.0f, 1.0f, 1.0f), front = count_in_view(k, yellow, 0.0f, 0.0f, 0.45f, 1.0f);
  std::printf("side cut at /k/: contact pixels front %d, back %d; at /aa/ %d\n", front, back, count_in_view(aa, yellow));
  EXPECT_GT(back, 40);
  EXPECT_LT(front, back / 5);
  EXPECT_EQ(count_in_view(aa, yellow), 0);
}

// The word field as a therapist uses it: click into it, replace the word, Return. A word outside
// the lexicon is refused in the window (its message shown, the lesson kept), and the next one loads.
TEST_F(TutorWindow, ATypedWordIsLoadedAndOneOutsideTheLexiconRefused) {
  Process tutor({kCli, "tutor", "--no-audio", "--events", "-", "--window", "1200x700", "--size", "320x240", "--word", "tie"},
                {{"DISPLAY", display_->name()}}, /*capture_stdout=*/true, dir_ / "typing.stderr");
  EventFollower ev(tutor);
  ev.wait_for("tutor_ready", 60);
  const json first = ev.wait_for("shown", 30);
  EXPECT_EQ(first["label"], "tie: /sil/");
  ASSERT_TRUE(first.contains("word_field"));
  const int x = int(first["word_field"][0]) + int(first["word_field"][2]) / 2, y = int(first["word_field"][1]) + int(first["word_field"][3]) / 2;
  Typist kb(display_->name(), "visemelab tutor");
  auto replace_word = [&](const std::string& word) {
    kb.click(x, y);
    kb.press("ctrl+a");
    kb.type(word);
    kb.press("Return");
  };
  replace_word("qzxv");
  const json refused = ev.wait_for("word_refused", 30);
  EXPECT_EQ(refused["entry"], "qzxv");
  EXPECT_NE(refused["message"].get<std::string>().find("qzxv"), std::string::npos) << refused.dump();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  screenshot(display_->name(), kb.window_id(), dir_ / "word-refused.png");
  replace_word("sash");
  const json loaded = ev.wait_for("word_loaded", 30);
  EXPECT_EQ(loaded["word"], "sash");
  ev.wait_for("shown", 30, [](const json& j) { return j["label"].get<std::string>().rfind("sash: ", 0) == 0; });
  // Typing in the field is not a shortcut: the space and the digits typed there did not play or
  // change the speed; Space outside it plays the new word.
  EXPECT_TRUE(ev.of_type("playback_start").empty());
  kb.click(700, 650);  // the picture, off the field
  kb.key("space");
  EXPECT_EQ(ev.wait_for("playback_start", 30)["word"], "sash");
  ev.wait_for("playback_end", 60);
  kb.key("Escape");
  ASSERT_EQ(tutor.wait(10), 0);
}

TEST_F(TutorWindow, AQuarterSpeedWordLastsFourTimesItsDurationWithinAFrame) {
  Process tutor({kCli, "tutor", "--no-audio", "--events", "-", "--window", "1200x700", "--size", "320x240", "--word", "tie"},
                {{"DISPLAY", display_->name()}}, /*capture_stdout=*/true, dir_ / "word.stderr");
  EventFollower ev(tutor);
  ev.wait_for("tutor_ready", 60);
  const json first = ev.wait_for("shown", 30);
  Typist kb(display_->name(), "visemelab tutor");
  EXPECT_EQ(first["speed"], 1.0);
  const json normal = play(kb, ev, "", 1.0).second;
  const json quarter = play(kb, ev, "4", 0.25).second;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  screenshot(display_->name(), kb.window_id(), dir_ / "word-tie.png");
  kb.key("Escape");
  ASSERT_EQ(tutor.wait(10), 0);
  const double word_s = normal["word_duration_s"].get<double>();
  const double frame_s = 1.0 / 30;
  std::printf("tie: %s frames in %.3f s at speed 1 (expected %.3f s); %s frames in %.3f s at 1/4 (expected %.3f s)\n",
              normal["frames"].dump().c_str(), normal["duration_s"].get<double>(), normal["expected_s"].get<double>(),
              quarter["frames"].dump().c_str(), quarter["duration_s"].get<double>(), quarter["expected_s"].get<double>());
  // The schedule kept to within a frame (frame k is due k / fps after the start; the end comes
  // after the last frame's 1 / fps; measured 0-11 ms late alone, up to 17 ms beside other tests
  // on two cores) ...
  EXPECT_NEAR(normal["duration_s"].get<double>(), normal["expected_s"].get<double>(), frame_s);
  EXPECT_NEAR(quarter["duration_s"].get<double>(), quarter["expected_s"].get<double>(), frame_s);
  // ... and that is the word's duration, and four times it, to within a frame: the lesson ends
  // when its last frame has had its 1 / fps, which rounds the word's duration up by less than a
  // frame; 15 ms more for the window's loop to notice (measured 5-15 ms on a loaded 2-core
  // machine: a picture takes 20-80 ms to draw, so the loop wakes for the end, not for a frame).
  EXPECT_NEAR(normal["duration_s"].get<double>(), word_s, frame_s + 0.015);
  EXPECT_NEAR(quarter["duration_s"].get<double>(), 4 * word_s, frame_s + 0.015) << "four times the clip's duration";
  EXPECT_GT(quarter["duration_s"].get<double>(), 4 * word_s) << "never shorter: every frame had its time";
  EXPECT_NEAR(quarter["frames"].get<double>(), 4.0 * (normal["frames"].get<double>() - 1) + 1, 4.0);
  EXPECT_GT(first["frames"].get<int>(), 10);
}

TEST_F(TutorWindow, AQuarterSpeedWordSoundsItsSpeechStretchedFourTimesInStepWithItsFrames) {
  // Through a JACK dummy server (real-time paced, no sound card): at 1/4 the speech is
  // time-stretched by 4 (media/time_stretch.hpp), so it plays, starts with the frames' schedule
  // and lasts as long as they do; the frame clock still keeps its schedule.
  JackDummy jack(dir_);
  Env env = jack.env();
  env["DISPLAY"] = display_->name();
  Process tutor({kCli, "tutor", "--audio-device", "jack", "--events", "-", "--window", "1200x700", "--size", "320x240", "--word",
                 "tie"},
                env, /*capture_stdout=*/true, dir_ / "word.stderr");
  EventFollower ev(tutor);
  ev.wait_for("tutor_ready", 60);
  ev.wait_for("shown", 30);
  Typist kb(display_->name(), "visemelab tutor");
  const auto [normal_start, normal] = play(kb, ev, "", 1.0);
  const auto [quarter_start, quarter] = play(kb, ev, "4", 0.25);
  kb.key("Escape");
  ASSERT_EQ(tutor.wait(10), 0);
  const double word_s = normal["word_duration_s"].get<double>();
  const double frame_s = 1.0 / 30;
  for (const auto& [start, end] : {std::pair{normal_start, normal}, std::pair{quarter_start, quarter}}) {
    std::printf("tie at %s: audio %s, starting %+.1f ms from the frames' schedule, lasting %.3f s (the word %.3f s x %g); "
                "frames %.3f s (expected %.3f s)\n",
                end["speed"].dump().c_str(), start["audio"].dump().c_str(), end.value("audio_start_offset_s", 0.0) * 1e3,
                end.value("audio_duration_s", 0.0), word_s, 1 / end["speed"].get<double>(), end["duration_s"].get<double>(),
                end["expected_s"].get<double>());
  }
  ASSERT_TRUE(normal_start["audio"].get<bool>());
  ASSERT_TRUE(quarter_start["audio"].get<bool>()) << "slowed playback is no longer silent";
  ASSERT_TRUE(quarter.contains("audio_duration_s")) << quarter.dump();
  EXPECT_TRUE(quarter["audio_complete"].get<bool>());
  // The sound lasts four times the word (the speech's length, which the word's segments end
  // at; unstretched it would last the word's 0.61 s), to within about a JACK period (1024
  // frames, 46 ms: the DAC times are estimated at callbacks; measured within 5 ms).
  EXPECT_NEAR(quarter["audio_duration_s"].get<double>(), 4 * word_s, 0.046) << quarter.dump();
  EXPECT_NEAR(normal["audio_duration_s"].get<double>(), word_s, 0.046) << normal.dump();
  // It starts with the frames' schedule, sample 0 with frame 0 (the stream starts at the exact
  // sample; measured 0.0 ms): a stretch done after the start was chosen would make it late.
  EXPECT_NEAR(quarter["audio_start_offset_s"].get<double>(), 0.0, 0.005) << quarter.dump();
  EXPECT_NEAR(normal["audio_start_offset_s"].get<double>(), 0.0, 0.005) << normal.dump();
  // And the frame clock, not the audio, still paces the frames: the schedule kept as without
  // audio, here to within a frame (the loop notices the end up to a picture's drawing late on
  // a loaded machine: measured 0-26 ms, with or without audio).
  EXPECT_NEAR(quarter["duration_s"].get<double>(), quarter["expected_s"].get<double>(), frame_s);
  EXPECT_GT(quarter["duration_s"].get<double>(), 4 * word_s) << "never shorter: every frame had its time";
}

}  // namespace
}  // namespace vl::test
