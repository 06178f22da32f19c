#include "visemelab/analysis/confusion_matrix.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "visemelab/wordlists/viseme_map.hpp"

namespace vl {

ConfusionMatrix::ConfusionMatrix(std::vector<std::string> rows, std::vector<std::string> columns)
    : row_labels_(std::move(rows)), column_labels_(std::move(columns)) {
  column_labels_.push_back("none");
  counts_.assign(row_labels_.size() * column_labels_.size(), 0.0);
}

void ConfusionMatrix::add(std::size_t row, std::optional<std::size_t> column, double weight) {
  const std::size_t c = column.value_or(none_column());
  if (row >= rows() || c >= columns()) throw std::out_of_range("ConfusionMatrix::add: cell outside the matrix");
  counts_[row * columns() + c] += weight;
}

double ConfusionMatrix::row_total(std::size_t row) const {
  const auto first = counts_.begin() + static_cast<std::ptrdiff_t>(row * columns());
  return std::accumulate(first, first + static_cast<std::ptrdiff_t>(columns()), 0.0);
}

double ConfusionMatrix::total() const { return std::accumulate(counts_.begin(), counts_.end(), 0.0); }

double ConfusionMatrix::proportion(std::size_t row, std::size_t column) const {
  const double n = row_total(row);
  return n > 0 ? count(row, column) / n : 0.0;
}

namespace {

std::vector<std::string> class_labels(const VisemeMap& map) {
  std::vector<std::string> labels;
  for (const auto& c : map.classes()) labels.push_back(c.name);
  return labels;
}

double weight_of(std::span<const double> weights, std::size_t i) { return weights.empty() ? 1.0 : weights[i]; }

}  // namespace

std::vector<TalkerTables> tabulate(const ScoredSet& set, const VisemeMap& map,
                                   std::span<const double> participant_weight,
                                   std::span<const double> word_weight) {
  const auto labels = class_labels(map);
  std::vector<TalkerTables> tables(set.talkers.size(), TalkerTables{ConfusionMatrix(labels, labels)});
  for (const ScoredTrial& s : set.scored) {
    const double w = weight_of(participant_weight, s.participant) * weight_of(word_weight, s.word);
    if (w == 0) continue;
    TalkerTables& t = tables[s.talker];
    t.visemes.add(s.stimulus_class, s.response_class, w);
    t.n_trials += w;
    t.viseme_correct += s.viseme_correct ? w : 0;
    t.phoneme_correct += s.phoneme_correct ? w : 0;
    t.word_correct += s.word_correct ? w : 0;
  }
  return tables;
}

ConfusionMatrix viseme_confusion(const ScoredSet& set, std::size_t talker, const VisemeMap& map) {
  return tabulate(set, map).at(talker).visemes;
}

const std::vector<Phoneme>& consonants() {
  static const std::vector<Phoneme> list = [] {
    std::vector<Phoneme> v;
    for (Phoneme p : all_phonemes())
      if (is_consonant(p)) v.push_back(p);
    return v;
  }();
  return list;
}

ConfusionMatrix phoneme_confusion(const ScoredSet& set, std::size_t talker) {
  const auto& cons = consonants();
  std::vector<std::string> labels;
  for (Phoneme p : cons) labels.emplace_back(arpabet(p));
  ConfusionMatrix m(labels, labels);
  auto position = [&](Phoneme p) -> std::optional<std::size_t> {
    auto it = std::find(cons.begin(), cons.end(), p);
    if (it == cons.end()) return std::nullopt;
    return static_cast<std::size_t>(it - cons.begin());
  };
  for (const ScoredTrial& s : set.scored) {
    if (s.talker != talker) continue;
    m.add(*position(s.stimulus_phoneme), s.response_phoneme ? position(*s.response_phoneme) : std::nullopt);
  }
  return m;
}

}  // namespace vl
