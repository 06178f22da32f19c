// time_stretch against what a listener would check: a stretched sine lasts factor times as long
// and keeps its pitch (Goertzel's power peak over 300-600 Hz) and its level (RMS); a tone burst
// between silences starts and stops factor times later; espeak-ng's words stretched by 2, 4, 8
// last factor times as long, with the voice's pitch (autocorrelation F0 in the vowel) kept and
// the vowel where the slowed frames show it.
#include "visemelab/media/time_stretch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "visemelab/common/error.hpp"
#include "visemelab/speech/speech.hpp"
#include "visemelab/test/error_of.hpp"

namespace vl::media {
namespace {

std::vector<float> sine(double hz, double seconds, int rate_hz, int channels = 1, float amplitude = 0.5f) {
  const auto frames = static_cast<std::size_t>(std::llround(seconds * rate_hz));
  std::vector<float> out(frames * static_cast<std::size_t>(channels));
  for (std::size_t f = 0; f < frames; ++f)
    for (int c = 0; c < channels; ++c)
      out[f * channels + c] = amplitude * static_cast<float>(std::sin(2 * std::numbers::pi * hz * static_cast<double>(f) / rate_hz));
  return out;
}

/// One channel of [from_s, to_s).
std::vector<double> span_of(const std::vector<float>& pcm, int rate_hz, int channels, double from_s, double to_s, int channel = 0) {
  std::vector<double> out;
  const auto a = static_cast<std::size_t>(from_s * rate_hz), b = static_cast<std::size_t>(to_s * rate_hz);
  for (std::size_t f = a; f < b && f * channels < pcm.size(); ++f) out.push_back(pcm[f * channels + channel]);
  return out;
}

double rms(const std::vector<double>& x) {
  double s = 0;
  for (const double v : x) s += v * v;
  return x.empty() ? 0.0 : std::sqrt(s / static_cast<double>(x.size()));
}

/// Goertzel's power of `x` at `hz` (one DFT bin at any frequency).
double goertzel_power(const std::vector<double>& x, double hz, int rate_hz) {
  const double w = 2 * std::numbers::pi * hz / rate_hz, coeff = 2 * std::cos(w);
  double s1 = 0, s2 = 0;
  for (const double v : x) {
    const double s0 = v + coeff * s1 - s2;
    s2 = s1;
    s1 = s0;
  }
  return s1 * s1 + s2 * s2 - coeff * s1 * s2;
}

/// The frequency of most power from lo_hz to hi_hz, in 0.5 Hz steps (a Hann window first, so a
/// span that is not a whole number of periods does not spread the peak).
double dominant_hz(std::vector<double> x, int rate_hz, double lo_hz, double hi_hz) {
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] *= 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(i) / (n - 1));
  double best_hz = lo_hz, best = -1;
  for (double hz = lo_hz; hz <= hi_hz; hz += 0.5) {
    const double p = goertzel_power(x, hz, rate_hz);
    if (p > best) best = p, best_hz = hz;
  }
  return best_hz;
}

/// The voice's F0 by autocorrelation over 80-400 Hz (the lag of the highest normalised peak).
double f0_hz(const std::vector<double>& x, int rate_hz) {
  const int lo = rate_hz / 400, hi = rate_hz / 80;
  double best = -1;
  int best_lag = lo;
  for (int lag = lo; lag <= hi; ++lag) {
    double r = 0, e0 = 0, e1 = 0;
    for (std::size_t i = 0; i + lag < x.size(); ++i) {
      r += x[i] * x[i + lag];
      e0 += x[i] * x[i];
      e1 += x[i + lag] * x[i + lag];
    }
    const double c = r / std::sqrt(e0 * e1 + 1e-30);
    if (c > best) best = c, best_lag = lag;
  }
  return static_cast<double>(rate_hz) / best_lag;
}

