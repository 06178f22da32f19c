#include "visemelab/runner/response_field.hpp"

#include <gtest/gtest.h>

#include <string>

#include "visemelab/wordlists/lexicon.hpp"

namespace vl::runner {
namespace {

TEST(RunnerResponseField, EchoesLettersAndBackspaceEdits) {
  ResponseField f;
  EXPECT_TRUE(f.type(U'B'));
  EXPECT_TRUE(f.type(U'x'));
  EXPECT_TRUE(f.backspace());
  EXPECT_TRUE(f.type(U'i'));
  EXPECT_TRUE(f.type(U'n'));
  EXPECT_EQ(f.text(), "Bin");
  EXPECT_FALSE(f.type(U'3'));
  EXPECT_FALSE(f.type(U' '));
  EXPECT_FALSE(f.type(U'\u00e9'));
  EXPECT_EQ(f.text(), "Bin");
  f.clear();
  EXPECT_FALSE(f.backspace());
}

TEST(RunnerResponseField, StopsAtMaximumLength) {
  ResponseField f(3);
  EXPECT_TRUE(f.type(U'a'));
  EXPECT_TRUE(f.type(U'b'));
  EXPECT_TRUE(f.type(U'c'));
  EXPECT_FALSE(f.type(U'd'));
  EXPECT_EQ(f.text(), "abc");
}

TEST(RunnerResponseField, JudgesAgainstTheLexiconCaseInsensitively) {
  const Lexicon& lex = Lexicon::bundled();
  ASSERT_TRUE(lex.contains("bin"));
  Judgement ok = judge_response("BiN", lex);
  EXPECT_EQ(ok.verdict, Judgement::Verdict::accepted);
  EXPECT_EQ(ok.word, "bin");
  Judgement no = judge_response("bnix", lex);
  EXPECT_EQ(no.verdict, Judgement::Verdict::refused);
  EXPECT_NE(no.message.find("bnix"), std::string::npos);
  EXPECT_EQ(judge_response("", lex).verdict, Judgement::Verdict::empty);
}

// rt_first_key_s starts with the first character or Backspace; Enter on the empty field and
// Escape before it do not count (docs/formats.md §7).
TEST(RunnerResponseTimes, FirstKeyIsACharacterOrBackspaceNeverEnterOrEscape) {
  using K = KeyInput::Kind;
  ResponseTimes t;
  t.key(K::enter, 0.10);
  t.key(K::escape, 0.20);
  EXPECT_FALSE(t.first_key_s);
  t.key(K::character, 0.35);
  t.key(K::backspace, 0.50);
  t.key(K::character, 0.60);
  ASSERT_TRUE(t.first_key_s);
  EXPECT_EQ(*t.first_key_s, 0.35);
  ResponseTimes b;
  b.key(K::enter, 0.1);
  b.key(K::backspace, 0.25);  // Backspace on an empty field: the participant has started answering
  b.key(K::character, 0.4);
  EXPECT_EQ(*b.first_key_s, 0.25);
}

TEST(RunnerResponseField, ContractionsWithAStraightOrCurlyApostropheAreAccepted) {
  const Lexicon& lex = Lexicon::bundled();
  ResponseField f;
  for (char32_t c : std::u32string(U"Don\u2019t")) EXPECT_TRUE(f.type(c));
  EXPECT_EQ(f.text(), "Don't");  // stored straight, one byte per key
  EXPECT_TRUE(f.backspace());
  EXPECT_EQ(f.text(), "Don'");
  for (const char* typed : {"don't", "Don\u2019t", "I'm", "I\u2019ll", "we'd", "you\u2019re", "they've", "fire", "hour"}) {
    const Judgement j = judge_response(typed, lex);
    EXPECT_EQ(j.verdict, Judgement::Verdict::accepted) << typed;
    EXPECT_EQ(j.word, Lexicon::normalise(typed)) << typed;
  }
  EXPECT_EQ(judge_response("isn't", lex).verdict, Judgement::Verdict::refused);  // two syllables
}

}  // namespace
}  // namespace vl::runner
