// TextGrid structure over Praat's tokens (praat_tokens.hpp), after decoding (text_decoding.hpp).
//
// Long and short text forms ("ooTextFile") carry the same values in the same order:
//   "ooTextFile" "TextGrid" xmin xmax <exists> tier-count
//   per tier: class name xmin xmax item-count, then per item
//     IntervalTier: xmin xmax text        TextTier: time mark
// The chronological form ("Praat chronological TextGrid text file") lists the tier headers
// (class name xmin xmax) first, then every interval or point in time order, each prefixed by
// its 1-based tier number.
#include "visemelab/synthesis/textgrid.hpp"

#include "praat_tokens.hpp"
#include "text_decoding.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"

namespace vl {
namespace {

constexpr std::string_view kChronologicalHeader = "\"Praat chronological TextGrid text file\"";

std::string tier_label(std::size_t number, const TextGridTier& tier) {
  return "tier " + std::to_string(number) + (tier.name.empty() ? "" : " '" + tier.name + "'");
}

// Reads "class name xmin xmax" of tier `number` (1-based).
TextGridTier read_tier_header(praat::TokenReader& in, std::size_t number) {
  TextGridTier tier;
  tier.line = in.line();
  const std::string n = std::to_string(number);
  const std::string cls = in.string("the class of tier " + n);
  if (cls == "IntervalTier") tier.kind = TierKind::Interval;
  else if (cls == "TextTier") tier.kind = TierKind::Point;
  else in.fail(tier.line, "tier " + n + " has class '" + cls + "' (expected IntervalTier or TextTier)");
  tier.name = in.string("the name of tier " + n);
  tier.xmin_s = in.number("xmin of " + tier_label(number, tier));
  tier.xmax_s = in.number("xmax of " + tier_label(number, tier));
  return tier;
}

// One interval or point of `tier` (its tier number and item number name it in messages).
void read_item(praat::TokenReader& in, TextGridTier& tier, const std::string& where) {
  const int line = in.line();
  if (tier.kind == TierKind::Interval) {
    TextGridInterval iv;
    iv.line = line;
    iv.xmin_s = in.number("xmin of " + where);
    iv.xmax_s = in.number("xmax of " + where);
    iv.text = in.string("the text of " + where);
    tier.intervals.push_back(std::move(iv));
  } else {
    TextGridPoint pt;
    pt.line = line;
    pt.time_s = in.number("the time of " + where);
    pt.mark = in.string("the mark of " + where);
    tier.points.push_back(std::move(pt));
  }
}

void read_object_form(praat::TokenReader& in, TextGrid& tg) {
  const int type_line = in.line();
  const std::string type = in.string("the file type");
  if (type != "ooTextFile" && type != "ooTextFile short")
    in.fail(type_line, "file type '" + type + "' (expected ooTextFile)");
  const int class_line = in.line();
  const std::string object_class = in.string("the object class");
  if (object_class != "TextGrid")
    in.fail(class_line, "a Praat '" + object_class + "' object, not a TextGrid");
  tg.xmin_s = in.number("the TextGrid's xmin");
  tg.xmax_s = in.number("the TextGrid's xmax");
  const std::size_t tier_count = in.flag("'tiers?'") ? in.count("the number of tiers") : 0;
  for (std::size_t t = 1; t <= tier_count; ++t) {
    TextGridTier tier = read_tier_header(in, t);
    const bool intervals = tier.kind == TierKind::Interval;
    const std::size_t items = in.count(std::string("the number of ") + (intervals ? "intervals" : "points") +
                                       " of " + tier_label(t, tier));
    for (std::size_t k = 1; k <= items; ++k)
      read_item(in, tier, (intervals ? "interval " : "point ") + std::to_string(k) + " of " + tier_label(t, tier));
    tg.tiers.push_back(std::move(tier));
  }
  if (!in.at_end())
    in.fail(in.line(), "unexpected data after the last tier (the file declares " + std::to_string(tier_count) + " tiers)");
}

void read_chronological_form(praat::TokenReader& in, TextGrid& tg) {
  in.string("the file type");
  tg.xmin_s = in.number("the TextGrid's xmin");
  tg.xmax_s = in.number("the TextGrid's xmax");
  const std::size_t tier_count = in.count("the number of tiers");
  for (std::size_t t = 1; t <= tier_count; ++t) tg.tiers.push_back(read_tier_header(in, t));
  while (!in.at_end()) {
    const int line = in.line();
    const std::size_t t = in.count("a tier number");
    if (t < 1 || t > tier_count)
      in.fail(line, "tier number " + std::to_string(t) + " outside 1.." + std::to_string(tier_count));
    TextGridTier& tier = tg.tiers[t - 1];
    const std::size_t k = (tier.kind == TierKind::Interval ? tier.intervals.size() : tier.points.size()) + 1;
    read_item(in, tier, (tier.kind == TierKind::Interval ? "interval " : "point ") + std::to_string(k) + " of " +
                            tier_label(t, tier));
  }
}

std::string_view first_line(std::string_view text) {
  const auto start = text.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos) return {};
  text.remove_prefix(start);
  return text.substr(0, text.find('\n'));
}

}  // namespace

TextGrid TextGrid::parse(std::string_view bytes, const std::string& source) {
  if (bytes.substr(0, 12) == "ooBinaryFile")
    throw InputError(source, "a Praat binary file; save the TextGrid from Praat as a text file or short text file");
  const DecodedText text = decode_text(bytes, source);
  const std::string_view head = first_line(text.utf8);
  const bool chronological = head.substr(0, kChronologicalHeader.size()) == kChronologicalHeader;
  // "ooTextFile" (also "ooTextFile short", as older Praat versions wrote the short form).
  if (!chronological && head.substr(0, 23) != "File type = \"ooTextFile")
    throw InputError(SourceLocation{source, 1},
                     "not a Praat TextGrid text file (expected 'File type = \"ooTextFile\"' or the chronological "
                     "header on the first line; read as " + std::string(encoding_name(text.encoding)) + ")");
  praat::TokenReader in(text.utf8, source);
  TextGrid tg;
  if (chronological) read_chronological_form(in, tg);
  else read_object_form(in, tg);
  return tg;
}

TextGrid TextGrid::read(const std::filesystem::path& path) { return parse(read_file(path), path.string()); }

const TextGridTier* TextGrid::find(const std::string& name, TierKind kind) const {
  for (const TextGridTier& t : tiers)
    if (t.name == name && t.kind == kind) return &t;
  return nullptr;
}

}  // namespace vl
