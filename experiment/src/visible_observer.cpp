#include "visemelab/experiment/visible_observer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "visemelab/common/error.hpp"
#include "visemelab/common/worker_pool.hpp"
#include "visemelab/experiment/observer.hpp"

namespace vl {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

double dtw_distance(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
  const std::size_t n = a.size(), m = b.size();
  if (n == 0 || m == 0 || a[0].size() != b[0].size()) throw std::invalid_argument("dtw_distance: empty or unequal frames");
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> prev(m + 1, inf), cur(m + 1, inf);
  prev[0] = 0.0;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = inf;
    for (std::size_t j = 1; j <= m; ++j) {
      double s = 0;
      const auto& x = a[i - 1];
      const auto& y = b[j - 1];
      for (std::size_t k = 0; k < x.size(); ++k) s += (x[k] - y[k]) * (x[k] - y[k]);
      const double c = std::sqrt(s);
      cur[j] = std::min({prev[j] + c, prev[j - 1] + 2 * c, cur[j - 1] + c});
    }
    std::swap(prev, cur);
  }
  return prev[m] / static_cast<double>(n + m);
}

void VisibleObserverOptions::validate() const {
  if (reference_talker.empty()) throw OptionError("reference_talker", "name the talker the noise is calibrated on");
  if (!(target_accuracy > 0 && target_accuracy < 1))
    throw OptionError("target_accuracy", "must be a proportion in (0, 1), got " + std::to_string(target_accuracy));
}

VisibleObserver VisibleObserver::calibrate(const features::VisibleFeatures& features, const std::vector<std::string>& talkers,
                                           const std::vector<std::string>& words, std::size_t test_word_count,
                                           const Lexicon& lexicon, const VisemeMap& map,
                                           const VisibleObserverOptions& options) {
  options.validate();
  if (std::find(talkers.begin(), talkers.end(), options.reference_talker) == talkers.end())
    throw OptionError("reference_talker", "'" + options.reference_talker + "' is not a talker of the plan");
  if (test_word_count < 2 || test_word_count > words.size())
    throw std::invalid_argument("VisibleObserver::calibrate: need at least two test words");
  VisibleObserver o;
  o.options_ = options;
  o.map_ = map;
  for (const auto& c : map.classes()) o.class_names_.push_back(c.name);
  o.class_names_.push_back(ObserverModel::kVowelClass);
  o.talkers_ = talkers;
  o.words_ = words;
  o.test_words_.assign(words.begin(), words.begin() + static_cast<std::ptrdiff_t>(test_word_count));
  for (const auto& w : words) o.word_class_.push_back(initial_class(w, lexicon, map));

  for (const auto& t : talkers) {
    std::vector<const features::ClipFeatures*> clips;
    for (const auto& w : words) {
      const features::ClipFeatures* c = features.find(t, w);
      if (!c)
        throw InputError("features", "no features for talker '" + t + "', word '" + w +
                                         "': observe the stimulus set that holds its clip");
      clips.push_back(c);
    }
    TalkerDistances td;
    td.d.assign(words.size(), std::vector<double>(test_word_count, 0.0));
    // Each pair once: D is symmetric (the step weights are), and D(w, w) = 0.
    parallel_for(words.size(), 2, [&](std::size_t i) {
      for (std::size_t j = 0; j < test_word_count; ++j)
        if (j < i || i >= test_word_count) td.d[i][j] = dtw_distance(clips[i]->appearance, clips[j]->appearance);
    });
    for (std::size_t i = 0; i < test_word_count; ++i)
      for (std::size_t j = i + 1; j < test_word_count; ++j) td.d[i][j] = td.d[j][i];
    o.distances_[t] = std::move(td);
  }

  // tau by bisection on log tau: accuracy falls from its tau -> 0 limit towards chance.
  const TalkerDistances& ref = o.of(options.reference_talker);
  const double chance = o.chance_accuracy();
  double lo = 1e-7, hi = 1e3;
  const double top = o.accuracy_at(ref, lo), bottom = o.accuracy_at(ref, hi);
  if (!(options.target_accuracy < top && options.target_accuracy > bottom))
    throw OptionError("target_accuracy", "the reference talker '" + options.reference_talker + "' gives " +
                                             std::to_string(bottom) + " (chance " + std::to_string(chance) +
                                             ") to " + std::to_string(top) + " as the noise varies; " +
                                             std::to_string(options.target_accuracy) + " is outside");
  for (int it = 0; it < 200 && hi / lo > 1 + 1e-12; ++it) {
    const double mid = std::sqrt(lo * hi);
    (o.accuracy_at(ref, mid) > options.target_accuracy ? lo : hi) = mid;
  }
  o.tau_ = std::sqrt(lo * hi);
  return o;
}

