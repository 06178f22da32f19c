// Tracks for the 264 test words at 100 fps with the bundled baseline set, in
// parameter-samples per second, against a baseline loop that only writes the same number of
// samples. The espeak-ng durations are computed once, before timing.
#include <benchmark/benchmark.h>

#include <numeric>

#include "visemelab/speech/speech.hpp"
#include "visemelab/synthesis/coarticulation.hpp"
#include "visemelab/wordlists/lexicon.hpp"
#include "visemelab/wordlists/word_list.hpp"

namespace {

struct Corpus {
  vl::ParameterSet set;
  std::vector<vl::Segments> words;
  std::vector<std::vector<double>> times;
  std::size_t samples = 0;
};

const Corpus& corpus() {
  static const Corpus c = [] {
    Corpus c{vl::ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json"), {}, {}, 0};
    const auto& lex = vl::Lexicon::bundled();
    for (const auto& w : vl::load_word_list(std::string(VISEMELAB_SOURCE_DIR) + "/wordlists/test_words.txt")) {
      c.words.push_back(vl::to_segments(vl::synthesize_word(w, &lex)));
      c.times.push_back(vl::frame_times(c.words.back().back().end_s, 100.0));
      c.samples += c.times.back().size() * c.set.parameter_count();
    }
    return c;
  }();
  return c;
}

void run_model(benchmark::State& state, const char* name) {
  const Corpus& c = corpus();
  auto model = vl::make_coarticulation_model(name);
  for (auto _ : state) {
    for (std::size_t i = 0; i < c.words.size(); ++i) {
      vl::Tracks t = model->evaluate(c.set, c.words[i], c.times[i]);
      benchmark::DoNotOptimize(t.values.data());
    }
  }
  state.counters["parameter_samples_per_s"] =
      benchmark::Counter(static_cast<double>(c.samples), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["words"] = static_cast<double>(c.words.size());
}

void BM_CohenMassaro264Words(benchmark::State& state) { run_model(state, "cohen-massaro"); }
void BM_Ogival264Words(benchmark::State& state) { run_model(state, "ogival"); }

// Baseline: write the same number of samples (the output's cost with no model at all).
void BM_BaselineWriteSamples(benchmark::State& state) {
  const Corpus& c = corpus();
  for (auto _ : state) {
    for (std::size_t i = 0; i < c.words.size(); ++i) {
      vl::Tracks t;
      t.time_s = c.times[i];
      t.values.resize(c.times[i].size() * c.set.parameter_count());
      for (std::size_t k = 0; k < t.values.size(); ++k) t.values[k] = static_cast<double>(k);
      benchmark::DoNotOptimize(t.values.data());
    }
  }
  state.counters["parameter_samples_per_s"] =
      benchmark::Counter(static_cast<double>(c.samples), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_BaselineWriteSamples)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CohenMassaro264Words)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ogival264Words)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
