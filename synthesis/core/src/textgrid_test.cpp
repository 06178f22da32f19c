// The TextGrid reader on hand-made input: encodings, tokens and the errors users see.
// textgrid_praat_test.cpp checks the same reader against files Praat itself writes.
#include "visemelab/synthesis/textgrid.hpp"

#include <gtest/gtest.h>

#include "praat_tokens.hpp"
#include "text_decoding.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/test/error_of.hpp"

namespace vl {
namespace {

using test::error_of;

std::string utf16(std::u16string_view text, bool big_endian) {
  std::string out = big_endian ? "\xFE\xFF" : "\xFF\xFE";
  for (char16_t u : text) {
    const char hi = static_cast<char>(u >> 8), lo = static_cast<char>(u & 0xFF);
    out += big_endian ? hi : lo;
    out += big_endian ? lo : hi;
  }
  return out;
}

TEST(TextDecoding, ByteOrderMarksDecideTheEncoding) {
  const std::string expected = "a\n\xC3\xA9\xF0\x9F\x98\x80";  // "a", newline, é, U+1F600 (a surrogate pair in UTF-16)
  const std::u16string text = u"a\n\u00E9\U0001F600";
  for (bool be : {true, false}) {
    DecodedText d = decode_text(utf16(text, be), "x");
    EXPECT_EQ(d.utf8, expected);
    EXPECT_EQ(d.encoding, be ? TextEncoding::Utf16BigEndian : TextEncoding::Utf16LittleEndian);
  }
  DecodedText bom = decode_text("\xEF\xBB\xBF" + expected, "x");
  EXPECT_EQ(bom.utf8, expected);
  EXPECT_EQ(bom.encoding, TextEncoding::Utf8WithBom);
  EXPECT_EQ(decode_text(expected, "x").encoding, TextEncoding::Utf8);
}

TEST(TextDecoding, MalformedTextNamesTheLine) {
  EXPECT_EQ(error_of([] { decode_text("ok\nok\n\xC3(", "f"); }).find("f:3: not valid UTF-8"), 0u);
  EXPECT_NE(error_of([] { decode_text("\xC0\xAF", "f"); }).find("not valid UTF-8"), std::string::npos);   // overlong '/'
  EXPECT_NE(error_of([] { decode_text("\xED\xA0\x80", "f"); }).find("not valid UTF-8"), std::string::npos);  // surrogate
  EXPECT_NE(error_of([] { decode_text(std::string("\xFE\xFF\x00", 3), "f"); }).find("odd number of bytes"), std::string::npos);
  EXPECT_EQ(error_of([] { decode_text(utf16(u"a\nb\n\xD800z", true), "f"); }),
            "f:3: UTF-16 high surrogate without its low surrogate");
  EXPECT_NE(error_of([] { decode_text(std::string("\0F\0i", 4), "f"); }).find("f:1: NUL byte"), std::string::npos);
}

TEST(PraatTokens, LabelsAndCommentsAreSkippedValuesKept) {
  praat::TokenReader in("File type = \"ooTextFile\"\nitem [2]:\n  text = \"say \"\"hi\"\"\nthere\" ! note\ntiers? <exists>\nsize = 3\n",
                        "f");
  EXPECT_EQ(in.string("type"), "ooTextFile");
  EXPECT_EQ(in.line(), 3);
  EXPECT_EQ(in.string("text"), "say \"hi\"\nthere");
  EXPECT_TRUE(in.flag("tiers"));
  EXPECT_EQ(in.line(), 6);
  EXPECT_EQ(in.count("size"), 3u);
  EXPECT_TRUE(in.at_end());
}

TEST(PraatTokens, NumbersAreStrict) {
  auto number_error = [](const std::string& text) {
    return error_of([&] {
      praat::TokenReader in(text, "f");
      in.number("xmax");
    });
  };
  EXPECT_EQ(number_error("\n xmax = 0.5x\n"), "f:2: xmax: '0.5x' is not a finite number");
  EXPECT_EQ(number_error("xmax = 1e999\n"), "f:1: xmax: '1e999' is not a finite number");
  EXPECT_EQ(number_error("xmax = --undefined--\n"), "f:1: xmax: '--undefined--' is not a finite number");
  EXPECT_EQ(number_error("0.5 junk\n"),
            "f:1: unexpected text 'junk' (not a number, a quoted string or a label ending in '=', ':' or '?')");
  EXPECT_EQ(number_error("\"0.5\"\n"), "f:1: expected xmax (a number), found the string \"0.5\"");
  EXPECT_EQ(number_error("\n\n"), "f:1: the file ends where xmax (a number) was expected");
  EXPECT_EQ(number_error("text = \"open\n"), "f:1: string without its closing '\"'");
  EXPECT_EQ(error_of([] { praat::TokenReader("size = 2.5", "f").count("n"); }), "f:1: n: '2.5' is not a whole number >= 0");
}

const std::string kLong = R"(File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0
xmax = 0.3
tiers? <exists>
size = 2
item []:
    item [1]:
        class = "TextTier"
        name = "marks"
        xmin = 0
        xmax = 0.3
        points: size = 1
        points [1]:
            number = 0.1
            mark = "a ""b"""
    item [2]:
        class = "IntervalTier"
        name = "segs"
        xmin = 0
        xmax = 0.3
        intervals: size = 2
        intervals [1]:
            xmin = 0
            xmax = 0.1
            text = ""
        intervals [2]:
            xmin = 0.1
            xmax = 0.3
            text = "AA1"
)";

TEST(TextGrid, ReadsPointTiersAmongIntervalTiers) {
  TextGrid tg = TextGrid::parse(kLong, "x.TextGrid");
  ASSERT_EQ(tg.tiers.size(), 2u);
  EXPECT_EQ(tg.tiers[0].kind, TierKind::Point);
  ASSERT_EQ(tg.tiers[0].points.size(), 1u);
  EXPECT_EQ(tg.tiers[0].points[0].mark, "a \"b\"");
  EXPECT_DOUBLE_EQ(tg.tiers[0].points[0].time_s, 0.1);
  const TextGridTier* segs = tg.find("segs", TierKind::Interval);
  ASSERT_NE(segs, nullptr);
  ASSERT_EQ(segs->intervals.size(), 2u);
  EXPECT_EQ(segs->intervals[1].line, 29);
  // No tier is named "phones": the first interval tier gives the segments, the point tier is passed over.
  Segments s = parse_textgrid(kLong, "x.TextGrid");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].phoneme, Phoneme::SIL);
  EXPECT_EQ(s[1].phoneme, Phoneme::AA);
  EXPECT_DOUBLE_EQ(s[1].end_s, 0.3);
}

