// Internal to vl_build_lexicon: one entry of Festival's compiled CMU lexicon (festlex-cmu,
// cmudict-0.4.out), an s-expression per line:
//   ("stew" nil (((s t uw) 1)))   ->  word "stew", one syllable {s, t, uw}
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/common/error.hpp"
#include "visemelab/common/phoneme.hpp"

namespace vl::wordlists_tools {

struct FestivalEntry {
  std::string word;
  std::vector<std::vector<std::string>> syllables;  ///< Festival phones per syllable, stress dropped
};

/// Parses one line; throws InputError at `where` (with the column) if it is not an entry.
FestivalEntry parse_festival_entry(std::string_view line, const SourceLocation& where);

/// Festival phone -> ARPAbet Phoneme. cmudict-0.4 uses the 39 CMU phones plus `ax` (schwa),
/// which CMUdict proper writes `ah` (unstressed AH0). Throws InputError for anything else.
Phoneme arpabet_phone(const std::string& festival_phone, const SourceLocation& where);

}  // namespace vl::wordlists_tools
