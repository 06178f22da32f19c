// The phoneme inventory: the 39 ARPAbet phonemes of the CMU Pronouncing Dictionary plus silence.
//
// A Phoneme is a strong type (enum class); convert with phoneme_from_arpabet() ("UW1", "uw",
// "Uw" all give Phoneme::UW; stress digits are dropped) and arpabet() (lower case, "uw", "sil").
//   auto p = vl::phoneme_from_arpabet("TH");   // std::optional<Phoneme>
//   if (p && vl::is_consonant(*p)) ...
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vl {

enum class Phoneme : std::uint8_t {
  AA, AE, AH, AO, AW, AY, B, CH, D, DH, EH, ER, EY, F, G, HH, IH, IY, JH, K,
  L, M, N, NG, OW, OY, P, R, S, SH, T, TH, UH, UW, V, W, Y, Z, ZH, SIL,
};

inline constexpr std::size_t kPhonemeCount = 40;  ///< 39 ARPAbet phonemes + sil

/// All phonemes in enum order (the order used by tables indexed by phoneme).
const std::array<Phoneme, kPhonemeCount>& all_phonemes();

/// Lower-case ARPAbet name without stress ("uw"), "sil" for silence.
std::string_view arpabet(Phoneme p);

/// Parses ARPAbet case-insensitively, ignoring a trailing stress digit 0/1/2. "sil" (and "sp",
/// "" as aligners write them) is silence only when allow_silence_aliases is set.
std::optional<Phoneme> phoneme_from_arpabet(std::string_view text, bool allow_silence_aliases = false);

bool is_vowel(Phoneme p);      ///< the 15 vowels and diphthongs (including er)
bool is_consonant(Phoneme p);  ///< the 24 consonants (semivowels w y r, hh included)
inline std::size_t index(Phoneme p) { return static_cast<std::size_t>(p); }

/// Space-separated lower-case ARPAbet ("s t uw").
std::string to_string(const std::vector<Phoneme>& phonemes);

}  // namespace vl
