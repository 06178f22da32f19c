// vl_build_word_lists: writes wordlists/test_words.txt and wordlists/practice_words.txt from the
// lexicon, SCOWL and the default viseme map, by the rule below, byte for byte reproducibly.
//
//   vl_build_word_lists -o wordlists      # lexicon and map from wordlists/, SCOWL from Debian
//
// The rule (repeated in both files' headers with the counts it produced):
//  1. candidates: lexicon words SCOWL lists among the common vocabulary (a words list of size
//     <= 35, kCommonVocabularySize), with exactly one pronunciation (no homographs such as
//     "lead"), no apostrophe, beginning with a consonant;
//  2. dropped: regular inflections (stem + s/es/d/ed or doubled consonant + ed, or f/fe -> ves,
//     where the stem is a lexicon word and the pronunciation is the stem's plus /s z ih-z/ or
//     /t d ih-d/: "thinks", "shopped", "knives"; "seed" goes too, as "see" + d);
//  3. dropped: function words (kFunctionWords: pronouns, determiners, quantifiers, prepositions,
//     conjunctions, auxiliaries and modals, wh-words, grammatical adverbs), except those
//     beginning with /dh/: English has almost no content words that do, so the /dh/ consonant
//     keeps its 4 (test) + 1 (practice) most common function words;
//  4. dropped: homophones: a candidate whose pronunciation another word of the common
//     vocabulary shares in any of its pronunciations ("write" and "right", "wait" and
//     "weight" both go): word-correct scoring would otherwise depend on spelling;
//  5. dropped by hand (kByHand): words that could offend or distress, and "french" (normally
//     capitalised);
//  6. per consonant, candidates ranked by SCOWL size (commonest first), then by the SHA-256 of
//     the word (hex): a reproducible pseudo-random order among equally common words;
//  7. the test list's 264 words are spread over the 9 classes of the default viseme map as
//     evenly as the candidates allow (one word at a time to the class with the fewest so far
//     that still has candidates beyond its 3 practice words; ties to the earlier class), and
//     within a class over its consonants the same way (each consonant the language allows
//     word-initially gets an equal share; /dh/ at most 4); each consonant takes its first words;
//  8. the practice list takes 3 more words per class, one from each of the class's consonants
//     in map order, round robin.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "scowl_index.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/phoneme.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/wordlists/lexicon.hpp"
#include "visemelab/wordlists/viseme_map.hpp"

