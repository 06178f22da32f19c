#include "visemelab/media/time_stretch.hpp"

#include <rubberband/RubberBandStretcher.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"

namespace vl::media {

void TimeStretchOptions::validate() const {
  if (!(factor > 0.0 && factor <= 16.0)) throw OptionError("factor", "must be in (0, 16], got " + format_number(factor));
  if (sample_rate_hz < 8000 || sample_rate_hz > 192000)
    throw OptionError("sample_rate_hz", "must be 8000 to 192000 Hz, got " + std::to_string(sample_rate_hz));
  if (channels < 1 || channels > 8) throw OptionError("channels", "must be 1 to 8, got " + std::to_string(channels));
}

std::vector<float> time_stretch(std::span<const float> pcm, const TimeStretchOptions& options) {
  options.validate();
  const auto channels = static_cast<std::size_t>(options.channels);
  if (pcm.size() % channels != 0)
    throw OptionError("pcm", std::to_string(pcm.size()) + " samples is not a whole number of " + std::to_string(channels) +
                                 "-channel frames");
  if (options.factor == 1.0 || pcm.empty()) return {pcm.begin(), pcm.end()};

  const std::size_t in_frames = pcm.size() / channels;
  const auto out_frames = static_cast<std::size_t>(std::llround(static_cast<double>(in_frames) * options.factor));

  // Offline: the study pass lets the stretcher spread the stretch over the whole input and know
  // its length (setExpectedInputDuration), so the output is aligned with the input and as long as
  // asked. The finer engine (R3), not R2: stretched by 8, R2 smeared a tone burst (and
  // espeak's words) about 0.8 s before its onset and after its end, where R3 keeps both edges
  // within 70 ms (time_stretch_test.cpp); R2 is faster by 2 and 4 but took 5x R3's time by 8
  // (bench/README.md). One thread: the tutor stretches while its window waits, and the result
  // does not depend on scheduling. Channels together: one phase for all, so they stay aligned.
  using RB = RubberBand::RubberBandStretcher;
  RB::Options rb_options = RB::OptionProcessOffline | RB::OptionEngineFiner | RB::OptionThreadingNever;
  if (channels > 1) rb_options |= RB::OptionChannelsTogether;
  RB stretcher(static_cast<std::size_t>(options.sample_rate_hz), channels, rb_options, options.factor, 1.0);
  constexpr std::size_t kBlock = 4096;
  stretcher.setExpectedInputDuration(in_frames);
  stretcher.setMaxProcessSize(kBlock);

  // Rubber Band takes and gives one buffer per channel.
  std::vector<std::vector<float>> planar(channels, std::vector<float>(in_frames));
  for (std::size_t f = 0; f < in_frames; ++f)
    for (std::size_t c = 0; c < channels; ++c) planar[c][f] = pcm[f * channels + c];
  std::vector<const float*> in(channels);
  for (std::size_t at = 0; at < in_frames; at += kBlock) {
    const std::size_t n = std::min(kBlock, in_frames - at);
    for (std::size_t c = 0; c < channels; ++c) in[c] = planar[c].data() + at;
    stretcher.study(in.data(), n, at + n == in_frames);
  }

  std::vector<float> out;
  out.reserve(out_frames * channels + kBlock * channels);
  std::vector<std::vector<float>> block(channels);
  std::vector<float*> outs(channels);
  auto take = [&] {
    for (int available = stretcher.available(); available > 0; available = stretcher.available()) {
      const auto want = static_cast<std::size_t>(available);
      for (std::size_t c = 0; c < channels; ++c) {
        block[c].resize(want);
        outs[c] = block[c].data();
      }
      const std::size_t got = stretcher.retrieve(outs.data(), want);
      for (std::size_t f = 0; f < got; ++f)
        for (std::size_t c = 0; c < channels; ++c) out.push_back(block[c][f]);
    }
  };
  for (std::size_t at = 0; at < in_frames; at += kBlock) {
    const std::size_t n = std::min(kBlock, in_frames - at);
    for (std::size_t c = 0; c < channels; ++c) in[c] = planar[c].data() + at;
    stretcher.process(in.data(), n, at + n == in_frames);
    take();  // available() is -1 once the final block is processed and everything retrieved
  }
  // Offline with the expected duration given, Rubber Band returns round(frames x factor) frames
  // (measured: exact for the sines and words of time_stretch_test.cpp); the contract is kept
  // whatever a future version does: a surplus is trimmed, a shortfall padded with silence.
  out.resize(out_frames * channels, 0.0f);
  return out;
}

std::vector<std::int16_t> time_stretch(std::span<const std::int16_t> pcm, const TimeStretchOptions& options) {
  std::vector<float> in(pcm.size());
  std::transform(pcm.begin(), pcm.end(), in.begin(), [](std::int16_t v) { return static_cast<float>(v) / 32768.0f; });
  const std::vector<float> stretched = time_stretch(in, options);
  std::vector<std::int16_t> out(stretched.size());
  std::transform(stretched.begin(), stretched.end(), out.begin(), [](float v) {
    return static_cast<std::int16_t>(std::lround(std::clamp(v * 32768.0f, -32768.0f, 32767.0f)));
  });
  return out;
}

}  // namespace vl::media
