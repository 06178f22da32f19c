#include "visemelab/synthesis/segments.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/synthesis/textgrid.hpp"

namespace vl {
namespace {

constexpr double kContiguityTolerance_s = 1e-6;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Checks segments; line_of(i) gives the file line of segment i for messages.
template <typename LineOf>
void check_segments(const Segments& segs, const std::string& source, LineOf line_of) {
  if (segs.empty()) throw InputError(source, "no segments");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Segment& s = segs[i];
    SourceLocation at{source, line_of(i)};
    if (!std::isfinite(s.start_s) || !std::isfinite(s.end_s)) throw InputError(at, "non-finite time");
    if (!(s.end_s > s.start_s))
      throw InputError(at, "segment '" + std::string(arpabet(s.phoneme)) + "' has zero or negative length (" +
                               format_number(s.start_s) + " to " + format_number(s.end_s) + ")");
    if (i > 0) {
      double gap = s.start_s - segs[i - 1].end_s;
      if (gap < -kContiguityTolerance_s)
        throw InputError(at, "segment overlaps or is out of order: starts at " + format_number(s.start_s) +
                                 " before the previous end " + format_number(segs[i - 1].end_s));
      if (gap > kContiguityTolerance_s)
        throw InputError(at, "gap before segment: starts at " + format_number(s.start_s) + " after the previous end " +
                                 format_number(segs[i - 1].end_s) + " (segments must be contiguous; label pauses sil)");
    }
  }
}

}  // namespace

void validate_segments(const Segments& segs, const std::string& source, int first_line) {
  check_segments(segs, source, [first_line](std::size_t i) { return first_line + static_cast<int>(i); });
}

Segments parse_segments_csv(const std::string& text, const std::string& source) {
  CsvTable t = parse_csv(text, source);
  // `visemelab align` adds a confidence column (docs/formats.md, "Aligned recordings"); the
  // segments are the same.
  const bool aligned = t.header == std::vector<std::string>{"phoneme", "start_s", "end_s", "confidence"};
  if (!aligned) t.require_exact_header({"phoneme", "start_s", "end_s"});
  Segments segs;
  for (const CsvRow& row : t.rows) {
    if (aligned) {
      const double c = t.number(row, "confidence");
      if (c < 0 || c > 1)
        throw InputError(SourceLocation{source, row.line}, "confidence " + row.fields[3] + " is outside [0, 1]");
    }
    const std::string& label = row.fields[0];
    auto ph = phoneme_from_arpabet(label);
    if (!ph && lower(label) == "sil") ph = Phoneme::SIL;
    if (!ph) throw InputError(SourceLocation{source, row.line}, "unknown phoneme '" + label + "'");
    segs.push_back({*ph, t.number(row, "start_s"), t.number(row, "end_s")});
  }
  if (segs.empty()) throw InputError(source, "no segments (only a header)");
  check_segments(segs, source, [&t](std::size_t i) { return t.rows[i].line; });
  return segs;
}

// The phones of a Praat TextGrid (textgrid.hpp reads every form Praat writes): the interval
// tier named "phones" (as forced aligners name it), else the first interval tier.
Segments parse_textgrid(std::string_view bytes, const std::string& source) {
  const TextGrid tg = TextGrid::parse(bytes, source);
  const TextGridTier* chosen = tg.find("phones", TierKind::Interval);
  for (const TextGridTier& t : tg.tiers)
    if (!chosen && t.kind == TierKind::Interval) chosen = &t;
  if (!chosen) throw InputError(source, "no interval tier (a phones tier of intervals is needed; point tiers have no durations)");
  if (chosen->intervals.empty())
    throw InputError(SourceLocation{source, chosen->line}, "tier '" + chosen->name + "' has no intervals");
  Segments segs;
  for (const TextGridInterval& iv : chosen->intervals) {
    auto ph = phoneme_from_arpabet(iv.text, true);
    if (!ph) throw InputError(SourceLocation{source, iv.line}, "unknown phoneme label '" + iv.text + "' in tier '" + chosen->name + "'");
    segs.push_back({*ph, iv.xmin_s, iv.xmax_s});
  }
  check_segments(segs, source, [chosen](std::size_t i) { return chosen->intervals[i].line; });
  return segs;
}

Segments read_segments(const std::filesystem::path& path) {
  std::string ext = lower(path.extension().string());
  std::string text = read_file(path);
  if (ext == ".textgrid") return parse_textgrid(text, path.string());
  if (ext == ".csv") return parse_segments_csv(text, path.string());
  throw InputError(path.string(), "unknown segments format '" + ext + "' (expected .csv or .TextGrid)");
}

void write_segments_csv(std::ostream& out, const Segments& segs) {
  CsvWriter w(out);
  w.row({"phoneme", "start_s", "end_s"});
  for (const auto& s : segs) w.row({std::string(arpabet(s.phoneme)), format_number(s.start_s), format_number(s.end_s)});
}

void write_segments_csv(const std::filesystem::path& path, const Segments& segs) {
  AtomicFile f(path);
  write_segments_csv(f.stream(), segs);
  f.commit();
}

Segments scale_rate(const Segments& segs, double rate) {
  if (!(rate > 0) || !std::isfinite(rate)) throw OptionError("rate", "must be a finite number > 0");
  Segments out = segs;
  if (segs.empty()) return out;
  double t = segs.front().start_s;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    out[i].start_s = t;
    t += segs[i].duration_s() / rate;
    out[i].end_s = t;
  }
  return out;
}

Segments pad_with_silence(const Segments& segs, double silence_s) {
  Segments out;
  double shift = silence_s - (segs.empty() ? 0.0 : segs.front().start_s);
  out.push_back({Phoneme::SIL, 0.0, silence_s});
  for (const auto& s : segs) out.push_back({s.phoneme, s.start_s + shift, s.end_s + shift});
  double end = out.back().end_s;
  out.push_back({Phoneme::SIL, end, end + silence_s});
  return out;
}

}  // namespace vl