/// The first and last 5 ms window whose RMS is above `threshold` (seconds; -1 if none).
std::pair<double, double> loud_between_s(const std::vector<float>& pcm, int rate_hz, double threshold) {
  const std::size_t w = static_cast<std::size_t>(rate_hz) / 200;
  double first = -1, last = -1;
  for (std::size_t a = 0; a + w <= pcm.size(); a += w) {
    double s = 0;
    for (std::size_t i = a; i < a + w; ++i) s += pcm[i] * pcm[i];
    if (std::sqrt(s / static_cast<double>(w)) > threshold) {
      if (first < 0) first = static_cast<double>(a) / rate_hz;
      last = static_cast<double>(a + w) / rate_hz;
    }
  }
  return {first, last};
}

TEST(TimeStretch, ASineStretchedByFourLastsFourTimesAsLongAtItsPitchAndLevel) {
  const int rate = 22050;
  const std::vector<float> in = sine(440.0, 0.5, rate);
  const std::vector<float> out = time_stretch(in, {.factor = 4.0, .sample_rate_hz = rate});
  // 0.5 s x 4 = 2.0 s: exactly 44100 frames (the function's contract; Rubber Band's offline
  // mode delivers it, the function trims or pads only if it does not).
  EXPECT_EQ(out.size(), 44100u);
  // Pitch and level over the middle second (0.5-1.5 s): the ends carry the stretcher's ramps.
  const std::vector<double> in_mid = span_of(in, rate, 1, 0.1, 0.4), out_mid = span_of(out, rate, 1, 0.5, 1.5);
  const double hz = dominant_hz(out_mid, rate, 300, 600);
  const double level = rms(out_mid) / rms(in_mid);
  std::printf("sine 440 Hz x4: %zu frames, dominant %.1f Hz, RMS %.3f of the input's\n", out.size(), hz, level);
  EXPECT_NEAR(hz, 440.0, 440.0 * 0.02);
  EXPECT_NEAR(level, 1.0, 0.3);
}

TEST(TimeStretch, EachSpeedOfTheTutorKeepsTheSinesPitchInStereoAt48kHz) {
  // The device format (interleaved stereo at 48 kHz) and the tutor's factors 2, 4, 8, and 0.5 (faster).
  const int rate = 48000;
  const std::vector<float> in = sine(440.0, 0.5, rate, 2);
  for (const double factor : {0.5, 2.0, 4.0, 8.0}) {
    const std::vector<float> out = time_stretch(in, {.factor = factor, .sample_rate_hz = rate, .channels = 2});
    const double out_s = static_cast<double>(out.size() / 2) / rate;
    ASSERT_EQ(out.size(), 2 * static_cast<std::size_t>(std::llround(24000 * factor))) << factor;
    const double mid_s = out_s / 2;
    for (int channel = 0; channel < 2; ++channel) {
      const std::vector<double> mid = span_of(out, rate, 2, mid_s - 0.1, mid_s + 0.1, channel);
      const double hz = dominant_hz(mid, rate, 300, 600);
      const double level = rms(mid) / rms(span_of(in, rate, 2, 0.1, 0.4, channel));
      std::printf("sine 440 Hz x%.1f (stereo, channel %d): %.3f s, dominant %.1f Hz, RMS %.3f of the input's\n", factor, channel,
                  out_s, hz, level);
      EXPECT_NEAR(hz, 440.0, 440.0 * 0.02) << factor;
      EXPECT_NEAR(level, 1.0, 0.3) << factor;
    }
  }
}

