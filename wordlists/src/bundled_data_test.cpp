// Checks of the committed data in wordlists/: the lexicon is reproducible from its Debian
// sources and well formed, the word lists meet the requirements, every viseme map is
// complete.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <sys/wait.h>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/phoneme.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/wordlists/lexicon.hpp"
#include "visemelab/wordlists/viseme_map.hpp"
#include "visemelab/wordlists/word_list.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;
const fs::path kDir = VL_WORDLISTS_DIR;

TEST(BundledLexicon, RebuildingFromDebianSourcesIsByteIdentical) {
  const fs::path out = fs::path(::testing::TempDir()) / "lexicon_rebuilt.tsv";
  fs::remove(out);
  const std::string cmd = std::string(VL_BUILD_LEXICON) + " -o " + out.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string rebuilt = read_file(out);
  const std::string committed = read_file(kDir / "lexicon.tsv");
  EXPECT_EQ(rebuilt.size(), committed.size());
  EXPECT_TRUE(rebuilt == committed) << "run: vl_build_lexicon -o wordlists/lexicon.tsv";
}

TEST(BundledLexicon, BuilderRejectsMalformedSourceAndLeavesNoOutput) {
  const fs::path dir = ::testing::TempDir();
  const fs::path bad = dir / "bad_cmudict.out", out = dir / "lexicon_from_bad.tsv", log = dir / "builder.log";
  std::ofstream(bad) << "MNCL\n(\"stew\" nil (((s t uw) 1)))\n(\"bat\" nil (((b ae t) 1))\n";
  fs::remove(out);
  const std::string cmd = std::string(VL_BUILD_LEXICON) + " --cmudict " + bad.string() + " -o " + out.string() +
                          " 2>" + log.string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_THAT(read_file(log), ::testing::HasSubstr(bad.string() + ":3: missing ')'"));
}

TEST(BundledLexicon, MonosyllabicWordsWithPlausibleSize) {
  const Lexicon& lex = Lexicon::bundled();
  EXPECT_GE(lex.size(), 10000u);
  EXPECT_LE(lex.size(), 14000u);
  for (const std::string& w : lex.words())
    for (const Pronunciation& p : lex.pronunciations(w)) {
      int vowels = 0;
      for (Phoneme ph : p) vowels += is_vowel(ph) ? 1 : 0;
      EXPECT_EQ(vowels, 1) << w << ": " << to_string(p);  // one syllable = one vowel nucleus
    }
}

TEST(BundledLexicon, KnownEntries) {
  const Lexicon& lex = Lexicon::bundled();
  const std::map<std::string, std::string> expected = {
      {"stew", "s t uw"}, {"the", "dh ah"}, {"a", "ah"},  // Festival's 'ax' written 'ah'
      {"thought", "th ao t"}, {"shoe", "sh uw"}, {"judge", "jh ah jh"}, {"young", "y ah ng"},
      {"vision", ""}};                                     // two syllables: absent
  for (const auto& [word, pron] : expected) {
    if (pron.empty()) {
      EXPECT_FALSE(lex.contains(word)) << word;
    } else {
      ASSERT_TRUE(lex.contains(word)) << word;
      EXPECT_EQ(to_string(*lex.pronunciation(word)), pron) << word;
    }
  }
  // Homograph, cmudict order n, v, v_p: "lead" (metal) first, then "lead" (guide); the third,
  // identical to the first, is merged.
  ASSERT_EQ(lex.pronunciations("lead").size(), 2u);
  EXPECT_EQ(to_string(lex.pronunciations("lead")[0]), "l eh d");
  EXPECT_EQ(to_string(lex.pronunciations("lead")[1]), "l iy d");
  for (const char* name : {"fred", "chaim", "mrs"}) EXPECT_FALSE(lex.contains(name)) << name;
}

// --- viseme maps ---------------------------------------------------------------------------

TEST(BundledVisemeMaps, EveryMapPlacesEveryConsonantExactlyOnce) {
  int maps = 0;
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(kDir / "visemes")) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const VisemeMap map = VisemeMap::load(entry.path());  // throws on a missing or doubled consonant
    ++maps;
    names.insert(map.name());
    EXPECT_FALSE(map.source().empty());
    std::map<std::size_t, int> members;
    for (Phoneme p : all_phonemes()) {
      if (is_consonant(p)) {
        ASSERT_TRUE(map.class_of(p).has_value()) << arpabet(p);
        ++members[*map.class_of(p)];
      } else {
        EXPECT_FALSE(map.class_of(p).has_value()) << arpabet(p);
      }
    }
    int total = 0;
    for (std::size_t k = 0; k < map.classes().size(); ++k) {
      EXPECT_EQ(members[k], static_cast<int>(map.classes()[k].phonemes.size()));
      total += members[k];
    }
    EXPECT_EQ(total, 24);
  }
  EXPECT_GE(maps, 3);
  EXPECT_GE(names.size(), 3u);  // the default plus at least two published alternatives
}

TEST(BundledVisemeMaps, DefaultIsWaldenNineClasses) {
  const VisemeMap map = VisemeMap::load(VisemeMap::default_path());
  EXPECT_EQ(map.name(), "walden1977");
  EXPECT_EQ(map.classes().size(), 9u);
  EXPECT_THAT(map.source(), ::testing::HasSubstr("Walden"));
  EXPECT_EQ(map.class_of(Phoneme::P), map.class_of(Phoneme::M));
  EXPECT_NE(map.class_of(Phoneme::W), map.class_of(Phoneme::R));
  EXPECT_EQ(map.class_of(Phoneme::CH), map.class_of(Phoneme::SH));
}

// --- word lists --------------------------------------------------------------------------------

