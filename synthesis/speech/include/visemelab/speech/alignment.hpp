// Aligning espeak-ng's timed phonemes to a lexicon pronunciation.
//
// espeak-ng and the CMU-derived lexicon do not always segment a word the same way: espeak may
// pronounce a different vowel (A: for the lexicon's ao), split or merge a diphthong ("aI3" ->
// ay er where the lexicon has ay r), add a segment ("h" in "rohe"), drop one (the lexicon's g
// in "hengst"), or mark palatalisation. align_timing() returns EXACTLY the lexicon's phonemes
// with times taken from espeak's:
//
//  1. Alignment: a weighted edit distance (dynamic programming, Needleman-Wunsch style) between
//     the mapped espeak sequence and the pronunciation. Costs: match 0; substitution 0.5 for
//     the near pairs espeak and CMUdict commonly swap (er~r, ah~aa/ao/uh/ih/er, aa~ao/ae,
//     ih~iy/eh, uh~uw, eh~ae, ey~eh, ow~ao, aw~ao, t~d, s~z, sh~s, k~g, n~ng, ch~sh, y~iy),
//     1 within the same class (vowel-vowel, consonant-consonant), 1.5 for a vowel against a
//     semivowel (w y r l), 2 otherwise; insertion and deletion 1. Ties prefer diagonal moves
//     (then deletions), so a segment keeps its own time when it can.
//  2. Time transfer: a lexicon phoneme aligned to an espeak phoneme (match or substitution)
//     takes that phoneme's interval. An espeak phoneme with no lexicon partner (deletion) gives
//     its time to the lexicon phoneme aligned just before it (the next one if it is first).
//     A lexicon phoneme with no espeak partner (insertion) shares the interval of its
//     neighbour (the previous phoneme, else the next) by split_interval()'s vowel=2,
//     consonant=1 weights. Zero-length intervals are treated like insertions.
//  The result is contiguous, covers exactly espeak's span (first start to last end) and has
//  positive durations whenever espeak's span is positive.
//
//   auto timed = vl::align_timing(mapped_espeak, *lexicon.pronunciation("stew"));
#pragma once
#include <vector>

#include "visemelab/common/phoneme.hpp"
#include "visemelab/speech/timed_phoneme.hpp"

namespace vl {

/// Substitution cost used by the alignment (0 for equal phonemes).
double substitution_cost(Phoneme a, Phoneme b);

/// Minimal total cost of aligning two phoneme strings (the DP score of step 1).
double alignment_cost(const std::vector<Phoneme>& source, const std::vector<Phoneme>& target);

/// The target phonemes timed from `source` (steps 1 and 2 above). `source` must be non-empty
/// and contiguous; `target` non-empty. Throws std::invalid_argument otherwise.
std::vector<TimedPhoneme> align_timing(const std::vector<TimedPhoneme>& source,
                                       const std::vector<Phoneme>& target);

}  // namespace vl
