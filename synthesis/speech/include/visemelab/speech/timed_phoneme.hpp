// A phoneme with its start and end time in seconds, the unit of vl_speech's output.
//
// split_interval() shares one interval among several phonemes (used when one espeak-ng phoneme
// maps to two ARPAbet phonemes, e.g. "A@" -> aa r, and when the alignment gives a lexicon
// phoneme no espeak time of its own). The rule: a vowel weighs 2, a consonant 1, so a vowel gets
// twice a consonant's share; e.g. "A@" over 0.100..0.400 s gives aa 0.100..0.300, r 0.300..0.400.
#pragma once
#include <vector>

#include "visemelab/common/phoneme.hpp"

namespace vl {

struct TimedPhoneme {
  Phoneme phoneme = Phoneme::SIL;
  double start_s = 0.0;
  double end_s = 0.0;
  double duration_s() const { return end_s - start_s; }
};

/// Weight of a phoneme in split_interval(): 2 for vowels, 1 otherwise.
double split_weight(Phoneme p);

/// Contiguous pieces of [start_s, end_s], one per phoneme, in order, proportional to
/// split_weight(). The first starts at start_s, the last ends exactly at end_s.
std::vector<TimedPhoneme> split_interval(double start_s, double end_s, const std::vector<Phoneme>& phonemes);

}  // namespace vl