std::size_t VisibleObserver::word_index(std::string_view word) const {
  const std::string w = lower(word);
  for (std::size_t i = 0; i < words_.size(); ++i)
    if (lower(words_[i]) == w) return i;
  throw InputError("features", "word '" + std::string(word) + "' is not among the observer's words");
}

const VisibleObserver::TalkerDistances& VisibleObserver::of(std::string_view talker) const {
  const auto it = distances_.find(talker);
  if (it == distances_.end()) throw InputError("features", "talker '" + std::string(talker) + "' was not observed");
  return it->second;
}

std::vector<double> VisibleObserver::distribution(const TalkerDistances& t, std::size_t w, double tau) const {
  const std::size_t n = test_words_.size();
  std::vector<double> p(t.d[w]);
  if (w >= n) p.push_back(0.0);  // a practice stimulus is its own candidate
  // Softmax of -D / tau, shifted by the smallest D for range.
  const double dmin = *std::min_element(p.begin(), p.end());
  double sum = 0;
  for (double& x : p) sum += (x = std::exp(-(x - dmin) / tau));
  for (double& x : p) x /= sum;
  return p;
}

double VisibleObserver::accuracy_at(const TalkerDistances& t, double tau) const {
  const std::size_t n = test_words_.size();
  double total = 0;
  for (std::size_t w = 0; w < n; ++w) {
    const auto p = distribution(t, w, tau);
    for (std::size_t v = 0; v < n; ++v)
      if (word_class_[v] == word_class_[w]) total += p[v];
  }
  return total / static_cast<double>(n);
}

double VisibleObserver::chance_accuracy() const {
  const std::size_t n = test_words_.size();
  std::vector<double> count(class_names_.size(), 0.0);
  for (std::size_t w = 0; w < n; ++w) count[word_class_[w]] += 1;
  double s = 0;
  for (double c : count) s += (c / n) * (c / n);
  return s;
}

std::vector<std::string> VisibleObserver::candidates(std::string_view talker, std::string_view word) const {
  (void)of(talker);
  const std::size_t w = word_index(word);
  std::vector<std::string> out = test_words_;
  if (w >= test_words_.size()) out.push_back(words_[w]);
  return out;
}

std::vector<double> VisibleObserver::word_distribution(std::string_view talker, std::string_view word) const {
  return distribution(of(talker), word_index(word), tau_);
}

std::vector<double> VisibleObserver::class_distribution(std::string_view talker, std::string_view word) const {
  const std::size_t w = word_index(word);
  const auto p = distribution(of(talker), w, tau_);
  std::vector<double> out(class_names_.size(), 0.0);
  for (std::size_t v = 0; v < test_words_.size(); ++v) out[word_class_[v]] += p[v];
  if (p.size() > test_words_.size()) out[word_class_[w]] += p.back();
  return out;
}

std::vector<std::vector<double>> VisibleObserver::confusions(std::string_view talker) const {
  const std::size_t k = class_names_.size();
  std::vector<std::vector<double>> m(k, std::vector<double>(k, 0.0));
  std::vector<double> count(k, 0.0);
  for (std::size_t w = 0; w < test_words_.size(); ++w) {
    const auto row = class_distribution(talker, test_words_[w]);
    for (std::size_t r = 0; r < k; ++r) m[word_class_[w]][r] += row[r];
    count[word_class_[w]] += 1;
  }
  for (std::size_t s = 0; s < k; ++s)
    for (double& x : m[s]) x = count[s] > 0 ? x / count[s] : std::numeric_limits<double>::quiet_NaN();
  return m;
}

std::vector<double> VisibleObserver::class_accuracy(std::string_view talker) const {
  const auto m = confusions(talker);
  std::vector<double> out(m.size());
  for (std::size_t s = 0; s < m.size(); ++s) out[s] = m[s][s];
  return out;
}

double VisibleObserver::expected_accuracy(std::string_view talker) const { return accuracy_at(of(talker), tau_); }

}  // namespace vl