namespace {

using vl::Phoneme;
using vl::Pronunciation;
using vl::wordlists_tools::ScowlIndex;

constexpr int kCommonVocabularySize = 35;
constexpr std::size_t kTestWords = 264;
constexpr std::size_t kPracticePerClass = 3;
constexpr std::size_t kDhTestWords = 4;

// Closed-class English words (monosyllables, any initial). Content words that double as
// prepositions ("round", "past", "near") are kept.
const std::set<std::string, std::less<>> kFunctionWords = {
    // pronouns and possessives
    "i", "me", "my", "mine", "you", "your", "yours", "ye", "thee", "thou", "thy", "thine", "he", "him", "his",
    "she", "her", "hers", "it", "its", "we", "us", "our", "ours", "they", "them", "their", "theirs",
    // determiners, quantifiers
    "a", "an", "the", "this", "that", "these", "those", "some", "any", "each", "both", "all", "few", "much",
    "more", "most", "such", "no", "none", "own",
    // wh-words
    "who", "whom", "whose", "which", "what", "when", "where", "why", "how", "whence",
    // prepositions and particles
    "at", "by", "for", "from", "in", "into", "of", "off", "on", "onto", "out", "per", "to", "up", "upon", "via",
    "with", "down", "through", "till", "since", "amid", "unto", "lest",
    // conjunctions
    "and", "but", "or", "nor", "yet", "if", "though", "as", "than", "so", "while", "whilst", "whether",
    // auxiliaries and modals
    "be", "is", "am", "are", "was", "were", "been", "do", "does", "did", "have", "has", "had", "shall",
    "should", "will", "would", "can", "could", "may", "might", "must", "ought",
    // grammatical adverbs, negation, answer particles, interjections
    "not", "there", "here", "then", "thus", "hence", "thence", "too", "very", "just", "else", "ever", "yes",
    "nay", "oh", "ah"};

const std::set<std::string, std::less<>> kByHand = {"hell", "kill", "rape", "whore", "french"};

// --- candidates ------------------------------------------------------------------------------

bool ends_with_phones(const Pronunciation& word, const Pronunciation& stem, std::initializer_list<Phoneme> tail) {
  if (word.size() != stem.size() + tail.size()) return false;
  return std::equal(stem.begin(), stem.end(), word.begin()) &&
         std::equal(tail.begin(), tail.end(), word.begin() + static_cast<std::ptrdiff_t>(stem.size()));
}

/// Rule 2: is `word` (pronounced `pron`) a regular inflection of a lexicon word?
bool is_inflection(const std::string& word, const Pronunciation& pron, const vl::Lexicon& lex) {
  using enum Phoneme;
  auto stem_fits = [&](const std::string& stem, bool plural) {
    if (stem.size() < 2) return false;
    for (const Pronunciation& s : lex.pronunciations(stem)) {
      if (plural ? ends_with_phones(pron, s, {S}) || ends_with_phones(pron, s, {Z}) || ends_with_phones(pron, s, {IH, Z})
                 : ends_with_phones(pron, s, {T}) || ends_with_phones(pron, s, {D}) || ends_with_phones(pron, s, {IH, D}))
        return true;
    }
    return false;
  };
  for (const auto& [suffix, plural] : {std::pair<std::string, bool>{"s", true}, {"es", true}, {"d", false}, {"ed", false}})
    if (word.size() > suffix.size() && word.ends_with(suffix) && stem_fits(word.substr(0, word.size() - suffix.size()), plural))
      return true;
  if (word.size() > 4 && word.ends_with("ed") && word[word.size() - 3] == word[word.size() - 4] &&
      stem_fits(word.substr(0, word.size() - 3), false))
    return true;
  if (word.ends_with("ves") && pron.size() >= 2 && pron.back() == Z && pron[pron.size() - 2] == V) {
    const std::string base = word.substr(0, word.size() - 3);
    for (const std::string& stem : {base + "f", base + "fe"})
      for (const Pronunciation& s : lex.pronunciations(stem))
        if (!s.empty() && s.back() == F && s.size() + 1 == pron.size() &&
            std::equal(s.begin(), s.end() - 1, pron.begin()))
          return true;
  }
  return false;
}

struct Candidate {
  std::string word;
  int scowl_size = 0;
  std::string hash;
};

struct Dropped {
  int homographs = 0, inflections = 0, function_words = 0, homophones = 0, by_hand = 0;
};

/// Rules 1-6: candidates per initial consonant, ranked.
std::map<Phoneme, std::vector<Candidate>> candidates(const vl::Lexicon& lex, const ScowlIndex& scowl, Dropped& d) {
  std::map<std::string, std::vector<std::string>> sharing;  // pronunciation -> common words with it
  for (const std::string& w : lex.words())
    if (scowl.word_size(w) <= kCommonVocabularySize)
      for (const Pronunciation& p : lex.pronunciations(w)) sharing[vl::to_string(p)].push_back(w);
  std::map<Phoneme, std::vector<Candidate>> out;
  for (const std::string& w : lex.words()) {
    const int size = scowl.word_size(w);
    const Pronunciation& p = *lex.pronunciation(w);
    if (size > kCommonVocabularySize || w.find('\'') != std::string::npos || !vl::is_consonant(p.front())) continue;
    if (lex.pronunciations(w).size() > 1) { ++d.homographs; continue; }
    if (is_inflection(w, p, lex)) { ++d.inflections; continue; }
    if (kFunctionWords.count(w) && p.front() != Phoneme::DH) { ++d.function_words; continue; }
    if (sharing[vl::to_string(p)].size() > 1) { ++d.homophones; continue; }
    if (kByHand.count(w)) { ++d.by_hand; continue; }
    out[p.front()].push_back({w, size, vl::sha256_hex(w)});
  }
  for (auto& [_, list] : out)
    std::sort(list.begin(), list.end(), [](const Candidate& a, const Candidate& b) {
      return std::tie(a.scowl_size, a.hash) < std::tie(b.scowl_size, b.hash);
    });
  return out;
}

/// Rule 7's even spread: `total` units one at a time to the bin with the fewest so far that is
/// below its capacity (ties to the earlier bin).
std::vector<std::size_t> spread_evenly(std::size_t total, const std::vector<std::size_t>& capacity, const std::string& what) {
  std::vector<std::size_t> n(capacity.size(), 0);
  for (std::size_t unit = 0; unit < total; ++unit) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < capacity.size(); ++i)
      if (n[i] < capacity[i] && (!best || n[i] < n[*best])) best = i;
    if (!best) throw vl::InputError(what, "not enough candidates for " + std::to_string(total) + " words");
    ++n[*best];
  }
  return n;
}

