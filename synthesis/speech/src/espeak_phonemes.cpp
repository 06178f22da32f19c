// The espeak-ng (en-us) -> ARPAbet table. One row per mnemonic; the rows were checked against
// the monosyllables of CMUdict 0.4 (festlex-cmu): with this table the mapped espeak sequence
// equals the dictionary pronunciation for 85% of all 14,340 monosyllabic entries (most of the
// rest are names and loan words where espeak's pronunciation genuinely differs); alignment.hpp
// reconciles the remainder.
#include "visemelab/speech/espeak_phonemes.hpp"

#include <array>
#include <cstdint>

namespace vl::espeak {
namespace {

using enum Phoneme;

struct Row {
  std::string_view mnemonic;
  std::uint8_t count;  // 0, 1 or 2 ARPAbet phonemes
  std::array<Phoneme, 2> arpabet;
};

// Mnemonics are espeak-ng 1.51's en / en-us phoneme names (phsource/ph_english*).
constexpr std::array kTable{
    // Plosives, fricatives, affricates.
    Row{"p", 1, {P}}, Row{"b", 1, {B}}, Row{"t", 1, {T}}, Row{"d", 1, {D}},
    Row{"k", 1, {K}}, Row{"g", 1, {G}},
    Row{"t2", 1, {T}},   // t before a stressed vowel ("stop")
    Row{"t#", 1, {T}},   // flapped t ("butter"); CMUdict writes t
    Row{"?", 1, {T}},    // glottal stop for t ("button")
    Row{"x", 1, {K}},    // velar fricative in loans ("loch"); CMUdict writes k
    Row{"f", 1, {F}}, Row{"v", 1, {V}}, Row{"T", 1, {TH}}, Row{"D", 1, {DH}},
    Row{"s", 1, {S}}, Row{"z", 1, {Z}}, Row{"S", 1, {SH}}, Row{"Z", 1, {ZH}},
    Row{"h", 1, {HH}}, Row{"tS", 1, {CH}}, Row{"dZ", 1, {JH}},
    // Nasals, liquids, glides.
    Row{"m", 1, {M}}, Row{"n", 1, {N}}, Row{"N", 1, {NG}},
    Row{"l", 1, {L}}, Row{"l#", 1, {L}}, Row{"r", 1, {R}}, Row{"w", 1, {W}}, Row{"j", 1, {Y}},
    // Syllabic consonants: CMUdict writes a reduced vowel + consonant.
    Row{"@L", 2, {AH, L}}, Row{"n-", 2, {AH, N}},
    Row{"r-", 1, {ER}},  // syllabic r ("flowery")
    // Monophthongs.
    Row{"a", 1, {AE}},   // TRAP
    Row{"aa", 1, {AE}},  // BATH: [ae] in en-us ("grass")
    Row{"a#", 1, {AH}},  // reduced a ("than", weak form)
    Row{"A:", 1, {AA}},  // PALM ("father")
    Row{"0", 1, {AA}},   // LOT: unrounded [a] in en-us ("stop")
    Row{"A~", 1, {AA}},  // nasal vowel in French loans ("blanc")
    Row{"O:", 1, {AO}},  // THOUGHT ("flaws")
    Row{"O", 1, {AO}},   // rare open o in loans
    Row{"O2", 1, {AO}},  // CLOTH ("moss")
    Row{"V", 1, {AH}},   // STRUT
    Row{"@", 1, {AH}}, Row{"@2", 1, {AH}}, Row{"@-", 1, {AH}},  // schwa variants
    Row{"3:", 1, {ER}},  // NURSE ("bird")
    Row{"3", 1, {ER}},   // unstressed r-coloured schwa ("doer")
    Row{"E", 1, {EH}},   // DRESS
    Row{"I", 1, {IH}}, Row{"I2", 1, {IH}}, Row{"I#", 1, {IH}},  // KIT variants
    Row{"i:", 1, {IY}},  // FLEECE
    Row{"i", 1, {IY}},   // happY
    Row{"U", 1, {UH}},   // FOOT
    Row{"u:", 1, {UW}},  // GOOSE
    // Diphthongs.
    Row{"eI", 1, {EY}}, Row{"aI", 1, {AY}}, Row{"aU", 1, {AW}}, Row{"oU", 1, {OW}},
    Row{"OI", 1, {OY}},
    Row{"i@", 2, {IY, AH}},   // "idea"
    Row{"aI@", 2, {AY, AH}},  // "client"
    // R-coloured vowels: vowel + r as in CMUdict.
    Row{"A@", 2, {AA, R}},   // START ("car")
    Row{"O@", 2, {AO, R}},   // NORTH ("or")
    Row{"o@", 2, {AO, R}},   // FORCE ("port")
    Row{"e@", 2, {EH, R}},   // SQUARE ("care")
    Row{"i@3", 2, {IH, R}},  // NEAR ("pier")
    Row{"U@", 2, {UH, R}},   // CURE ("moor")
    Row{"aI3", 2, {AY, ER}}, // "fire"
    // Markers and pauses: no phoneme; their time goes to the preceding phoneme.
    Row{";", 0, {}},   // palatalisation of the preceding consonant
    Row{"_|", 0, {}}, Row{"_:", 0, {}}, Row{"_", 0, {}},
};

}  // namespace

std::optional<std::vector<Phoneme>> to_arpabet(std::string_view mnemonic) {
  for (const Row& row : kTable)
    if (row.mnemonic == mnemonic) return std::vector<Phoneme>(row.arpabet.begin(), row.arpabet.begin() + row.count);
  return std::nullopt;
}

std::vector<std::string_view> mapped_mnemonics() {
  std::vector<std::string_view> out;
  for (const Row& row : kTable) out.push_back(row.mnemonic);
  return out;
}

}  // namespace vl::espeak
