// Praat's long text form ("Save as text file"), as Praat 6 writes it: the reader in textgrid.cpp
// takes it back, and so does Praat (alignment_output_test reads a written file with praat).
#include <sstream>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/synthesis/textgrid.hpp"

namespace vl {
namespace {

// A Praat string literal: in double quotes, a quote inside doubled.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    out += c;
    if (c == '"') out += '"';
  }
  return out + "\"";
}

}  // namespace

std::string to_praat_text(const TextGrid& tg) {
  std::ostringstream o;
  o << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n";
  o << "xmin = " << format_number(tg.xmin_s) << " \nxmax = " << format_number(tg.xmax_s) << " \n";
  o << "tiers? <exists> \nsize = " << tg.tiers.size() << " \nitem []: \n";
  for (std::size_t t = 0; t < tg.tiers.size(); ++t) {
    const TextGridTier& tier = tg.tiers[t];
    const bool intervals = tier.kind == TierKind::Interval;
    o << "    item [" << t + 1 << "]:\n";
    o << "        class = " << (intervals ? "\"IntervalTier\"" : "\"TextTier\"") << " \n";
    o << "        name = " << quoted(tier.name) << " \n";
    o << "        xmin = " << format_number(tier.xmin_s) << " \n        xmax = " << format_number(tier.xmax_s) << " \n";
    if (intervals) {
      o << "        intervals: size = " << tier.intervals.size() << " \n";
      for (std::size_t i = 0; i < tier.intervals.size(); ++i) {
        const TextGridInterval& iv = tier.intervals[i];
        o << "        intervals [" << i + 1 << "]:\n";
        o << "            xmin = " << format_number(iv.xmin_s) << " \n            xmax = " << format_number(iv.xmax_s)
          << " \n            text = " << quoted(iv.text) << " \n";
      }
    } else {
      o << "        points: size = " << tier.points.size() << " \n";
      for (std::size_t i = 0; i < tier.points.size(); ++i) {
        const TextGridPoint& p = tier.points[i];
        o << "        points [" << i + 1 << "]:\n";
        o << "            number = " << format_number(p.time_s) << " \n            mark = " << quoted(p.mark) << " \n";
      }
    }
  }
  return o.str();
}

void write_textgrid(const std::filesystem::path& path, const TextGrid& tg) {
  write_file_atomically(path, to_praat_text(tg));
}

}  // namespace vl