// --- output ----------------------------------------------------------------------------------

struct Selection {
  std::vector<std::string> test, practice;
  std::vector<std::vector<std::size_t>> test_per_consonant;  ///< [class][member]
  std::vector<std::vector<std::size_t>> available;            ///< candidates [class][member]
};

Selection select(const vl::VisemeMap& map, const std::map<Phoneme, std::vector<Candidate>>& cands) {
  auto list_of = [&](Phoneme p) -> const std::vector<Candidate>& {
    static const std::vector<Candidate> kNone;
    const auto it = cands.find(p);
    return it == cands.end() ? kNone : it->second;
  };
  auto test_capacity = [&](Phoneme p) {
    const std::size_t n = list_of(p).size();
    return p == Phoneme::DH ? std::min(n, kDhTestWords) : n;
  };
  Selection s;
  std::vector<std::size_t> class_capacity;
  for (const auto& c : map.classes()) {
    std::size_t cap = 0, all = 0;
    std::vector<std::size_t> avail;
    for (Phoneme p : c.phonemes) {
      cap += test_capacity(p);
      all += list_of(p).size();
      avail.push_back(list_of(p).size());
    }
    s.available.push_back(avail);
    // Leave 3 for practice; the practice words may come from any consonant of the class.
    class_capacity.push_back(std::min(cap, all >= kPracticePerClass ? all - kPracticePerClass : 0));
  }
  const auto per_class = spread_evenly(kTestWords, class_capacity, map.name());
  for (std::size_t k = 0; k < map.classes().size(); ++k) {
    const auto& members = map.classes()[k].phonemes;
    std::vector<std::size_t> cap;
    for (Phoneme p : members) cap.push_back(test_capacity(p));
    const auto per_consonant = spread_evenly(per_class[k], cap, map.classes()[k].name);
    s.test_per_consonant.push_back(per_consonant);
    std::vector<std::size_t> used = per_consonant;
    for (std::size_t m = 0; m < members.size(); ++m)
      for (std::size_t i = 0; i < per_consonant[m]; ++i) s.test.push_back(list_of(members[m])[i].word);
    for (std::size_t got = 0; got < kPracticePerClass;) {
      bool any = false;
      for (std::size_t m = 0; m < members.size() && got < kPracticePerClass; ++m)
        if (used[m] < list_of(members[m]).size()) {
          s.practice.push_back(list_of(members[m])[used[m]++].word);
          ++got;
          any = true;
        }
      if (!any) throw vl::InputError(map.classes()[k].name, "not enough candidates for the practice list");
    }
  }
  std::sort(s.test.begin(), s.test.end());
  std::sort(s.practice.begin(), s.practice.end());
  return s;
}

std::string rule_text(const vl::Lexicon& lex, const vl::VisemeMap& map, const ScowlIndex& scowl, const Dropped& d) {
  std::ostringstream o;
  o << "# Format: one lower-case word per line; '#' starts a comment; blank lines are ignored.\n"
    << "# Generated by vl_build_word_lists (wordlists/tools/build_word_lists.cpp; wordlists/README.md)\n"
    << "#   from lexicon.tsv (sha256 " << lex.sha256() << "),\n"
    << "#   SCOWL (" << scowl.file_count() << " lists, digest " << scowl.digest() << ")\n"
    << "#   and the viseme map '" << map.name() << "' (sha256 " << map.sha256() << ").\n"
    << "# Rule (not the seed's Bernstein & Eberhardt list; see wordlists/README.md):\n"
    << "#  1. candidates: lexicon words in a SCOWL words list of size <= " << kCommonVocabularySize
    << " (common vocabulary), one\n#     pronunciation, no apostrophe, consonant-initial;\n"
    << "#  2. dropped: " << d.homographs << " homographs (two pronunciations), " << d.inflections
    << " regular inflections of a lexicon word\n#     (spelling and pronunciation: thinks, shopped, knives), "
    << d.function_words << " function words (not /dh/-initial),\n#     " << d.homophones
    << " homophones of another common word (write/right: both go), " << d.by_hand
    << " by hand (could offend;\n#     french is normally capitalised);\n"
    << "#  3. per consonant ranked by SCOWL size, then by SHA-256 of the word;\n"
    << "#  4. " << kTestWords << " test words spread as evenly as the candidates allow over the classes, and\n"
    << "#     within a class over its consonants (/dh/: function words only, at most " << kDhTestWords << ");\n"
    << "#     practice: the next " << kPracticePerClass << " per class, one per consonant in turn.\n";
  return o.str();
}

