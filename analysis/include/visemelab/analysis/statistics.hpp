// The pinned statistics of docs/formats.md §8 (checked from outside; keep the formulas exact).
//
//   p_viseme_correct = viseme-correct trials / scored test trials (per talker; likewise for the
//                      initial phoneme and the whole word)
//   r          = Pearson correlation between the reference's and the candidate's row-proportion
//                matrices over the K x K consonant-class cells (the `none` column left out;
//                rows without trials for either talker are left out too)
//   ratio      = candidate p_viseme_correct / reference p_viseme_correct
//   difference = reference p_viseme_correct - candidate p_viseme_correct
// The reference is the one requested (AnalysisOptions::reference), else a talker named
// "natural", else the first talker in alphabetical order; the candidate is the first other talker in alphabetical order.
//
//   auto est = vl::estimate(vl::tabulate(scored, map), reference);
//   double r = est.versus_reference[candidate].r;
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "visemelab/analysis/confusion_matrix.hpp"

namespace vl {

/// Pearson r over the K x K class cells (none excluded); NaN when fewer than two cells remain
/// or either side has no variance.
double pearson_r(const ConfusionMatrix& reference, const ConfusionMatrix& candidate);

/// Index into `talkers` (sorted). Throws OptionError("reference") if `requested` names no talker.
std::size_t choose_reference(const std::vector<std::string>& talkers, const std::optional<std::string>& requested);
/// The first talker other than the reference, or nullopt for a single-talker analysis.
std::optional<std::size_t> choose_candidate(const std::vector<std::string>& talkers, std::size_t reference);

struct TalkerEstimate {
  double n_trials = 0;
  double p_viseme_correct = 0, p_phoneme_correct = 0, p_word_correct = 0;  ///< NaN without trials
  std::vector<double> p_class_correct;  ///< per stimulus class (diagonal / row total); NaN if empty
};

struct PairEstimate {
  double r = 0, ratio = 0, difference = 0;
};

struct Estimates {
  std::vector<TalkerEstimate> talkers;        ///< index = talker
  std::vector<PairEstimate> versus_reference;  ///< index = candidate talker (reference: r 1, ratio 1, difference 0)
};

Estimates estimate(const std::vector<TalkerTables>& tables, std::size_t reference);

}  // namespace vl
