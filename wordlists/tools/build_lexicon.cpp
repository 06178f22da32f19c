// vl_build_lexicon: rebuilds wordlists/lexicon.tsv from Debian's copy of the CMU Pronouncing
// Dictionary (festlex-cmu: cmudict-0.4 in Festival's lexicon format), byte for byte.
//
//   vl_build_lexicon -o wordlists/lexicon.tsv        # all inputs at their Debian paths
//
// What it keeps (the rules are repeated in the output's header, with the counts they produced):
//  1. headwords spelled only with a-z: cmudict-0.4 writes the few names and acronyms it marks
//     with capitals ("Chaim", "VOL"), and entries with digits, apostrophes or other punctuation
//     are not ordinary words;
//  2. one syllable exactly (Festival's entries are syllabified);
//  3. not a name or abbreviation, judged by word lists in two tiers. First wamerican
//     (/usr/share/dict/words, SCOWL size 50): a word it lists only capitalised is a name
//     ("Fred"), one it lists lower-case is a word. Words wamerican does not know at all are
//     judged by all of SCOWL (sizes 10-95): dropped if listed capitalised (proper-names,
//     upper lists) or as an abbreviation, and in no SCOWL words list lower-case. (SCOWL's
//     rarest sizes list e.g. "ben" and "bach" as words, so it cannot overrule wamerican.)
//  4. no single letters other than the words "a", "i" and "o" (cmudict spells letter names);
//  5. a vowel in the pronunciation: the few vowel-less "syllables" are spelt-out abbreviations
//     or interjections ("fs" f s, "gnc", "hmmm" hh m, "ths").
// Phones: stress dropped (Festival keeps stress per syllable anyway), Festival's reduced vowel
// `ax` written as ARPAbet `ah` (CMUdict's own convention for schwa). Homographs keep every
// distinct pronunciation in dictionary order, the first being the primary one.
// Output: sorted by word (bytewise); nothing time- or machine-dependent, so reruns reproduce it.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/phoneme.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace fs = std::filesystem;

namespace {

// --- Festival lexicon entries: one s-expression per line -----------------------------------

/// A parsed s-expression: an atom (text, possibly a quoted string) or a list.
struct SExpr {
  bool is_list = false;
  std::string atom;
  std::vector<SExpr> items;
};

class SExprParser {
 public:
  SExprParser(std::string_view text, const vl::SourceLocation& where) : text_(text), where_(where) {}

  SExpr parse_all() {
    SExpr e = parse();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected text after the entry");
    return e;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw vl::InputError(where_, problem + " (column " + std::to_string(pos_ + 1) + ")");
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  SExpr parse() {
    skip_space();
    if (pos_ >= text_.size()) fail("unexpected end of line");
    SExpr e;
    const char c = text_[pos_];
    if (c == '(') {
      e.is_list = true;
      ++pos_;
      for (;;) {
        skip_space();
        if (pos_ >= text_.size()) fail("missing ')'");
        if (text_[pos_] == ')') { ++pos_; break; }
        e.items.push_back(parse());
      }
    } else if (c == ')') {
      fail("unexpected ')'");
    } else if (c == '"') {
      ++pos_;
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) ++pos_;
        e.atom += text_[pos_++];
      }
      if (pos_ >= text_.size()) fail("unterminated string");
      ++pos_;
    } else {
      while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
             text_[pos_] != '(' && text_[pos_] != ')')
        e.atom += text_[pos_++];
    }
    return e;
  }

  std::string_view text_;
  vl::SourceLocation where_;
  std::size_t pos_ = 0;
};

struct FestivalEntry {
  std::string word;
  std::vector<std::vector<std::string>> syllables;  ///< phones per syllable, stress dropped
};

/// ("stew" nil (((s t uw) 1)))  ->  word "stew", one syllable {s, t, uw}.
FestivalEntry parse_entry(std::string_view line, const vl::SourceLocation& where) {
  const SExpr e = SExprParser(line, where).parse_all();
  if (!e.is_list || e.items.size() != 3 || e.items[0].is_list || !e.items[2].is_list)
    throw vl::InputError(where, "expected (\"word\" pos (syllables...))");
  FestivalEntry out;
  out.word = e.items[0].atom;
  for (const SExpr& syl : e.items[2].items) {
    if (!syl.is_list || syl.items.size() != 2 || !syl.items[0].is_list || syl.items[1].is_list)
      throw vl::InputError(where, "expected a syllable ((phones...) stress)");
    std::vector<std::string> phones;
    for (const SExpr& ph : syl.items[0].items) {
      if (ph.is_list) throw vl::InputError(where, "a phone must be an atom");
      phones.push_back(ph.atom);
    }
    out.syllables.push_back(std::move(phones));
  }
  return out;
}

