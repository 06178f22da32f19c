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

TEST(BundledLexicon, OrdinaryMonosyllabicWordsOfTheDocumentedSize) {
  const Lexicon& lex = Lexicon::bundled();
  // Measured by the builder (header "Result:"); the seed's lexicon had about 12,000 entries,
  // this one keeps only what an English word list of SCOWL size <= 70 knows.
  EXPECT_GE(lex.size(), 6500u);
  EXPECT_LE(lex.size(), 7000u);
  for (const std::string& w : lex.words())
    for (const Pronunciation& p : lex.pronunciations(w)) {
      int vowels = 0;
      for (Phoneme ph : p) vowels += is_vowel(ph) ? 1 : 0;
      EXPECT_EQ(vowels, 1) << w << ": " << to_string(p);  // one syllable = one vowel nucleus
    }
}

void expect_entries(const Lexicon& lex, const std::map<std::string, std::string>& expected) {
  for (const auto& [word, pron] : expected) {
    if (pron.empty()) {
      EXPECT_FALSE(lex.contains(word)) << word << " should not be in the lexicon";
    } else {
      ASSERT_TRUE(lex.contains(word)) << word;
      EXPECT_EQ(to_string(*lex.pronunciation(word)), pron) << word;
    }
  }
}

TEST(BundledLexicon, KnownEntries) {
  const Lexicon& lex = Lexicon::bundled();
  expect_entries(lex, {{"stew", "s t uw"}, {"the", "dh ah"}, {"a", "ah"},  // Festival's 'ax' written 'ah'
                       {"thought", "th ao t"}, {"shoe", "sh uw"}, {"judge", "jh ah jh"}, {"young", "y ah ng"},
                       {"vision", ""}});                                  // two syllables: absent
  // Homograph, cmudict order n, v, v_p: "lead" (metal) first, then "lead" (guide); the third,
  // identical to the first, is merged.
  ASSERT_EQ(lex.pronunciations("lead").size(), 2u);
  EXPECT_EQ(to_string(lex.pronunciations("lead")[0]), "l eh d");
  EXPECT_EQ(to_string(lex.pronunciations("lead")[1]), "l iy d");
}

TEST(BundledLexicon, NamesAbbreviationsAndUnlistedWordsAreOut) {
  const Lexicon& lex = Lexicon::bundled();
  // Surnames no word list knows, abbreviations, names whose lower-case form is rare (ben, bach),
  // and names cmudict capitalises.
  for (const char* w : {"brosch", "klundt", "schacht", "inc", "corp", "yd", "oz", "ms", "zzzz", "ben", "bach",
                        "kent", "fred", "chaim", "mrs"})
    EXPECT_FALSE(lex.contains(w)) << w;
  // Words that also are names stay ("bill", "brown"), and rare but ordinary words (size 70).
  for (const char* w : {"bill", "brown", "will", "mark", "thwart", "cusk"}) EXPECT_TRUE(lex.contains(w)) << w;
}

TEST(BundledLexicon, DiphthongPlusRColouredSchwaIsOneSyllable) {
  const Lexicon& lex = Lexicon::bundled();
  expect_entries(lex, {{"fire", "f ay r"}, {"hour", "aw r"}, {"our", "aw r"}, {"wire", "w ay r"}, {"tire", "t ay r"},
                       {"hire", "hh ay r"}, {"sour", "s aw r"}, {"flour", "f l aw r"}, {"choir", "k w ay r"},
                       {"fires", "f ay r z"}, {"tired", "t ay r d"},
                       // one syllable in cmudict-0.4 already
                       {"tyre", "t ay r"}, {"dire", "d ay r"}, {"file", "f ay l"}, {"oil", "oy l"}, {"owl", "aw l"},
                       // spelt with two vowel groups: two syllables, not merged
                       {"flower", ""}, {"power", ""}, {"buyer", ""}, {"liar", ""}, {"prior", ""}, {"cruel", ""},
                       {"royal", ""}});
}

