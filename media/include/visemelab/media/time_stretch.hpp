// PCM time-stretched with its pitch kept: the speech tutor plays a word slowed to 1/2, 1/4 or
// 1/8 (seed section 9) with its speech lasting 2, 4 or 8 times as long, so the sound stays with
// the slowed frames instead of the tutor falling silent. Rubber Band's offline stretcher does
// the work (a phase vocoder with transient handling; a study pass over the whole input, then the
// processing pass, every output frame retrieved), so the output starts with the input (no
// latency to trim) and has the length asked for.
//
//   vl::media::TimeStretchOptions o{.factor = 4.0, .sample_rate_hz = 22050, .channels = 1};
//   std::vector<float> slow = vl::media::time_stretch(pcm, o);   // 4x the frames, same pitch
//   speech.samples = vl::media::time_stretch(speech.samples, {.factor = 2.0, .sample_rate_hz = speech.sample_rate_hz});
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace vl::media {

struct TimeStretchOptions {
  /// Output duration over input duration: 2, 4, 8 play 2, 4, 8 times slower (below 1: faster).
  /// In (0, 16].
  double factor = 1.0;
  /// Of the PCM; 8000 to 192000 Hz, the rates Rubber Band is made for.
  int sample_rate_hz = 0;
  /// Interleaved channels in the PCM, 1 to 8; stretched together, so they stay aligned.
  int channels = 1;
  /// Throws vl::OptionError naming the field ("factor: must be in (0, 16], got 0").
  void validate() const;
};

/// The interleaved float PCM `pcm` (options.channels samples a frame) stretched in time by
/// options.factor at the same pitch: exactly round(frames x factor) frames, frame k of the
/// output sounding what frame k / factor of the input did. Factor 1 returns the input as it is;
/// no input, no output. Throws vl::OptionError for bad options, and naming `pcm` when its size
/// is not a whole number of frames.
std::vector<float> time_stretch(std::span<const float> pcm, const TimeStretchOptions& options);

/// The same for 16-bit PCM (espeak-ng's speech, vl::Speech::samples): scaled to [-1, 1) and
/// back, rounded, and clipped to the 16-bit range (the stretcher may overshoot a full-scale peak).
std::vector<std::int16_t> time_stretch(std::span<const std::int16_t> pcm, const TimeStretchOptions& options);

}  // namespace vl::media
