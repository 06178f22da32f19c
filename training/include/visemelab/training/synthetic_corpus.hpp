// Generated training data with a known answer: random phoneme strings with random durations,
// tracks synthesised from a "truth" parameter set by the engine's Cohen–Massaro model, plus
// Gaussian noise. The parameter-recovery tests and the benchmark use it.
//
//   vl::training::SyntheticCorpusOptions o;  o.utterances = 100;  o.noise_fraction = 0.01;
//   std::vector<vl::training::Utterance> u = vl::training::synthetic_utterances(truth, o);
//   vl::training::Corpus corpus{.utterances = u};          // or write_corpus(dir, u)
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "visemelab/synthesis/parameter_set.hpp"
#include "visemelab/training/corpus.hpp"

namespace vl::training {

struct SyntheticCorpusOptions {
  std::size_t utterances = 100;
  double duration_s = 2.5;        ///< approximate: 0.15 s sil, phonemes, 0.15 s sil
  double fps = 30.0;
  double min_segment_s = 0.06, max_segment_s = 0.2;  ///< uniform phoneme durations
  double noise_fraction = 0.01;   ///< Gaussian noise sigma as a fraction of (max - min)
  bool uneven_frames = false;     ///< jitter frame times by up to ±0.3 frame
  std::vector<std::string> parameters;  ///< tracks written; empty: every parameter of the set
  std::vector<Phoneme> phonemes;        ///< drawn from (uniformly); empty: the 39 ARPAbet phonemes
  std::uint64_t seed = 7;
};

std::vector<Utterance> synthetic_utterances(const ParameterSet& truth, const SyntheticCorpusOptions& options);

/// A different starting point: every definition of `set` (offglides too) with the target moved by a
/// uniform draw of ±target_fraction of the range (clamped into it), alpha and both thetas
/// multiplied by exp(±log_spread) and the peak offset moved by ±offset_s.
ParameterSet perturbed_set(const ParameterSet& set, std::uint64_t seed, double target_fraction = 0.15,
                           double log_spread = 0.4, double offset_s = 0.01);

}  // namespace vl::training