TEST(BundledLexicon, MonosyllabicContractionsWithEitherApostrophe) {
  const Lexicon& lex = Lexicon::bundled();
  expect_entries(lex, {{"don't", "d ow n t"}, {"won't", "w ow n t"}, {"can't", "k ae n t"}, {"i'm", "ay m"},
                       {"i'll", "ay l"}, {"we'd", "w iy d"}, {"you're", "y uw r"}, {"they've", "dh ey v"},
                       {"aren't", "aa r n t"},
                       // the clitic makes a second syllable
                       {"isn't", ""}, {"it'll", ""}, {"wouldn't", ""}, {"would've", ""}});
  for (const char* typed : {"don't", "Don't", "DON\u2019T", "don\u2018t", " I\u2019m ", "you\u2019re"})
    EXPECT_TRUE(lex.contains(typed)) << typed;
  EXPECT_EQ(Lexicon::normalise(" Can\u2019t\t"), "can't");
  EXPECT_EQ(*lex.pronunciation("They\u2019ve"), *lex.pronunciation("they've"));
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

/// The generator, run on the committed lexicon and map, reproduces both committed lists.
TEST(BundledWordLists, RebuildingByTheDocumentedRuleIsByteIdentical) {
  const fs::path out = fs::path(::testing::TempDir()) / "word_lists_rebuilt";
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string cmd = std::string(VL_BUILD_WORD_LISTS) + " --lexicon " + (kDir / "lexicon.tsv").string() +
                          " --visemes " + (kDir / "visemes/default.json").string() + " -o " + out.string() +
                          " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"test_words.txt", "practice_words.txt"})
    EXPECT_TRUE(read_file(out / f) == read_file(kDir / f))
        << f << " does not follow its rule; run: vl_build_word_lists -o wordlists (wordlists/README.md)";
}

/// The properties the rule promises, checked on the files themselves.
TEST(BundledWordLists, ContentWordsWithoutHomophonesEveryConsonantBalancedClasses) {
  const Lexicon& lex = Lexicon::bundled();
  const VisemeMap map = VisemeMap::load(VisemeMap::default_path());
  const auto test = test_words(), practice = practice_words();
  EXPECT_EQ(test.size(), 264u);
  EXPECT_EQ(practice.size(), 27u);
  std::set<std::string> all(test.begin(), test.end());
  for (const std::string& w : practice) EXPECT_TRUE(all.insert(w).second) << w << " is in both lists";

  std::map<std::string, std::string> by_pronunciation;
  for (const std::string& w : all) {
    ASSERT_EQ(lex.pronunciations(w).size(), 1u) << w;
    const auto [it, fresh] = by_pronunciation.emplace(to_string(*lex.pronunciation(w)), w);
    EXPECT_TRUE(fresh) << w << " and " << it->second << " are homophones";
  }
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"write", "right"}, {"threw", "through"}, {"for", "four"}, {"wait", "weight"}})
    EXPECT_FALSE(all.count(a) && all.count(b)) << a << "/" << b;

  std::vector<int> per_class(map.classes().size(), 0);
  std::map<Phoneme, int> per_consonant;
  for (const std::string& w : test) {
    const Phoneme first = lex.pronunciation(w)->front();
    ASSERT_TRUE(is_consonant(first)) << w;
    ++per_class[*map.class_of(first)];
    ++per_consonant[first];
  }
  EXPECT_LE(*std::max_element(per_class.begin(), per_class.end()) - *std::min_element(per_class.begin(), per_class.end()), 1);
  // Every consonant English allows word-initially (all but zh and ng), at least 4 times.
  for (Phoneme p : all_phonemes())
    if (is_consonant(p) && p != Phoneme::ZH && p != Phoneme::NG) {
      EXPECT_GE(per_consonant[p], 4) << arpabet(p);
    }
  // Function words: only /dh/ words, at most 4 in the test list.
  for (const char* f : {"for", "with", "when", "what", "which", "would", "could", "should", "there", "then", "they"})
    if (all.count(f)) {
      EXPECT_EQ(lex.pronunciation(f)->front(), Phoneme::DH) << f;
    }
  EXPECT_LE(per_consonant[Phoneme::DH], 4);
}

}  // namespace
}  // namespace vl