/// Festival phone -> ARPAbet Phoneme. cmudict-0.4 uses the 39 CMU phones plus `ax` (schwa),
/// which CMUdict proper writes `ah` (unstressed AH0).
vl::Phoneme arpabet_phone(const std::string& festival_phone, const vl::SourceLocation& where) {
  const std::string name = festival_phone == "ax" ? "ah" : festival_phone;
  const auto p = vl::phoneme_from_arpabet(name);
  if (!p || *p == vl::Phoneme::SIL) throw vl::InputError(where, "unknown phone '" + festival_phone + "'");
  return *p;
}

// --- Evidence from word lists ------------------------------------------------------------

bool all_lower_az(std::string_view w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return c >= 'a' && c <= 'z'; });
}

/// "Fred" -> "fred", "AIDS" -> "aids"; "" unless the text is letters only with a capital.
std::string lowered_if_capitalised(std::string_view w) {
  if (w.empty() || !std::isupper(static_cast<unsigned char>(w[0]))) return {};
  std::string out;
  for (char c : w) {
    if (!std::isalpha(static_cast<unsigned char>(c)) || static_cast<unsigned char>(c) >= 0x80) return {};
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

struct Evidence {
  std::set<std::string> ordinary;       ///< listed lower-case in a list of ordinary words
  std::set<std::string> name;           ///< listed capitalised
  std::set<std::string> abbreviation;   ///< listed as an abbreviation
};

enum class ListKind { Words, Names, Abbreviations };

void read_list(const fs::path& path, ListKind kind, Evidence& ev) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw vl::InputError(path.string(), "cannot read word list");
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (all_lower_az(line)) {
      if (kind == ListKind::Words) ev.ordinary.insert(line);
      else if (kind == ListKind::Abbreviations) ev.abbreviation.insert(line);
      // a lower-case line in a names list ("de", "van") says nothing either way
    } else if (std::string low = lowered_if_capitalised(line); !low.empty()) {
      if (kind == ListKind::Abbreviations) ev.abbreviation.insert(low);
      else ev.name.insert(low);
    }
  }
}