TEST(TimeStretch, AToneBurstStartsAndEndsFactorTimesLater) {
  // 0.25 s silence, 0.25 s of 440 Hz, 0.25 s silence: stretched by 4 the tone sounds from 1.0 s
  // to 2.0 s. This is what keeps the sound with the slowed frames (frame k of the tutor's slowed
  // lesson shows utterance time k / fps x speed).
  const int rate = 22050;
  std::vector<float> in(static_cast<std::size_t>(0.75 * rate), 0.0f);
  const std::vector<float> tone = sine(440.0, 0.25, rate);
  std::copy(tone.begin(), tone.end(), in.begin() + static_cast<std::ptrdiff_t>(0.25 * rate));
  for (const double factor : {2.0, 4.0, 8.0}) {
    const std::vector<float> out = time_stretch(in, {.factor = factor, .sample_rate_hz = rate});
    const auto [on_s, off_s] = loud_between_s(out, rate, 0.5 * 0.707 / 4);  // 12 dB below the tone's RMS
    std::printf("tone burst x%.0f: sounds %.3f-%.3f s (expected %.3f-%.3f s)\n", factor, on_s, off_s, 0.25 * factor, 0.5 * factor);
    // Within 2.5 frames at 30 fps of the slowed lesson's schedule (84 ms: Rubber Band's
    // analysis window and its onset ramps spread an edge by a few tens of ms).
    EXPECT_NEAR(on_s, 0.25 * factor, 0.084) << factor;
    EXPECT_NEAR(off_s, 0.5 * factor, 0.084) << factor;
  }
}

TEST(TimeStretch, FactorOneReturnsTheInputAndNoInputGivesNoOutput) {
  const std::vector<float> in = sine(440.0, 0.1, 22050);
  EXPECT_EQ(time_stretch(in, {.factor = 1.0, .sample_rate_hz = 22050}), in);
  EXPECT_TRUE(time_stretch(std::span<const float>{}, {.factor = 4.0, .sample_rate_hz = 22050}).empty());
}

TEST(TimeStretch, SixteenBitPcmIsStretchedAsFloatAndClippedToItsRange) {
  // A full-scale 16-bit sine: the float path's result, rounded, and never wrapped around.
  const int rate = 22050;
  const std::vector<float> f = sine(440.0, 0.3, rate, 1, 32767.0f / 32768.0f);
  std::vector<std::int16_t> pcm(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) pcm[i] = static_cast<std::int16_t>(std::lround(f[i] * 32768.0f));
  const TimeStretchOptions o{.factor = 2.0, .sample_rate_hz = rate};
  const std::vector<std::int16_t> out = time_stretch(pcm, o);
  std::vector<float> as_float(pcm.size());
  for (std::size_t i = 0; i < pcm.size(); ++i) as_float[i] = static_cast<float>(pcm[i]) / 32768.0f;
  const std::vector<float> reference = time_stretch(as_float, o);
  ASSERT_EQ(out.size(), reference.size());
  ASSERT_EQ(out.size(), 13230u);  // 0.3 s x 2 at 22050 Hz
  long worst = 0;
  int peak = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const long expected = std::lround(std::clamp(reference[i] * 32768.0f, -32768.0f, 32767.0f));
    worst = std::max(worst, std::abs(expected - out[i]));
    peak = std::max(peak, std::abs(static_cast<int>(out[i])));
  }
  std::printf("16-bit full-scale sine x2: peak %d, largest difference from the float path %ld\n", peak, worst);
  EXPECT_EQ(worst, 0);
  EXPECT_GT(peak, 25000) << "the level kept";
  EXPECT_EQ(time_stretch(pcm, {.factor = 1.0, .sample_rate_hz = rate}), pcm);
}

