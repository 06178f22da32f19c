// Segments: the phoneme string of an utterance with its timing.
//
// Segments CSV (pinned): header "phoneme,start_s,end_s", one row per segment, contiguous
// (each start equals the previous end), in order, every segment longer than zero. The files
// `visemelab align` writes add a fourth column, "confidence" (a number in [0, 1], checked and
// not kept). Praat
// TextGrid files are read too (every text form and encoding Praat writes, textgrid.hpp): the
// interval tier named "phones" (else the first interval tier), ARPAbet labels with or without
// stress digits, empty labels (and "sp", "sil", "pau") as sil.
//
//   vl::Segments segs = vl::read_segments("stew.csv");      // or "stew.TextGrid"
//   vl::Segments fast = vl::scale_rate(segs, 2.0);          // twice as fast
#pragma once
#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/common/phoneme.hpp"

namespace vl {

struct Segment {
  Phoneme phoneme = Phoneme::SIL;
  double start_s = 0.0;
  double end_s = 0.0;
  double centre_s() const { return 0.5 * (start_s + end_s); }
  double duration_s() const { return end_s - start_s; }
};

using Segments = std::vector<Segment>;

/// Reads .csv or .TextGrid (by extension, case-insensitive) and validates.
Segments read_segments(const std::filesystem::path& path);
Segments parse_segments_csv(const std::string& text, const std::string& source);
/// The phones of a TextGrid file's bytes (any form and encoding textgrid.hpp reads).
Segments parse_textgrid(std::string_view bytes, const std::string& source);

/// Throws InputError(source, line of the offending row when known) unless segments are
/// non-empty, finite, of positive length, sorted and contiguous (1 µs tolerance).
/// `first_line` is the file line of segment 0 (2 for CSV: after the header).
void validate_segments(const Segments& segs, const std::string& source, int first_line = 2);

void write_segments_csv(std::ostream& out, const Segments& segs);
void write_segments_csv(const std::filesystem::path& path, const Segments& segs);  ///< atomically

/// Divides every duration by `rate` (> 0), keeping the first start; nothing else changes.
/// Throws OptionError("rate", ...) for a rate that is not a finite number > 0.
Segments scale_rate(const Segments& segs, double rate);

/// Adds a leading and a trailing sil segment of the given length (kEdgeSilence_s by default).
inline constexpr double kEdgeSilence_s = 0.15;
Segments pad_with_silence(const Segments& segs, double silence_s = kEdgeSilence_s);

}  // namespace vl
