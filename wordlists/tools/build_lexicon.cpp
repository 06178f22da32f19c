// vl_build_lexicon: rebuilds wordlists/lexicon.tsv from Debian's copy of the CMU Pronouncing
// Dictionary (festlex-cmu: cmudict-0.4 in Festival's lexicon format) and SCOWL (scowl), byte
// for byte.
//
//   vl_build_lexicon -o wordlists/lexicon.tsv        # all inputs at their Debian paths
//
// The lexicon is the set of responses the experiment accepts, so it should hold the ordinary
// one-syllable words a participant may type and nothing else. Rules, in the order applied (the
// output's header repeats them with the number of cmudict-0.4 entries each removed):
//  1. headwords spelled only with a-z: cmudict-0.4 writes the few names and acronyms it marks
//     with capitals ("Chaim", "VOL"), and entries with digits or punctuation are not words;
//  2. one syllable. Festival's entries are syllabified; one exception is merged (rule R below);
//  3. an ordinary English word: listed lower-case in a SCOWL words list (english, american or
//     british) of size <= 70 (kOrdinaryMaxSize, SCOWL's largest size meant for spell checking;
//     80 and 95 add the rare and obscure, among them many surnames: "brosch" and "klundt" are in
//     no list at all). This removes the surnames cmudict does not mark and unlisted
//     abbreviations ("inc", "corp", "yd", "oz", "zzzz");
//  4. not a name: a word SCOWL lists lower-case only above size 50 (kCommonMaxSize, the size of
//     wamerican/wbritish) but capitalised (proper-names or upper lists) at size <= 50 is a name
//     whose lower-case form is a rare word ("ben", "bach", "kent");
//  5. not an abbreviation: SCOWL lists it in an abbreviations list (any capitalisation) at a
//     size no larger than the size at which it lists the lower-case word ("ms", "sept", "conn");
//  6. no single letters other than the words "a", "i" and "o" (cmudict spells letter names);
//  7. a vowel in the pronunciation (vowel-less "syllables" are interjections or spellings).
// Rule R (r-coloured schwa): cmudict-0.4 gives "fire", "hour", "our", "wire", "choir" two
// syllables, /ay/ or /aw/ or /oy/ + /er/, while speakers (and most dictionaries' syllable
// counts) take them as one, and cmudict itself writes "tyre", "dire", "spire" as t ay r...
// An entry of two syllables whose first ends in one of those diphthongs and whose second is
// /er/ plus consonants only, and whose spelling, less a final s or d, is consonant letters
// (a "u" after "q" allowed) followed by "ire", "yre", "our" or "oir", is kept as one syllable
// with the /er/ written as /r/: fire f ay r, hours aw r z, tired t ay r d. Spellings with two
// vowel groups ("flower", "power", "buyer", "liar", "prior") stay two syllables. Liquids after
// diphthongs ("file", "mile", "oil", "owl", "foul") are one syllable in cmudict-0.4 already;
// its two-syllable /l/ words ("cruel", "fuel", "dual", "royal", "towel", "vowel") are spelt
// with two vowel groups and commonly counted as two, so they are not merged.
// Contractions (cmudict-0.4 has none): each contraction SCOWL lists at size <= 50 whose clitic
// is 'm, 'll, 'd, 've, 're or n't and whose host (the spelling before the apostrophe, before
// "n't" for n't) is a lexicon word: host's primary pronunciation + m, l, d, v, r or n t. The
// clitic adds no syllable after a vowel (I'm ay m, we'd w iy d, you're y uw r, they've
// dh ey v), nor n't after /r/ (aren't, weren't); after any other consonant it does (isn't,
// it'll, would've), so those are left out. Five n't forms and two others are not host + clitic
// and have their pronunciations from the table kIrregularContractions (don't d ow n t, ...).
// Phones: stress dropped, Festival's reduced vowel `ax` written as ARPAbet `ah` (CMUdict's own
// convention for schwa). Homographs keep every distinct pronunciation in dictionary order, the
// first being the primary one. Output: sorted by word (bytewise); nothing time- or
// machine-dependent, so reruns reproduce it.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "festival_entry.hpp"
#include "scowl_index.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/phoneme.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace {

