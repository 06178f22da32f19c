// espeak-ng (voice en-us) phoneme mnemonics -> ARPAbet.
//
// The whole mapping is ONE table (src/espeak_phonemes.cpp, one row per mnemonic; docs in
// docs/formats.md). A mnemonic maps to zero, one or two ARPAbet phonemes:
//   "u:" -> uw, "tS" -> ch, "0" -> aa (en-us LOT vowel), "A@" -> aa r (r-coloured vowel),
//   "@L" -> ah l (syllabic l), ";" -> nothing (palatalisation marker), "_:" -> nothing (pause).
// The table follows CMUdict conventions (r-coloured vowels split into vowel + r except the
// stressed NURSE vowel "3:" -> er, syllabic consonants as ah + consonant), so that for most
// lexicon words the mapped sequence equals the lexicon pronunciation before any alignment.
//
//   if (auto ph = vl::espeak::to_arpabet("A@")) for (vl::Phoneme p : *ph) ...;   // aa r
#pragma once
#include <optional>
#include <string_view>
#include <vector>

#include "visemelab/common/phoneme.hpp"

namespace vl::espeak {

/// The ARPAbet phonemes for a mnemonic (empty for markers and pauses), or nullopt if the
/// table has no row for it.
std::optional<std::vector<Phoneme>> to_arpabet(std::string_view mnemonic);

/// Every mnemonic in the table, in table order.
std::vector<std::string_view> mapped_mnemonics();

}  // namespace vl::espeak
