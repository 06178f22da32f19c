// Stimulus-by-response confusion matrices (seed Figure 2): one row per stimulus class, one
// column per response class plus a last column `none` (response not in the lexicon or
// beginning with a vowel). Cells are counts (weights, so that bootstrap replicates can reuse
// the same type); proportions are counts / row total.
//
//   vl::ConfusionMatrix m = vl::viseme_confusion(scored, "natural", map);
//   double p = m.proportion(0, 0);   // proportion of /p b m/ stimuli answered with /p b m/
#pragma once
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "visemelab/analysis/scoring.hpp"

namespace vl {

class VisemeMap;

class ConfusionMatrix {
 public:
  /// `columns` are the response categories without `none`, which is appended.
  ConfusionMatrix(std::vector<std::string> rows, std::vector<std::string> columns);

  /// Adds `weight` trials with stimulus `row` and response `column` (nullopt: none).
  void add(std::size_t row, std::optional<std::size_t> column, double weight = 1.0);

  std::size_t rows() const { return row_labels_.size(); }
  std::size_t columns() const { return column_labels_.size(); }  ///< including none
  std::size_t none_column() const { return column_labels_.size() - 1; }
  const std::vector<std::string>& row_labels() const { return row_labels_; }
  const std::vector<std::string>& column_labels() const { return column_labels_; }

  double count(std::size_t row, std::size_t column) const { return counts_[row * columns() + column]; }
  double row_total(std::size_t row) const;
  double total() const;
  /// count / row total; 0 for a row without trials (check row_total() where that matters).
  double proportion(std::size_t row, std::size_t column) const;

 private:
  std::vector<std::string> row_labels_, column_labels_;
  std::vector<double> counts_;
};

/// Everything about one talker that the statistics need, tabulated from (weighted) trials.
struct TalkerTables {
  ConfusionMatrix visemes;
  double n_trials = 0, viseme_correct = 0, phoneme_correct = 0, word_correct = 0;
};

/// Per-talker tables (index = ScoredSet::talkers). Each trial counts with weight
/// participant_weight[p] * word_weight[w]; empty spans mean weight 1 (the point estimate).
std::vector<TalkerTables> tabulate(const ScoredSet& set, const VisemeMap& map,
                                   std::span<const double> participant_weight = {},
                                   std::span<const double> word_weight = {});

/// The viseme confusion matrix of one talker (unweighted).
ConfusionMatrix viseme_confusion(const ScoredSet& set, std::size_t talker, const VisemeMap& map);

/// Phoneme-level matrix: rows and columns the 24 consonants in enum order (plus none), for
/// information transfer and for deriving viseme classes from data.
ConfusionMatrix phoneme_confusion(const ScoredSet& set, std::size_t talker);

/// Consonants in enum order: the row order of phoneme_confusion().
const std::vector<Phoneme>& consonants();

}  // namespace vl
