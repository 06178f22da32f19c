#include "visemelab/speech/timed_phoneme.hpp"

#include <stdexcept>

namespace vl {

double split_weight(Phoneme p) { return is_vowel(p) ? 2.0 : 1.0; }

std::vector<TimedPhoneme> split_interval(double start_s, double end_s, const std::vector<Phoneme>& phonemes) {
  if (phonemes.empty()) throw std::invalid_argument("split_interval: no phonemes");
  double total = 0.0;
  for (Phoneme p : phonemes) total += split_weight(p);
  std::vector<TimedPhoneme> out;
  out.reserve(phonemes.size());
  double used = 0.0;
  for (std::size_t i = 0; i < phonemes.size(); ++i) {
    const double begin = i == 0 ? start_s : out.back().end_s;
    used += split_weight(phonemes[i]);
    const double end = i + 1 == phonemes.size() ? end_s : start_s + (end_s - start_s) * used / total;
    out.push_back(TimedPhoneme{phonemes[i], begin, end});
  }
  return out;
}

}  // namespace vl
