#include "visemelab/common/phoneme.hpp"

#include <algorithm>
#include <cctype>

namespace vl {
namespace {

struct PhonemeInfo {
  Phoneme phoneme;
  std::string_view name;
  bool vowel;
};

// One row per phoneme, in enum order: the single table every conversion reads.
constexpr std::array<PhonemeInfo, kPhonemeCount> kTable{{
    {Phoneme::AA, "aa", true}, {Phoneme::AE, "ae", true}, {Phoneme::AH, "ah", true},
    {Phoneme::AO, "ao", true}, {Phoneme::AW, "aw", true}, {Phoneme::AY, "ay", true},
    {Phoneme::B, "b", false},  {Phoneme::CH, "ch", false}, {Phoneme::D, "d", false},
    {Phoneme::DH, "dh", false}, {Phoneme::EH, "eh", true}, {Phoneme::ER, "er", true},
    {Phoneme::EY, "ey", true}, {Phoneme::F, "f", false},  {Phoneme::G, "g", false},
    {Phoneme::HH, "hh", false}, {Phoneme::IH, "ih", true}, {Phoneme::IY, "iy", true},
    {Phoneme::JH, "jh", false}, {Phoneme::K, "k", false}, {Phoneme::L, "l", false},
    {Phoneme::M, "m", false},  {Phoneme::N, "n", false},  {Phoneme::NG, "ng", false},
    {Phoneme::OW, "ow", true}, {Phoneme::OY, "oy", true}, {Phoneme::P, "p", false},
    {Phoneme::R, "r", false},  {Phoneme::S, "s", false},  {Phoneme::SH, "sh", false},
    {Phoneme::T, "t", false},  {Phoneme::TH, "th", false}, {Phoneme::UH, "uh", true},
    {Phoneme::UW, "uw", true}, {Phoneme::V, "v", false},  {Phoneme::W, "w", false},
    {Phoneme::Y, "y", false},  {Phoneme::Z, "z", false},  {Phoneme::ZH, "zh", false},
    {Phoneme::SIL, "sil", false},
}};

}  // namespace

const std::array<Phoneme, kPhonemeCount>& all_phonemes() {
  static const std::array<Phoneme, kPhonemeCount> all = [] {
    std::array<Phoneme, kPhonemeCount> a{};
    for (std::size_t i = 0; i < kPhonemeCount; ++i) a[i] = kTable[i].phoneme;
    return a;
  }();
  return all;
}

std::string_view arpabet(Phoneme p) { return kTable[index(p)].name; }

std::optional<Phoneme> phoneme_from_arpabet(std::string_view text, bool allow_silence_aliases) {
  std::string key;
  for (char ch : text) key += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (!key.empty() && (key.back() == '0' || key.back() == '1' || key.back() == '2')) key.pop_back();
  if (allow_silence_aliases && (key.empty() || key == "sp" || key == "sil" || key == "pau" || key == "spn"))
    return Phoneme::SIL;
  for (const auto& row : kTable)
    if (row.name == key && (row.phoneme != Phoneme::SIL || allow_silence_aliases || key == "sil"))
      return row.phoneme;
  return std::nullopt;
}

bool is_vowel(Phoneme p) { return kTable[index(p)].vowel; }
bool is_consonant(Phoneme p) { return p != Phoneme::SIL && !kTable[index(p)].vowel; }

std::string to_string(const std::vector<Phoneme>& phonemes) {
  std::string out;
  for (Phoneme p : phonemes) {
    if (!out.empty()) out += ' ';
    out += arpabet(p);
  }
  return out;
}

}  // namespace vl
