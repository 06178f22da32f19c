#include "visemelab/analysis/clustering.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vl {

namespace {

using Members = std::vector<std::size_t>;  // row indices into consonants()

struct Counts {
  const ConfusionMatrix& m;
  std::vector<double> responses;  // consonant responses per stimulus row
  explicit Counts(const ConfusionMatrix& matrix) : m(matrix) {
    for (std::size_t i = 0; i < m.rows(); ++i) responses.push_back(m.row_total(i) - m.count(i, m.none_column()));
  }
  double conditional(std::size_t i, std::size_t j) const { return responses[i] > 0 ? m.count(i, j) / responses[i] : 0.0; }
  double similarity(std::size_t i, std::size_t j) const { return 0.5 * (conditional(i, j) + conditional(j, i)); }
  double within(const Members& a) const {
    double in = 0, all = 0;
    for (std::size_t i : a) {
      all += responses[i];
      for (std::size_t j : a) in += m.count(i, j);
    }
    return all > 0 ? in / all : std::numeric_limits<double>::quiet_NaN();
  }
  double link(const Members& a, const Members& b) const {
    double s = 0;
    for (std::size_t i : a)
      for (std::size_t j : b) s += similarity(i, j);
    return s / static_cast<double>(a.size() * b.size());
  }
};

std::vector<Phoneme> phonemes_of(const Members& members) {
  std::vector<Phoneme> out;
  for (std::size_t i : members) out.push_back(consonants()[i]);
  return out;
}

}  // namespace

Clustering cluster_visemes(const ConfusionMatrix& phonemes, double criterion) {
  const auto& cons = consonants();
  if (phonemes.rows() != cons.size() || phonemes.columns() != cons.size() + 1)
    throw std::invalid_argument("cluster_visemes: expects a phoneme_confusion() matrix");
  if (!(criterion > 0 && criterion <= 1)) throw std::invalid_argument("cluster_visemes: criterion must be in (0, 1]");
  const Counts counts{phonemes};
  std::vector<Members> classes;
  for (std::size_t i = 0; i < cons.size(); ++i) classes.push_back({i});

  Clustering result;
  auto below = [&](const Members& a) {
    const double w = counts.within(a);
    return !std::isnan(w) && w < criterion;
  };
  while (classes.size() > 1 && std::any_of(classes.begin(), classes.end(), below)) {
    std::size_t best_a = 0, best_b = 1;
    double best = -1;
    for (std::size_t a = 0; a < classes.size(); ++a)
      for (std::size_t b = a + 1; b < classes.size(); ++b) {
        if (!below(classes[a]) && !below(classes[b])) continue;
        const double l = counts.link(classes[a], classes[b]);
        if (l > best) best = l, best_a = a, best_b = b;  // strict: ties keep the earlier pair
      }
    result.merges.push_back({phonemes_of(classes[best_a]), phonemes_of(classes[best_b]), best});
    Members merged = classes[best_a];
    merged.insert(merged.end(), classes[best_b].begin(), classes[best_b].end());
    std::sort(merged.begin(), merged.end());
    classes[best_a] = std::move(merged);
    classes.erase(classes.begin() + static_cast<std::ptrdiff_t>(best_b));
  }
  // Classes stay ordered by their first member because a merge keeps the earlier slot.
  for (const Members& a : classes) {
    VisemeClass c;
    c.phonemes = phonemes_of(a);
    c.name = to_string(c.phonemes);
    result.classes.push_back(std::move(c));
    result.within.push_back(counts.within(a));
  }
  return result;
}

}  // namespace vl
