// The visible observer: a simulated speechreader that answers each trial from the stimulus
// itself, through the clip's visible-speech features (features/visible_features.hpp, written by
// `visemelab observe`; docs/formats.md §6.5, "The visible observer").
//
// The model, per talker T, over the candidate words V (the plan's test words; a practice
// stimulus is added to its own candidates):
//   frames       x_w(1..n): the appearance vectors of word w's clip (DCT coefficients of the mouth
//                region; Euclidean distance between two frames = RMS grey difference of their
//                low-pass mouth regions)
//   alignment    D(w, v) = DTW distance of x_w and x_v, symmetric form with the diagonal step
//                weighted 2, normalised by n + m (Sakoe & Chiba 1978, IEEE Trans. ASSP 26:43-49):
//                g(i,j) = min(g(i-1,j) + c, g(i-1,j-1) + 2c, g(i,j-1) + c), c = |x_w(i) - x_v(j)|,
//                D = g(n,m) / (n + m)
//   choice       P(v | w) = exp(-D(w,v) / tau) / sum over u in V of exp(-D(w,u) / tau): Shepard's
//                exponential law of generalisation (Shepard 1987, Science 237:1317-1323) in
//                Luce's choice rule (Luce 1959, Individual Choice Behavior): the speechreader
//                answers with a word whose trajectory is close to what was seen
//   noise        tau, one parameter for every talker, in the same units as D: the visual noise
//                that blurs near trajectories together
//   calibration  tau is set once, on a named reference talker, so that the expected proportion of
//                initial-consonant visemes correct over its test words, mean over w of
//                sum over v with class(v) = class(w) of P(v | w), equals a stated target (by
//                bisection on log tau; the accuracy falls from 1 towards chance as tau grows)
// Every other talker is then predicted with the same tau from its own clips only: nothing
// depends on a talker's name, so two talkers rendered alike get identical predictions, and a
// talker whose mouth does not move (a still per clip) gets chance.
//
//   vl::VisibleObserver obs = vl::VisibleObserver::calibrate(features, plan_talkers, test_words, lexicon, map,
//                                                            {.reference_talker = "baseline", .target_accuracy = 0.652});
//   const auto& p = obs.word_distribution("revised", "bin");  // P(response word) over obs.candidates("revised", "bin")
#pragma once
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/features/visible_features.hpp"
#include "visemelab/wordlists/lexicon.hpp"
#include "visemelab/wordlists/viseme_map.hpp"

namespace vl {

struct VisibleObserverOptions {
  std::string reference_talker;   ///< the talker tau is calibrated on
  /// Expected initial-viseme proportion correct of the reference talker. Default: the seed's
  /// synthetic talker (section 2: .652), the bundled baseline set being that head's parameters.
  double target_accuracy = 0.652;
  /// Throws OptionError naming the field: a reference talker must be named; the target in (0, 1).
  void validate() const;
};

class VisibleObserver {
 public:
  /// Computes every talker's distances and calibrates tau on the reference. `talkers` are the
  /// plan's; every (talker, word) of `words` (test words first: `test_word_count` of them, the
  /// candidates; then any practice words) needs a clip in `features` (InputError naming the
  /// talker and word otherwise). OptionError("reference_talker") for a talker not among
  /// `talkers`, OptionError("target_accuracy") for a target the reference cannot reach
  /// (at or below chance, or above what tau -> 0 gives).
  static VisibleObserver calibrate(const features::VisibleFeatures& features, const std::vector<std::string>& talkers,
                                   const std::vector<std::string>& words, std::size_t test_word_count,
                                   const Lexicon& lexicon, const VisemeMap& map, const VisibleObserverOptions& options);

  double noise() const { return tau_; }
  const VisibleObserverOptions& options() const { return options_; }
  /// The class names (the map's, then "vowel") and the map.
  const std::vector<std::string>& class_names() const { return class_names_; }
  const VisemeMap& viseme_map() const { return map_; }
  /// Candidate response words for a stimulus (the test words, and the stimulus if it is not one).
  std::vector<std::string> candidates(std::string_view talker, std::string_view word) const;
  /// P(response word | stimulus word) over candidates(talker, word), in that order.
  std::vector<double> word_distribution(std::string_view talker, std::string_view word) const;
  /// P(response class | stimulus word): word_distribution summed by initial class.
  std::vector<double> class_distribution(std::string_view talker, std::string_view word) const;
  /// Expected proportion correct per stimulus class over the test words (NaN for a class with
  /// none), and over all test words.
  std::vector<double> class_accuracy(std::string_view talker) const;
  double expected_accuracy(std::string_view talker) const;
  /// Expected confusion matrix over the test words: row = stimulus class, P(response class).
  std::vector<std::vector<double>> confusions(std::string_view talker) const;
  /// Expected accuracy of the reference talker when every response is equally likely.
  double chance_accuracy() const;
  const std::vector<std::string>& test_words() const { return test_words_; }
  const std::vector<std::string>& talkers() const { return talkers_; }

 private:
  struct TalkerDistances {
    std::vector<std::vector<double>> d;  ///< [word][candidate test word]
  };
  std::size_t word_index(std::string_view word) const;
  const TalkerDistances& of(std::string_view talker) const;
  double accuracy_at(const TalkerDistances& t, double tau) const;
  std::vector<double> distribution(const TalkerDistances& t, std::size_t w, double tau) const;

  VisibleObserverOptions options_;
  VisemeMap map_;
  std::vector<std::string> class_names_, talkers_, words_, test_words_;
  std::vector<std::size_t> word_class_;   ///< initial class of words_[i]
  std::map<std::string, TalkerDistances, std::less<>> distances_;
  double tau_ = 0.0;
};

/// DTW distance of two trajectories (see the header comment); both need at least one frame of
/// the same size.
double dtw_distance(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b);

}  // namespace vl