using vl::Phoneme;
using vl::wordlists_tools::FestivalEntry;
using vl::wordlists_tools::ScowlIndex;

constexpr int kOrdinaryMaxSize = 70;     ///< rule 3
constexpr int kCommonMaxSize = 50;       ///< rule 4
constexpr int kContractionMaxSize = 50;  ///< contractions: SCOWL size, as common as wamerican

/// Contractions that are not host + clitic (the host is not the spelling before the
/// apostrophe, or there is none). Pronunciations as CMUdict 0.7 gives them, without stress.
const std::map<std::string, std::string>& irregular_contractions() {
  static const std::map<std::string, std::string> kTable = {
      {"ain't", "ey n t"},  {"can't", "k ae n t"}, {"don't", "d ow n t"}, {"ma'am", "m ae m"},
      {"shan't", "sh ae n t"}, {"won't", "w ow n t"}, {"y'all", "y ao l"}};
  return kTable;
}

bool all_lower_az(std::string_view w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return c >= 'a' && c <= 'z'; });
}

bool is_vowel_letter(char c) { return std::string_view("aeiouy").find(c) != std::string_view::npos; }

/// Rule R's spelling test: "fire", "fires", "hour", "choir", "squires" yes; "flower", "prior" no.
bool spelt_as_one_r_syllable(std::string_view w) {
  if (w.ends_with('s') || w.ends_with('d')) w.remove_suffix(1);
  for (std::string_view tail : {"ire", "yre", "our", "oir"}) {
    if (!w.ends_with(tail)) continue;
    const std::string_view onset = w.substr(0, w.size() - tail.size());
    for (std::size_t i = 0; i < onset.size(); ++i)
      if (is_vowel_letter(onset[i]) && !(onset[i] == 'u' && i > 0 && onset[i - 1] == 'q')) return false;
    return true;
  }
  return false;
}

/// Rule R: the one-syllable phones of a two-syllable diphthong + /er/ entry, or nothing.
std::optional<std::vector<std::string>> merged_r_syllable(const FestivalEntry& e) {
  if (e.syllables.size() != 2 || !spelt_as_one_r_syllable(e.word)) return std::nullopt;
  const auto& first = e.syllables[0];
  const auto& second = e.syllables[1];
  if (first.empty() || (first.back() != "ay" && first.back() != "aw" && first.back() != "oy")) return std::nullopt;
  if (second.empty() || second.front() != "er") return std::nullopt;
  std::vector<std::string> phones = first;
  phones.push_back("r");
  for (std::size_t i = 1; i < second.size(); ++i) {
    const auto p = vl::phoneme_from_arpabet(second[i]);
    if (!p || !vl::is_consonant(*p)) return std::nullopt;  // /er/ + consonants only
    phones.push_back(second[i]);
  }
  return phones;
}

struct Counts {
  int entries = 0, not_lower_az = 0, polysyllabic = 0, merged_r = 0, not_ordinary = 0, names = 0,
      abbreviations = 0, letters = 0, vowelless = 0, kept = 0;
  int contractions_listed = 0, contractions_kept = 0, contractions_syllabic = 0, contractions_other = 0;
};

using Entries = std::map<std::string, std::vector<vl::Pronunciation>>;  // sorted bytewise by word

void add(Entries& kept, const std::string& word, vl::Pronunciation pron) {
  auto& prons = kept[word];
  if (std::find(prons.begin(), prons.end(), pron) == prons.end()) prons.push_back(std::move(pron));
}