std::string counts_text(const vl::VisemeMap& map, const Selection& s) {
  std::ostringstream o;
  o << "# Test words per class and initial consonant (candidates in brackets):\n";
  for (std::size_t k = 0; k < map.classes().size(); ++k) {
    std::size_t total = 0;
    std::string members;
    for (std::size_t m = 0; m < map.classes()[k].phonemes.size(); ++m) {
      total += s.test_per_consonant[k][m];
      members += " " + std::string(vl::arpabet(map.classes()[k].phonemes[m])) + " " +
                 std::to_string(s.test_per_consonant[k][m]) + " (" + std::to_string(s.available[k][m]) + ")";
    }
    o << "#   " << map.classes()[k].name << ": " << total << ":" << members << "\n";
  }
  return o.str();
}

std::string list_file(const std::string& title, const std::string& rule, const std::string& counts,
                      const std::vector<std::string>& words) {
  std::string out = title + rule + counts + "# Words are sorted alphabetically; presentation order is the experiment plan's.\n";
  for (const std::string& w : words) out += w + "\n";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes test_words.txt and practice_words.txt by the documented selection rule."};
  std::string lexicon = "wordlists/lexicon.tsv", visemes = "wordlists/visemes/default.json";
  std::string scowl_dir = "/usr/share/dict/scowl", output;
  app.add_option("--lexicon", lexicon, "Lexicon TSV")->capture_default_str();
  app.add_option("--visemes", visemes, "Viseme map whose classes are balanced")->capture_default_str();
  app.add_option("--scowl", scowl_dir, "SCOWL word-list directory")->capture_default_str();
  app.add_option("-o,--output", output, "Folder to write test_words.txt and practice_words.txt into")->required();
  app.footer("Example: vl_build_word_lists -o wordlists");
  CLI11_PARSE(app, argc, argv);
  try {
    const vl::Lexicon lex = vl::Lexicon::load(lexicon);
    const vl::VisemeMap map = vl::VisemeMap::load(visemes);
    const ScowlIndex scowl = ScowlIndex::read(scowl_dir);
    Dropped dropped;
    const Selection s = select(map, candidates(lex, scowl, dropped));
    const std::string rule = rule_text(lex, map, scowl, dropped), counts = counts_text(map, s);
    const std::filesystem::path dir(output);
    const std::string test = list_file(
        "# visemelab test word list: " + std::to_string(s.test.size()) +
            " common monosyllabic English content words, each beginning\n# with a consonant, spread evenly over "
            "the consonant viseme classes of the default map.\n",
        rule, counts, s.test);
    const std::string practice = list_file(
        "# visemelab practice word list: " + std::to_string(s.practice.size()) +
            " words chosen by the same rule, disjoint from test_words.txt\n# (the next " +
            std::to_string(kPracticePerClass) + " per class), for familiarising participants before a test.\n",
        rule, "", s.practice);
    vl::write_file_atomically(dir / "test_words.txt", test);
    vl::write_file_atomically(dir / "practice_words.txt", practice);
    std::cerr << "wrote " << (dir / "test_words.txt").string() << " (" << s.test.size() << " words) and "
              << (dir / "practice_words.txt").string() << " (" << s.practice.size() << ")\n";
    return 0;
  } catch (const vl::InputError& e) {
    std::cerr << e.what() << "\n";
    return vl::kExitBadInput;
  }
}
