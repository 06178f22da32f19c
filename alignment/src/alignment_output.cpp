#include "visemelab/alignment/alignment_output.hpp"

#include <cstdio>
#include <sstream>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"

namespace vl::align {
namespace {

std::string fixed3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace

std::string alignment_csv(const WordAlignment& a) {
  std::ostringstream o;
  CsvWriter w(o);
  w.row({"phoneme", "start_s", "end_s", "confidence"});
  for (std::size_t s = 0; s < a.segments.size(); ++s)
    w.row({std::string(arpabet(a.segments[s].phoneme)), format_number(a.segments[s].start_s),
           format_number(a.segments[s].end_s), fixed3(a.confidence[s])});
  return o.str();
}

void write_alignment_csv(const std::filesystem::path& path, const WordAlignment& a) {
  write_file_atomically(path, alignment_csv(a));
}

TextGrid to_textgrid(const WordAlignment& a) {
  TextGrid tg;
  tg.xmin_s = 0.0;
  tg.xmax_s = a.segments.back().end_s;
  auto tier = [&](TierKind kind, const std::string& name) {
    TextGridTier t;
    t.kind = kind;
    t.name = name;
    t.xmin_s = tg.xmin_s;
    t.xmax_s = tg.xmax_s;
    return t;
  };
  const double word_start = a.segments[1].start_s, word_end = a.segments[a.segments.size() - 2].end_s;
  TextGridTier words = tier(TierKind::Interval, "words");
  words.intervals = {{0.0, word_start, "", 0}, {word_start, word_end, a.word, 0}, {word_end, tg.xmax_s, "", 0}};
  TextGridTier phones = tier(TierKind::Interval, "phones");
  TextGridTier confidence = tier(TierKind::Interval, "confidence");
  for (std::size_t s = 0; s < a.segments.size(); ++s) {
    const Segment& seg = a.segments[s];
    const bool sil = seg.phoneme == Phoneme::SIL;
    phones.intervals.push_back({seg.start_s, seg.end_s, sil ? "" : std::string(arpabet(seg.phoneme)), 0});
    confidence.intervals.push_back({seg.start_s, seg.end_s, sil ? "" : fixed3(a.confidence[s]), 0});
  }
  TextGridTier status = tier(TierKind::Point, "alignment");
  status.points.push_back({0.5 * (word_start + word_end),
                           "status=" + std::string(to_string(a.status)) + " confidence=" + fixed3(a.word_confidence), 0});
  tg.tiers = {words, phones, confidence, status};
  return tg;
}

void write_alignment_summary(const std::filesystem::path& path, const std::vector<WordAlignment>& alignments,
                             const std::vector<std::string>& segment_files) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < alignments.size(); ++i) {
    const WordAlignment& a = alignments[i];
    rows.push_back({a.word, a.recording, segment_files[i], std::string(to_string(a.status)),
                    fixed3(a.word_confidence), a.problem});
  }
  write_csv(path, {"word", "recording", "segments", "status", "confidence", "problem"}, rows);
}

std::string flag_message(const WordAlignment& a) {
  return a.recording + ": '" + a.word + "' " + a.problem;
}

}  // namespace vl::align