TEST(TextGrid, ErrorsNameFileAndLine) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kLong;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  auto err = [](const std::string& text) { return error_of([&] { parse_textgrid(text, "x.TextGrid"); }); };
  EXPECT_EQ(err(with("xmax = 0.3\n            text", "xmax = 0.3s\n            text")),
            "x.TextGrid:30: xmax of interval 2 of tier 2 'segs': '0.3s' is not a finite number");
  EXPECT_EQ(err(kLong.substr(0, kLong.find("            text = \"AA1\""))),
            "x.TextGrid:30: the file ends where the text of interval 2 of tier 2 'segs' (a string) was expected");
  EXPECT_EQ(err(with("\"IntervalTier\"", "\"Tier\"")),
            "x.TextGrid:19: tier 2 has class 'Tier' (expected IntervalTier or TextTier)");
  EXPECT_EQ(err(with("\"AA1\"", "\"QQ\"")), "x.TextGrid:29: unknown phoneme label 'QQ' in tier 'segs'");
  EXPECT_EQ(err(with("size = 2\n", "size = 1\n")),
            "x.TextGrid:19: unexpected data after the last tier (the file declares 1 tiers)");
  EXPECT_EQ(err(with("\"TextGrid\"", "\"Sound\"")), "x.TextGrid:2: a Praat 'Sound' object, not a TextGrid");
  EXPECT_EQ(err(with("xmax = 0.1\n            text", "xmax = 0.2\n            text")),
            "x.TextGrid:29: segment overlaps or is out of order: starts at 0.1 before the previous end 0.2");
  EXPECT_NE(err("phoneme,start_s,end_s\n").find("x.TextGrid:1: not a Praat TextGrid text file"), std::string::npos);
  EXPECT_EQ(err(with("\"IntervalTier\"", "\"TextTier\"")), "x.TextGrid:26: expected the mark of point 1 of tier 2 'segs' (a string), found the number 0.1");
  const std::string no_tiers = "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\nxmin = 0\nxmax = 1\ntiers? <absent>\n";
  EXPECT_EQ(TextGrid::parse(no_tiers, "n").tiers.size(), 0u);
  EXPECT_NE(err(no_tiers).find("x.TextGrid: no interval tier"), std::string::npos);
}

TEST(TextGridWriter, LongFormReadsBackTierForTier) {
  TextGrid tg;
  tg.xmax_s = 0.646;
  TextGridTier phones{TierKind::Interval, "phones", 0.0, 0.646, {}, {}, 0};
  phones.intervals = {{0.0, 0.15, "", 0}, {0.15, 0.219, "S", 0}, {0.219, 0.646, "say \"uw\"", 0}};
  TextGridTier marks{TierKind::Point, "marks", 0.0, 0.646, {}, {}, 0};
  marks.points = {{0.219, "burst", 0}};
  tg.tiers = {marks, phones};
  const std::string text = to_praat_text(tg);
  EXPECT_NE(text.find("text = \"say \"\"uw\"\"\" \n"), std::string::npos) << text;  // quotes doubled
  const TextGrid back = TextGrid::parse(text, "w.TextGrid");
  ASSERT_EQ(back.tiers.size(), 2u);
  EXPECT_EQ(back.tiers[0].kind, TierKind::Point);
  EXPECT_EQ(back.tiers[0].points[0].mark, "burst");
  EXPECT_DOUBLE_EQ(back.tiers[0].points[0].time_s, 0.219);
  const TextGridTier& p = back.tiers[1];
  EXPECT_EQ(p.name, "phones");
  ASSERT_EQ(p.intervals.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(p.intervals[k].text, phones.intervals[k].text);
    EXPECT_DOUBLE_EQ(p.intervals[k].xmin_s, phones.intervals[k].xmin_s);
    EXPECT_DOUBLE_EQ(p.intervals[k].xmax_s, phones.intervals[k].xmax_s);
  }
  EXPECT_DOUBLE_EQ(back.xmax_s, 0.646);
}

}  // namespace
}  // namespace vl