std::vector<std::string> test_words() { return load_word_list(kDir / "test_words.txt"); }
std::vector<std::string> practice_words() { return load_word_list(kDir / "practice_words.txt"); }

TEST(BundledWordLists, TestListCoversEveryDefaultClassWithTwelveWords) {
  const Lexicon& lex = Lexicon::bundled();
  const VisemeMap map = VisemeMap::load(VisemeMap::default_path());
  const auto words = test_words();
  EXPECT_EQ(words.size(), 264u);
  std::vector<int> per_class(map.classes().size(), 0);
  for (const std::string& w : words) {
    const Pronunciation* p = lex.pronunciation(w);
    ASSERT_NE(p, nullptr) << w << " is not in the lexicon";
    ASSERT_TRUE(is_consonant(p->front())) << w << " begins with " << arpabet(p->front());
    ++per_class[*map.class_of(p->front())];
  }
  for (std::size_t k = 0; k < per_class.size(); ++k)
    EXPECT_GE(per_class[k], 12) << "class " << map.classes()[k].name;
}

TEST(BundledWordLists, PracticeListIsDisjointConsonantInitialLexiconWords) {
  const Lexicon& lex = Lexicon::bundled();
  const auto test = test_words();
  const std::set<std::string> test_set(test.begin(), test.end());
  const auto practice = practice_words();
  EXPECT_GE(practice.size(), 20u);
  for (const std::string& w : practice) {
    EXPECT_FALSE(test_set.count(w)) << w << " is in both lists";
    const Pronunciation* p = lex.pronunciation(w);
    ASSERT_NE(p, nullptr) << w;
    EXPECT_TRUE(is_consonant(p->front())) << w;
  }
}

/// Recomputes the selection documented at the top of test_words.txt from SCOWL size 10, the
/// lexicon and the default map, and compares it with both committed lists.
TEST(BundledWordLists, ListsFollowTheDocumentedSelection) {
  const Lexicon& lex = Lexicon::bundled();
  const VisemeMap map = VisemeMap::load(VisemeMap::default_path());
  std::set<std::string> common;
  for (const char* f : {"/usr/share/dict/scowl/english-words.10", "/usr/share/dict/scowl/american-words.10"}) {
    std::ifstream in(f);
    ASSERT_TRUE(in) << f << " (apt-get install scowl)";
    for (std::string line; std::getline(in, line);) common.insert(line);
  }
  const std::set<std::string> by_hand = {"hell", "kill", "re", "read", "french"};
  std::set<std::string> candidates;
  for (const std::string& w : lex.words())
    if (common.count(w) && lex.pronunciations(w).size() == 1 && is_consonant(lex.pronunciation(w)->front()))
      candidates.insert(w);
  // An inflection of any candidate (even one dropped by hand: "kills") is dropped.
  const auto inflection = [&](const std::string& w) {
    for (const std::string suffix : {"s", "es", "d", "ed"})
      if (w.size() > suffix.size() && w.ends_with(suffix) && candidates.count(w.substr(0, w.size() - suffix.size())))
        return true;
    return w.size() > 4 && w.ends_with("ed") && w[w.size() - 3] == w[w.size() - 4] &&
           candidates.count(w.substr(0, w.size() - 3));
  };
  std::vector<std::vector<std::string>> by_class(map.classes().size());
  for (const std::string& w : candidates)
    if (!inflection(w) && !by_hand.count(w)) by_class[*map.class_of(lex.pronunciation(w)->front())].push_back(w);
  std::size_t total = 0;
  for (auto& c : by_class) {
    std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return sha256_hex(a) < sha256_hex(b); });
    total += c.size();
  }
  // Quotas: 12 each plus a proportional share of the rest, largest remainder first.
  const std::size_t n = 264, base = 12, rest = n - base * by_class.size();
  std::vector<std::size_t> quota(by_class.size());
  std::vector<std::pair<double, std::size_t>> remainders;
  std::size_t assigned = 0;
  for (std::size_t k = 0; k < by_class.size(); ++k) {
    const double share = static_cast<double>(rest) * static_cast<double>(by_class[k].size()) / static_cast<double>(total);
    quota[k] = base + static_cast<std::size_t>(share);
    assigned += quota[k];
    remainders.push_back({-(share - static_cast<double>(static_cast<std::size_t>(share))), k});
  }
  std::sort(remainders.begin(), remainders.end());
  for (std::size_t i = 0; assigned < n; ++i, ++assigned) ++quota[remainders[i].second];
  std::vector<std::string> expected_test, expected_practice;
  for (std::size_t k = 0; k < by_class.size(); ++k) {
    ASSERT_GE(by_class[k].size(), quota[k] + 3) << map.classes()[k].name;
    expected_test.insert(expected_test.end(), by_class[k].begin(), by_class[k].begin() + quota[k]);
    expected_practice.insert(expected_practice.end(), by_class[k].begin() + quota[k], by_class[k].begin() + quota[k] + 3);
  }
  std::sort(expected_test.begin(), expected_test.end());
  std::sort(expected_practice.begin(), expected_practice.end());
  // On a mismatch, the expected lists are written out for regenerating the files by the rule.
  const auto check = [](const std::vector<std::string>& actual, const std::vector<std::string>& expected,
                        const std::string& name) {
    if (actual == expected) return;
    const fs::path out = fs::path(::testing::TempDir()) / ("expected_" + name);
    std::ofstream f(out);
    for (const std::string& w : expected) f << w << '\n';
    ADD_FAILURE() << name << " does not follow its documented selection; the expected words are in " << out;
  };
  check(test_words(), expected_test, "test_words.txt");
  check(practice_words(), expected_practice, "practice_words.txt");
}

}  // namespace
}  // namespace vl