TEST(TimeStretch, BadOptionsAreRefusedNamingTheField) {
  const std::vector<float> in = sine(440.0, 0.1, 22050);
  auto refusal = [&](TimeStretchOptions o, std::span<const float> pcm) {
    return test::option_error([&] { time_stretch(pcm, o); });
  };
  EXPECT_EQ(refusal({.factor = 0.0, .sample_rate_hz = 22050}, in), "factor: must be in (0, 16], got 0");
  EXPECT_EQ(refusal({.factor = -2.0, .sample_rate_hz = 22050}, in), "factor: must be in (0, 16], got -2");
  EXPECT_EQ(refusal({.factor = 17.0, .sample_rate_hz = 22050}, in), "factor: must be in (0, 16], got 17");
  EXPECT_EQ(refusal({.factor = std::nan(""), .sample_rate_hz = 22050}, in).substr(0, 27), "factor: must be in (0, 16],");
  EXPECT_EQ(refusal({.factor = 16.0, .sample_rate_hz = 0}, in), "sample_rate_hz: must be 8000 to 192000 Hz, got 0");
  EXPECT_EQ(refusal({.factor = 2.0, .sample_rate_hz = 22050, .channels = 0}, in), "channels: must be 1 to 8, got 0");
  const std::vector<float> odd(3, 0.0f);
  EXPECT_EQ(refusal({.factor = 2.0, .sample_rate_hz = 22050, .channels = 2}, odd),
            "pcm: 3 samples is not a whole number of 2-channel frames");
}

TEST(TimeStretch, EspeakWordsLastFactorTimesAsLongWithTheVoicesPitchKept) {
  // The tutor's own speech (synthesize_word, 22050 Hz mono 16-bit), as the window stretches it.
  for (const char* word : {"tie", "stew", "sash"}) {
    const Speech s = synthesize_word(word, &Lexicon::bundled());
    std::vector<float> pcm(s.samples.size());
    for (std::size_t i = 0; i < pcm.size(); ++i) pcm[i] = static_cast<float>(s.samples[i]) / 32768.0f;
    // The vowel's middle 40 ms: its F0 before and, factor times later, after.
    double vowel_mid_s = -1;
    for (const TimedPhoneme& p : s.phonemes)
      if (is_vowel(p.phoneme)) vowel_mid_s = (p.start_s + p.end_s) / 2;
    ASSERT_GT(vowel_mid_s, 0) << word;
    const int rate = s.sample_rate_hz;
    const double f0_in = f0_hz(span_of(pcm, rate, 1, vowel_mid_s - 0.02, vowel_mid_s + 0.02), rate);
    const auto [on_in, off_in] = loud_between_s(pcm, rate, 0.02);
    for (const double factor : {2.0, 4.0, 8.0}) {
      // The 16-bit path, as the tutor stretches Speech::samples.
      const std::vector<std::int16_t> out16 = time_stretch(s.samples, {.factor = factor, .sample_rate_hz = rate});
      std::vector<float> out(out16.size());
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(out16[i]) / 32768.0f;
      const double f0_out =
          f0_hz(span_of(out, rate, 1, factor * vowel_mid_s - 0.02, factor * vowel_mid_s + 0.02), rate);
      const auto [on_out, off_out] = loud_between_s(out, rate, 0.02);
      std::printf("%s x%.0f: %zu -> %zu frames (%.3f -> %.3f s); F0 in the vowel %.1f -> %.1f Hz; "
                  "sounding %.3f-%.3f s -> %.3f-%.3f s\n",
                  word, factor, pcm.size(), out.size(), s.audio_duration_s(), static_cast<double>(out.size()) / rate, f0_in,
                  f0_out, on_in, off_in, on_out, off_out);
      // Length: factor x the original, to the frame (round(frames x factor)).
      EXPECT_EQ(out.size(), static_cast<std::size_t>(std::llround(static_cast<double>(pcm.size()) * factor))) << word;
      // The voice's pitch kept to 5 % (the F0 estimate's lag resolution at 120 Hz is 0.5 %).
      EXPECT_NEAR(f0_out, f0_in, 0.05 * f0_in) << word << " x" << factor;
      // The word sounds where the slowed frames show it: its loud part begins and ends factor
      // times later, to within 2.5 frames at 30 fps.
      EXPECT_NEAR(on_out, factor * on_in, 0.084) << word << " x" << factor;
      EXPECT_NEAR(off_out, factor * off_in, 0.084) << word << " x" << factor;
    }
  }
}

}  // namespace
}  // namespace vl::media