/// SCOWL files are named <variety>-<category>.<size>; the American and common English ones
/// are read, every size (10 = most common ... 95 = rarest).
std::vector<std::pair<fs::path, ListKind>> scowl_lists(const fs::path& dir) {
  std::vector<std::pair<fs::path, ListKind>> out;
  if (!fs::is_directory(dir)) throw vl::InputError(dir.string(), "SCOWL directory not found (apt-get install scowl)");
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string f = entry.path().filename().string();
    for (const char* variety : {"english-", "american-"}) {
      if (f.rfind(variety, 0) != 0) continue;
      const std::string rest = f.substr(std::string(variety).size());
      if (rest.rfind("words.", 0) == 0) out.emplace_back(entry.path(), ListKind::Words);
      else if (rest.rfind("proper-names.", 0) == 0 || rest.rfind("upper.", 0) == 0)
        out.emplace_back(entry.path(), ListKind::Names);
      else if (rest.rfind("abbreviations.", 0) == 0) out.emplace_back(entry.path(), ListKind::Abbreviations);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Counts {
  int entries = 0, not_lower_az = 0, polysyllabic = 0, names_wamerican = 0, names_scowl = 0, abbreviations = 0, letters = 0, vowelless = 0, kept = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Rebuilds wordlists/lexicon.tsv from cmudict-0.4 (festlex-cmu), wamerican and SCOWL."};
  std::string cmudict = "/usr/share/festival/dicts/cmu/cmudict-0.4.out";
  std::string words = "/usr/share/dict/words";
  std::string scowl = "/usr/share/dict/scowl";
  std::string output;
  app.add_option("--cmudict", cmudict, "Festival cmudict-0.4 lexicon")->capture_default_str();
  app.add_option("--words", words, "wamerican word list")->capture_default_str();
  app.add_option("--scowl", scowl, "SCOWL word-list directory")->capture_default_str();
  app.add_option("-o,--output", output, "lexicon TSV to write")->required();
  app.footer("Example: vl_build_lexicon -o wordlists/lexicon.tsv");
  CLI11_PARSE(app, argc, argv);

  try {
    Evidence wamerican, ev;
    read_list(words, ListKind::Words, wamerican);  // lower-case lines are words, capitalised ones names
    const auto lists = scowl_lists(scowl);
    std::string scowl_digest_input;
    for (const auto& [path, kind] : lists) {
      read_list(path, kind, ev);
      scowl_digest_input += path.filename().string() + " " + vl::sha256_file(path) + "\n";
    }

    std::ifstream in(cmudict, std::ios::binary);
    if (!in) throw vl::InputError(cmudict, "cannot read (apt-get install festlex-cmu)");
    std::map<std::string, std::vector<vl::Pronunciation>> kept;  // sorted bytewise by word
    Counts n;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (line_no == 1 && line == "MNCL") continue;  // Festival's compiled-lexicon marker
      if (line.empty()) continue;
      const vl::SourceLocation where{cmudict, line_no};
      const FestivalEntry e = parse_entry(line, where);
      ++n.entries;
      if (!all_lower_az(e.word)) { ++n.not_lower_az; continue; }
      if (e.syllables.size() != 1) { ++n.polysyllabic; continue; }
      if (wamerican.ordinary.count(e.word)) {
        // an ordinary word
      } else if (wamerican.name.count(e.word)) {
        ++n.names_wamerican;
        continue;
      } else if (!ev.ordinary.count(e.word)) {
        if (ev.name.count(e.word)) { ++n.names_scowl; continue; }
        if (ev.abbreviation.count(e.word)) { ++n.abbreviations; continue; }
      }
      if (e.word.size() == 1 && e.word != "a" && e.word != "i" && e.word != "o") { ++n.letters; continue; }
      vl::Pronunciation pron;
      for (const std::string& ph : e.syllables[0]) pron.push_back(arpabet_phone(ph, where));
      if (std::none_of(pron.begin(), pron.end(), vl::is_vowel)) { ++n.vowelless; continue; }
      auto& prons = kept[e.word];
      if (std::find(prons.begin(), prons.end(), pron) == prons.end()) prons.push_back(std::move(pron));
    }

    std::ostringstream body;
    for (const auto& [word, prons] : kept)
      for (const auto& pron : prons) {
        body << word << '\t' << vl::to_string(pron) << '\n';
        ++n.kept;
      }

    std::ostringstream out;
    out << "# visemelab lexicon: monosyllabic English words with ARPAbet pronunciations.\n"
        << "# Format: '#' lines are comments; every other line is  word<TAB>phonemes  where word is\n"
        << "#   lower-case a-z and phonemes are lower-case ARPAbet (39 CMU phonemes, no stress digits)\n"
        << "#   separated by single spaces. A word with several pronunciations has several lines,\n"
        << "#   consecutive, the first being its primary pronunciation. Lines are sorted by word.\n"
        << "# Generated by vl_build_lexicon (wordlists/tools/build_lexicon.cpp); do not edit by hand:\n"
        << "#   vl_build_lexicon -o wordlists/lexicon.tsv   (see wordlists/README.md)\n"
        << "# Sources (Debian 12 packages):\n"
        << "#   festlex-cmu  " << cmudict << "  sha256 " << vl::sha256_file(cmudict) << "\n"
        << "#   wamerican    " << words << "  sha256 " << vl::sha256_file(words) << "\n"
        << "#   scowl        " << scowl << "  " << lists.size()
        << " lists, sha256 of their 'name sha256' lines " << vl::sha256_hex(scowl_digest_input) << "\n"
        << "# Selection, with the number of cmudict-0.4 entries each rule removed:\n"
        << "#   " << n.entries << " entries read\n"
        << "#   " << n.not_lower_az << " headwords not all a-z (capitalised names/acronyms, digits, punctuation)\n"
        << "#   " << n.polysyllabic << " not exactly one syllable\n"
        << "#   " << n.names_wamerican << " names: listed only capitalised in wamerican\n"
        << "#   " << n.names_scowl << " names: not in wamerican, listed only capitalised in SCOWL\n"
        << "#   " << n.abbreviations << " abbreviations: not in wamerican, only in SCOWL abbreviations lists\n"
        << "#   " << n.letters << " single letters (other than a, i, o)\n"
        << "#   " << n.vowelless << " pronunciations without a vowel (spelt-out abbreviations such as 'fs')\n"
        << "# Phones: stress dropped; Festival's schwa 'ax' written 'ah'. Identical pronunciations of\n"
        << "#   homographs (e.g. noun and verb) merged.\n"
        << "# Result: " << n.kept << " lines, " << kept.size() << " words.\n"
        << "# Known weakness: cmudict marks few names, so uncapitalised surnames that no word list\n"
        << "#   knows either way (e.g. 'schacht') remain.\n";
    out << body.str();
    vl::write_file_atomically(output, out.str());
    std::cerr << "wrote " << output << ": " << n.kept << " lines, " << kept.size() << " words\n";
    return 0;
  } catch (const vl::InputError& e) {
    std::cerr << e.what() << "\n";
    return vl::kExitBadInput;
  }
}