/// The contraction rule (see the file comment). Returns false (with the reason counted) when
/// the contraction is left out.
bool contraction_pronunciation(const std::string& word, const Entries& words, Counts& n, vl::Pronunciation& out) {
  if (const auto it = irregular_contractions().find(word); it != irregular_contractions().end()) {
    for (const char* p = it->second.c_str(); *p;) {
      const char* end = p;
      while (*end && *end != ' ') ++end;
      out.push_back(*vl::phoneme_from_arpabet(std::string_view(p, static_cast<std::size_t>(end - p))));
      p = *end ? end + 1 : end;
    }
    return true;
  }
  static const std::vector<std::pair<std::string, std::vector<Phoneme>>> kClitics = {
      {"n't", {Phoneme::N, Phoneme::T}}, {"'m", {Phoneme::M}},  {"'ll", {Phoneme::L}},
      {"'d", {Phoneme::D}},              {"'ve", {Phoneme::V}}, {"'re", {Phoneme::R}}};
  for (const auto& [clitic, phones] : kClitics) {
    if (!word.ends_with(clitic) || word.size() == clitic.size()) continue;
    const auto host = words.find(word.substr(0, word.size() - clitic.size()));
    if (host == words.end()) break;
    const vl::Pronunciation& h = host->second.front();
    const bool after_vowel = vl::is_vowel(h.back()) || (clitic == "n't" && h.back() == Phoneme::R);
    if (!after_vowel) {
      ++n.contractions_syllabic;
      return false;
    }
    out = h;
    out.insert(out.end(), phones.begin(), phones.end());
    return true;
  }
  ++n.contractions_other;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Rebuilds wordlists/lexicon.tsv from cmudict-0.4 (festlex-cmu) and SCOWL (scowl)."};
  std::string cmudict = "/usr/share/festival/dicts/cmu/cmudict-0.4.out";
  std::string scowl_dir = "/usr/share/dict/scowl";
  std::string output;
  app.add_option("--cmudict", cmudict, "Festival cmudict-0.4 lexicon")->capture_default_str();
  app.add_option("--scowl", scowl_dir, "SCOWL word-list directory")->capture_default_str();
  app.add_option("-o,--output", output, "lexicon TSV to write")->required();
  app.footer("Example: vl_build_lexicon -o wordlists/lexicon.tsv");
  CLI11_PARSE(app, argc, argv);

  try {
    const ScowlIndex scowl = ScowlIndex::read(scowl_dir);
    std::ifstream in(cmudict, std::ios::binary);
    if (!in) throw vl::InputError(cmudict, "cannot read (apt-get install festlex-cmu)");
    Entries kept;
    std::vector<std::string> merged_words;
    Counts n;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (line_no == 1 && line == "MNCL") continue;  // Festival's compiled-lexicon marker
      if (line.empty()) continue;
      const vl::SourceLocation where{cmudict, line_no};
      const FestivalEntry e = vl::wordlists_tools::parse_festival_entry(line, where);
      ++n.entries;
      if (!all_lower_az(e.word)) { ++n.not_lower_az; continue; }
      std::vector<std::string> phones;
      bool merged = false;
      if (e.syllables.size() == 1) {
        phones = e.syllables[0];
      } else if (auto m = merged_r_syllable(e)) {
        phones = std::move(*m);
        merged = true;
      } else {
        ++n.polysyllabic;
        continue;
      }
      const int word_size = scowl.word_size(e.word);
      if (word_size > kOrdinaryMaxSize) { ++n.not_ordinary; continue; }
      if (word_size > kCommonMaxSize && scowl.name_size(e.word) <= kCommonMaxSize) { ++n.names; continue; }
      if (scowl.abbreviation_size(e.word) <= word_size) { ++n.abbreviations; continue; }
      if (e.word.size() == 1 && e.word != "a" && e.word != "i" && e.word != "o") { ++n.letters; continue; }
      vl::Pronunciation pron;
      for (const std::string& ph : phones) pron.push_back(vl::wordlists_tools::arpabet_phone(ph, where));
      if (std::none_of(pron.begin(), pron.end(), vl::is_vowel)) { ++n.vowelless; continue; }
      if (merged) {
        ++n.merged_r;
        merged_words.push_back(e.word);
      }
      add(kept, e.word, std::move(pron));
    }

    // Contractions, after the words: their hosts must be in the lexicon.
    Entries contractions;
    for (const std::string& word : scowl.contractions_up_to(kContractionMaxSize)) {
      ++n.contractions_listed;
      vl::Pronunciation pron;
      if (contraction_pronunciation(word, kept, n, pron)) add(contractions, word, std::move(pron));
    }
    n.contractions_kept = static_cast<int>(contractions.size());
    for (auto& [word, prons] : contractions) kept.emplace(word, std::move(prons));

    std::ostringstream body;
    for (const auto& [word, prons] : kept)
      for (const auto& pron : prons) {
        body << word << '\t' << vl::to_string(pron) << '\n';
        ++n.kept;
      }
    std::string merged_list, contraction_list;
    for (const auto& w : merged_words) merged_list += (merged_list.empty() ? "" : " ") + w;
    for (const auto& [w, _] : contractions) contraction_list += (contraction_list.empty() ? "" : " ") + w;

    std::ostringstream out;
    out << "# visemelab lexicon: ordinary monosyllabic English words with ARPAbet pronunciations.\n"
        << "# Format: '#' lines are comments; every other line is  word<TAB>phonemes  where word is\n"
        << "#   lower-case a-z with apostrophes (contractions) and phonemes are lower-case ARPAbet (39\n"
        << "#   CMU phonemes, no stress digits) separated by single spaces. A word with several\n"
        << "#   pronunciations has several lines, consecutive, the first being its primary pronunciation.\n"
        << "#   Lines are sorted by word (bytewise).\n"
        << "# Generated by vl_build_lexicon (wordlists/tools/build_lexicon.cpp); do not edit by hand:\n"
        << "#   vl_build_lexicon -o wordlists/lexicon.tsv   (see wordlists/README.md)\n"
        << "# Sources (Debian 12 packages):\n"
        << "#   festlex-cmu  " << cmudict << "  sha256 " << vl::sha256_file(cmudict) << "\n"
        << "#   scowl        " << scowl_dir << "  " << scowl.file_count()
        << " english-/american-/british- lists, sha256 of their 'name sha256' lines " << scowl.digest() << "\n"
        << "# Selection, with the number of cmudict-0.4 entries each rule removed:\n"
        << "#   " << n.entries << " entries read\n"
        << "#   " << n.not_lower_az << " headwords not all a-z (capitalised names/acronyms, digits, punctuation)\n"
        << "#   " << n.polysyllabic << " not one syllable\n"
        << "#   " << n.not_ordinary << " not an ordinary word: in no SCOWL words list of size <= " << kOrdinaryMaxSize
        << " (mostly surnames)\n"
        << "#   " << n.names << " names: lower-case only above SCOWL size " << kCommonMaxSize
        << ", capitalised at size <= " << kCommonMaxSize << "\n"
        << "#   " << n.abbreviations << " abbreviations: in a SCOWL abbreviations list at a size <= the word's\n"
        << "#   " << n.letters << " single letters (other than a, i, o)\n"
        << "#   " << n.vowelless << " pronunciations without a vowel\n"
        << "# Kept as one syllable (diphthong + r-coloured schwa, spelt -ire/-yre/-our/-oir, /er/ written r), "
        << n.merged_r << ":\n#   " << merged_list << "\n"
        << "# Contractions (not in cmudict-0.4): " << n.contractions_listed << " in SCOWL contractions lists of size <= "
        << kContractionMaxSize << "; " << n.contractions_syllabic
        << " left out because the clitic adds a syllable (isn't, it'll), " << n.contractions_other
        << " with another clitic or no lexicon host; " << n.contractions_kept << " kept:\n#   " << contraction_list
        << "\n"
        << "# Phones: stress dropped; Festival's schwa 'ax' written 'ah'. Identical pronunciations of\n"
        << "#   homographs (e.g. noun and verb) merged.\n"
        << "# Result: " << n.kept << " lines, " << kept.size() << " words (" << n.contractions_kept
        << " of them contractions).\n";
    out << body.str();
    vl::write_file_atomically(output, out.str());
    std::cerr << "wrote " << output << ": " << n.kept << " lines, " << kept.size() << " words\n";
    return 0;
  } catch (const vl::InputError& e) {
    std::cerr << e.what() << "\n";
    return vl::kExitBadInput;
  }
}
