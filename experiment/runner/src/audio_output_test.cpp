// Plays through a real-time device with no sound card: a private JACK dummy server behind the
// ALSA `jack` PCM, reached through PortAudio's ALSA host API (docs/formats.md).
#include "visemelab/runner/audio_output.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "harness.hpp"
#include "visemelab/common/error.hpp"

namespace vl::runner {
namespace {

// Tolerances, measured on the 2-core development machine while other builds ran (load 7-9),
// JACK dummy at 22050 Hz with 1024-frame periods, PortAudio buffer ~93 ms: over 9 runs without
// a stall the DAC span was within -4.0..+6.9 ms of the clip's audio duration and the fitted
// duration within -3.9..+1.9 ms; the wall clock from play_at() to the end of playback was
// the 0.15 s lead + the duration to within 7 ms. A run in which the machine starved the
// callbacks (a gap as long as the buffer) is reported by the report's own figures and not held
// to the tolerance (seen in ~2 of 30 runs).
constexpr double kFittedTolerance_s = 0.008;
constexpr double kRawTolerance_s = 0.015;
constexpr int kJackPeriod = 1024;
constexpr int kJackRate = 22050;

// A callback gap as long as the buffer (output latency, two periods here; undisturbed gaps are
// 46-70 ms) means the machine starved the audio thread or jackd itself: the machine, not the
// code, stretched that playback (seen: a 112 ms gap, +56 ms).
bool disturbed(const PlaybackReport& r, double latency_s) { return r.max_callback_gap_s > 0.9 * latency_s; }

TEST(RunnerAudioOutput, JackDummyDeliversEverySampleInRealTime) {
  const auto dir = test::fresh_dir("audio_jack");
  test::JackDummy jack(dir, kJackRate, kJackPeriod);
  for (const auto& [k, v] : jack.env()) setenv(k.c_str(), v.c_str(), 1);
  test::make_clip(dir / "tone.mp4", 1.5, 30, 160, 120, 330);

  auto out = AudioOutput::open("jack");
  ASSERT_NE(out, nullptr);
  EXPECT_NE(out->device_description().find("ALSA"), std::string::npos) << out->device_description();
  EXPECT_EQ(out->format().sample_rate_hz, kJackRate);
  const AudioFormat fmt = out->format();
  const DecodedClip clip = decode_clip(dir / "tone.mp4", &fmt);
  const double expected_s = static_cast<double>(clip.audio_frames()) / fmt.sample_rate_hz;
  ASSERT_GT(expected_s, 1.4);

  // The stream stays open between playbacks (one per feedback in a session).
  int measured = 0;
  for (int run = 0; run < 8 && measured < 3; ++run) {
    const TimePoint asked = now();
    const TimePoint start = after_seconds(asked, 0.15);
    out->play_at(clip.audio, start);
    const PlaybackReport r = out->wait_until_done(expected_s + 2.0);
    const double wall_s = seconds_between(asked, now());
    std::printf("audio run %d: expected %.4f s; fitted %.4f s (error %+.2f ms); DAC span %.4f s (error %+.2f ms); "
                "wall %.4f s; latency %.1f ms; %lu callbacks, longest gap %.1f ms, %lu underflows%s\n",
                run, expected_s, r.fitted_duration_s, (r.fitted_duration_s - expected_s) * 1e3, r.duration_s(),
                (r.duration_s() - expected_s) * 1e3, wall_s, out->output_latency_s() * 1e3, r.callbacks,
                r.max_callback_gap_s * 1e3, r.underflows, disturbed(r, out->output_latency_s()) ? " [stalled by the machine]" : "");
    EXPECT_TRUE(r.completed);
    EXPECT_EQ(r.frames_delivered, r.frames_scheduled);
    EXPECT_EQ(r.frames_scheduled, clip.audio_frames());
    EXPECT_FALSE(r.started_late);
    EXPECT_NEAR(seconds_between(start, r.first_sample_dac), 0.0, 1.0 / fmt.sample_rate_hz + 1e-6);
    // Real time, not "returns at once" like ALSA's null device: the wall clock agrees.
    EXPECT_GT(wall_s, 0.15 + expected_s - 0.01);
    if (disturbed(r, out->output_latency_s())) continue;
    ++measured;
    EXPECT_NEAR(r.fitted_duration_s, expected_s, kFittedTolerance_s);
    EXPECT_NEAR(r.duration_s(), expected_s, kRawTolerance_s);
    EXPECT_LT(wall_s, 0.15 + expected_s + 0.03);
  }
  EXPECT_GE(measured, 1) << "every run was stalled by the machine: no undisturbed measurement";
  out.reset();
}

TEST(RunnerAudioOutput, MissingDeviceIsRefusedWithTheWayOut) {
  try {
    AudioOutput::open("no-such-device-anywhere");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no-such-device-anywhere"), std::string::npos) << m;
    EXPECT_NE(m.find("--no-audio"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace vl::runner
