#include "visemelab/analysis/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "visemelab/common/error.hpp"

namespace vl {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double ratio_or_nan(double num, double den) { return den > 0 ? num / den : kNaN; }
}  // namespace

double pearson_r(const ConfusionMatrix& reference, const ConfusionMatrix& candidate) {
  const std::size_t k = reference.rows();
  if (candidate.rows() != k || reference.columns() != candidate.columns())
    throw std::invalid_argument("pearson_r: matrices of different shapes");
  std::vector<double> x, y;
  for (std::size_t i = 0; i < k; ++i) {
    if (reference.row_total(i) <= 0 || candidate.row_total(i) <= 0) continue;
    for (std::size_t j = 0; j < reference.none_column(); ++j) {
      x.push_back(reference.proportion(i, j));
      y.push_back(candidate.proportion(i, j));
    }
  }
  const std::size_t n = x.size();
  if (n < 2) return kNaN;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0 || syy <= 0) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

std::size_t choose_reference(const std::vector<std::string>& talkers, const std::optional<std::string>& requested) {
  if (talkers.empty()) throw InputError("trials", "no test trials to analyse");
  auto find = [&](const std::string& name) { return std::find(talkers.begin(), talkers.end(), name); };
  if (requested) {
    auto it = find(*requested);
    if (it == talkers.end()) {
      std::string list;
      for (const auto& t : talkers) list += (list.empty() ? "" : ", ") + t;
      throw OptionError("reference", "talker '" + *requested + "' has no test trials (talkers: " + list + ")");
    }
    return static_cast<std::size_t>(it - talkers.begin());
  }
  if (auto it = find("natural"); it != talkers.end()) return static_cast<std::size_t>(it - talkers.begin());
  return static_cast<std::size_t>(std::min_element(talkers.begin(), talkers.end()) - talkers.begin());
}

std::optional<std::size_t> choose_candidate(const std::vector<std::string>& talkers, std::size_t reference) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < talkers.size(); ++i)
    if (i != reference && (!best || talkers[i] < talkers[*best])) best = i;
  return best;
}

Estimates estimate(const std::vector<TalkerTables>& tables, std::size_t reference) {
  Estimates e;
  for (const TalkerTables& t : tables) {
    TalkerEstimate te;
    te.n_trials = t.n_trials;
    te.p_viseme_correct = ratio_or_nan(t.viseme_correct, t.n_trials);
    te.p_phoneme_correct = ratio_or_nan(t.phoneme_correct, t.n_trials);
    te.p_word_correct = ratio_or_nan(t.word_correct, t.n_trials);
    for (std::size_t c = 0; c < t.visemes.rows(); ++c)
      te.p_class_correct.push_back(ratio_or_nan(t.visemes.count(c, c), t.visemes.row_total(c)));
    e.talkers.push_back(std::move(te));
  }
  const TalkerEstimate& ref = e.talkers.at(reference);
  for (std::size_t i = 0; i < tables.size(); ++i) {
    PairEstimate p;
    p.r = pearson_r(tables[reference].visemes, tables[i].visemes);
    p.ratio = ratio_or_nan(e.talkers[i].p_viseme_correct, ref.p_viseme_correct);
    p.difference = ref.p_viseme_correct - e.talkers[i].p_viseme_correct;
    e.versus_reference.push_back(p);
  }
  return e;
}

}  // namespace vl
