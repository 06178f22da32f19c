// Time-stretching benchmark: what slowing a word costs the tutor before it plays. An espeak-ng
// word (Speech::samples, 22050 Hz mono 16-bit) stretched by 2, 4 and 8 with media::time_stretch
// (Rubber Band offline, R3), against the baseline measured in the same run: the same word
// written as WAV and decoded and resampled by FFmpeg to a 48 kHz stereo device format, the
// tutor's path at speed 1 (and after the stretch at the slowed speeds).
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include <benchmark/benchmark.h>

#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/media/time_stretch.hpp"
#include "visemelab/speech/speech.hpp"

namespace {

/// "strengths": among the lexicon's longest monosyllables, about a second with its silences.
const vl::Speech& word() {
  static const vl::Speech s = vl::synthesize_word("strengths", &vl::Lexicon::bundled());
  return s;
}

void BM_BaselineDecodeToDevice(benchmark::State& state) {
  const std::filesystem::path wav =
      std::filesystem::temp_directory_path() / ("time-stretch-bench-" + std::to_string(::getpid()) + ".wav");
  vl::write_wav(wav, word());
  for (auto _ : state) benchmark::DoNotOptimize(vl::media::decode_audio(wav, {48000, 2}).data());
  std::filesystem::remove(wav);
  state.counters["word_s"] = word().audio_duration_s();
}
BENCHMARK(BM_BaselineDecodeToDevice)->Unit(benchmark::kMillisecond);

void BM_TimeStretch(benchmark::State& state) {
  const double factor = static_cast<double>(state.range(0));
  const vl::media::TimeStretchOptions o{.factor = factor, .sample_rate_hz = word().sample_rate_hz};
  for (auto _ : state) benchmark::DoNotOptimize(vl::media::time_stretch(word().samples, o).data());
  state.counters["word_s"] = word().audio_duration_s();
  state.counters["out_s"] = word().audio_duration_s() * factor;
}
BENCHMARK(BM_TimeStretch)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
