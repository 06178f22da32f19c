#include "visemelab/synthesis/segments.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"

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
  t.require_exact_header({"phoneme", "start_s", "end_s"});
  Segments segs;
  for (const CsvRow& row : t.rows) {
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

// Praat TextGrid, long ("ooTextFile") format, as forced aligners write it. We read the interval
// tiers' xmin/xmax/text triples; the tier named "phones" wins, else the first interval tier.
Segments parse_textgrid(const std::string& text, const std::string& source) {
  struct Tier {
    std::string name;
    bool interval = false;
    std::vector<std::string> labels;
    std::vector<double> starts, ends;
    std::vector<int> lines;
  };
  std::vector<Tier> tiers;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  double xmin = 0, xmax = 0;
  bool have_min = false, have_max = false, in_interval = false;
  auto value_of = [](const std::string& l) {
    auto eq = l.find('=');
    std::string v = l.substr(eq + 1);
    v.erase(0, v.find_first_not_of(" \t"));
    while (!v.empty() && (v.back() == ' ' || v.back() == '\r' || v.back() == '\t')) v.pop_back();
    return v;
  };
  auto unquote = [](std::string v) {
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
    std::string out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += v[i];
      if (v[i] == '"' && i + 1 < v.size() && v[i + 1] == '"') ++i;
    }
    return out;
  };
  bool saw_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    std::string trimmed = line;
    trimmed.erase(0, trimmed.find_first_not_of(" \t"));
    if (trimmed.rfind("File type", 0) == 0 && trimmed.find("ooTextFile") != std::string::npos) saw_header = true;
    if (trimmed.rfind("class", 0) == 0) {
      Tier t;
      t.interval = value_of(trimmed).find("IntervalTier") != std::string::npos;
      tiers.push_back(t);
    } else if (trimmed.rfind("name", 0) == 0 && !tiers.empty()) {
      tiers.back().name = unquote(value_of(trimmed));
    } else if (trimmed.rfind("intervals [", 0) == 0 && !tiers.empty()) {
      in_interval = true;
      have_min = have_max = false;
    } else if (in_interval && trimmed.rfind("xmin", 0) == 0) {
      try {
        xmin = std::stod(value_of(trimmed));
      } catch (...) {
        throw InputError(SourceLocation{source, line_no}, "xmin is not a number");
      }
      have_min = true;
    } else if (in_interval && trimmed.rfind("xmax", 0) == 0) {
      try {
        xmax = std::stod(value_of(trimmed));
      } catch (...) {
        throw InputError(SourceLocation{source, line_no}, "xmax is not a number");
      }
      have_max = true;
    } else if (in_interval && trimmed.rfind("text", 0) == 0) {
      if (!have_min || !have_max) throw InputError(SourceLocation{source, line_no}, "interval without xmin/xmax");
      tiers.back().labels.push_back(unquote(value_of(trimmed)));
      tiers.back().starts.push_back(xmin);
      tiers.back().ends.push_back(xmax);
      tiers.back().lines.push_back(line_no);
      in_interval = false;
    }
  }
  if (!saw_header) throw InputError(source, "not a Praat TextGrid (missing 'File type = \"ooTextFile\"')");
  const Tier* chosen = nullptr;
  for (const auto& t : tiers)
    if (t.interval && t.name == "phones") chosen = &t;
  if (!chosen)
    for (const auto& t : tiers)
      if (t.interval) {
        chosen = &t;
        break;
      }
  if (!chosen || chosen->labels.empty()) throw InputError(source, "no interval tier with intervals");
  Segments segs;
  for (std::size_t i = 0; i < chosen->labels.size(); ++i) {
    auto ph = phoneme_from_arpabet(chosen->labels[i], true);
    if (!ph) throw InputError(SourceLocation{source, chosen->lines[i]}, "unknown phoneme label '" + chosen->labels[i] + "'");
    segs.push_back({*ph, chosen->starts[i], chosen->ends[i]});
  }
  check_segments(segs, source, [chosen](std::size_t i) { return chosen->lines[i]; });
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
  if (!(rate > 0) || !std::isfinite(rate)) throw InputError("--rate", "must be a finite number > 0");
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
