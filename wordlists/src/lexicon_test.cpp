#include "visemelab/wordlists/lexicon.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_files.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl {
namespace {

using ::testing::HasSubstr;
using wordlists_test::input_error_of;
using wordlists_test::write_temp;

TEST(Lexicon, LoadsEntriesInFileOrderWithPrimaryFirst) {
  const auto path = write_temp("lex_ok.tsv",
                               "# comment\n"
                               "stew\ts t uw\n"
                               "\n"
                               "read\tr iy d\n"
                               "read\tr eh d\r\n"
                               "bat\tb ae t\n");
  const Lexicon lex = Lexicon::load(path);
  EXPECT_EQ(lex.size(), 3u);
  EXPECT_EQ(lex.words(), (std::vector<std::string>{"stew", "read", "bat"}));
  ASSERT_NE(lex.pronunciation("stew"), nullptr);
  EXPECT_EQ(to_string(*lex.pronunciation("stew")), "s t uw");
  ASSERT_EQ(lex.pronunciations("read").size(), 2u);
  EXPECT_EQ(to_string(lex.pronunciations("read")[0]), "r iy d");
  EXPECT_EQ(to_string(lex.pronunciations("read")[1]), "r eh d");
  EXPECT_EQ(to_string(*lex.pronunciation("read")), "r iy d");
  EXPECT_EQ(lex.sha256(), sha256_file(path));
  EXPECT_EQ(lex.path(), path);
}

TEST(Lexicon, LookupIsCaseInsensitiveAndTrimmed) {
  const Lexicon lex = Lexicon::load(write_temp("lex_case.tsv", "stew\ts t uw\n"));
  EXPECT_TRUE(lex.contains("Stew"));
  EXPECT_TRUE(lex.contains("  STEW\t"));
  EXPECT_FALSE(lex.contains("stews"));
  EXPECT_EQ(lex.pronunciation("soup"), nullptr);
  EXPECT_TRUE(lex.pronunciations("soup").empty());
  EXPECT_EQ(Lexicon::normalise(" MiXeD "), "mixed");
}

TEST(Lexicon, NormaliseMakesCurlyApostrophesStraight) {
  const Lexicon lex = Lexicon::load(write_temp("lex_apostrophe.tsv", "don't\td ow n t\n"));
  EXPECT_EQ(Lexicon::normalise("Don\u2019t"), "don't");   // right single quotation mark
  EXPECT_EQ(Lexicon::normalise("don\u2018t"), "don't");   // left single quotation mark
  EXPECT_EQ(Lexicon::normalise("caf\u00e9"), "caf\u00e9");  // other UTF-8 untouched (and not in any lexicon)
  EXPECT_EQ(Lexicon::normalise("\u2019"), "'");
  EXPECT_EQ(Lexicon::normalise("a\xE2\x80"), "a\xE2\x80");  // truncated sequence: left as it is
  EXPECT_TRUE(lex.contains("DON\u2019T"));
  EXPECT_FALSE(lex.contains("dont"));
}

struct BadLexicon {
  const char* name;
  const char* content;
  const char* expected;  ///< substring of the message after "file:line: "
  int line;
};

void PrintTo(const BadLexicon& c, std::ostream* os) { *os << c.name; }

class LexiconRejects : public ::testing::TestWithParam<BadLexicon> {};

TEST_P(LexiconRejects, NamingFileAndLine) {
  const BadLexicon& c = GetParam();
  const auto path = write_temp(std::string("lex_bad_") + c.name + ".tsv", c.content);
  const std::string msg = input_error_of([&] { Lexicon::load(path); });
  EXPECT_THAT(msg, HasSubstr(path.string() + ":" + std::to_string(c.line) + ": ")) << msg;
  EXPECT_THAT(msg, HasSubstr(c.expected)) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, LexiconRejects,
    ::testing::Values(
        BadLexicon{"notab", "# c\nstew\ts t uw\nbat b ae t\n", "expected 'word<TAB>phonemes'", 3},
        BadLexicon{"stress", "stew\ts t uw1\n", "'uw1' is not a lower-case ARPAbet phoneme", 1},
        BadLexicon{"unknown", "bat\tb ae t\nstew\ts t xx\n", "'xx' is not", 2},
        BadLexicon{"upper", "Stew\ts t uw\n", "word 'Stew' must be lower-case", 1},
        BadLexicon{"digit", "b2b\tb iy\n", "must be lower-case", 1},
        BadLexicon{"empty", "stew\t\n", "empty pronunciation", 1},
        BadLexicon{"spaces", "stew\ts  t uw\n", "single spaces", 1},
        BadLexicon{"sil", "stew\tsil s t uw\n", "'sil' is not", 1},
        BadLexicon{"twotabs", "stew\ts t uw\tx\n", "more than one tab", 1},
        BadLexicon{"dup", "read\tr iy d\nread\tr eh d\nread\tr iy d\n", "duplicate pronunciation of 'read'", 3},
        BadLexicon{"apart", "read\tr iy d\nbat\tb ae t\nread\tr eh d\n", "must be consecutive", 3}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Lexicon, RejectsEmptyAndMissingFiles) {
  EXPECT_THAT(input_error_of([] { Lexicon::load(write_temp("lex_empty.tsv", "# only a comment\n")); }),
              HasSubstr("no entries"));
  EXPECT_THAT(input_error_of([] { Lexicon::load("/nonexistent/lexicon.tsv"); }),
              HasSubstr("/nonexistent/lexicon.tsv"));
}

}  // namespace
}  // namespace vl
