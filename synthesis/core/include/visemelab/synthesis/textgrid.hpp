// Praat TextGrids: every tier with its intervals or points, as Praat wrote them.
//
// Read: every text form Praat saves ("Save as text file" = long, "Save as short text file",
// "Save as chronological text file"), in UTF-8 (with or without a byte-order mark) or UTF-16
// (either byte order, with its byte-order mark; Praat switches to UTF-16 when a label is not
// ASCII). Interval tiers (IntervalTier) and point tiers (TextTier) in any order. Labels come
// back in UTF-8 with Praat's doubled quotes undone. Numbers are strict: "0.5x" is an error.
// Every error names the file and line. docs/formats.md ("Praat TextGrid") has examples.
//
//   vl::TextGrid tg = vl::TextGrid::read("stew.TextGrid");
//   for (const vl::TextGridTier& tier : tg.tiers)
//     if (tier.kind == vl::TierKind::Interval)
//       for (const auto& iv : tier.intervals) use(iv.xmin_s, iv.xmax_s, iv.text);
//
// Write: to_praat_text() gives Praat's long text form ("Save as text file"), UTF-8 without a
// byte-order mark (Praat reads it; ASCII labels make it byte-identical to Praat's own ASCII
// output form); write_textgrid() writes it atomically.
//
//   vl::write_textgrid("stew.TextGrid", tg);
//
// Segments (segments.hpp) take their phonemes from the tier named "phones" (else the first
// interval tier) of such a TextGrid.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vl {

struct TextGridInterval {
  double xmin_s = 0.0;
  double xmax_s = 0.0;
  std::string text;  ///< UTF-8
  int line = 0;      ///< file line where the interval starts (for messages)
};

struct TextGridPoint {
  double time_s = 0.0;
  std::string mark;  ///< UTF-8
  int line = 0;
};

enum class TierKind { Interval, Point };  ///< Praat's IntervalTier and TextTier

struct TextGridTier {
  TierKind kind = TierKind::Interval;
  std::string name;
  double xmin_s = 0.0;
  double xmax_s = 0.0;
  std::vector<TextGridInterval> intervals;  ///< interval tiers only
  std::vector<TextGridPoint> points;        ///< point tiers only
  int line = 0;                             ///< file line of the tier's class
};

struct TextGrid {
  double xmin_s = 0.0;
  double xmax_s = 0.0;
  std::vector<TextGridTier> tiers;

  /// The file's bytes, in any of the encodings and forms above; `source` names it in messages.
  static TextGrid parse(std::string_view bytes, const std::string& source);
  static TextGrid read(const std::filesystem::path& path);

  /// The tier with this name and kind, or nullptr.
  const TextGridTier* find(const std::string& name, TierKind kind) const;
};

/// Praat's long text form of `tg`, every value labelled (docs/formats.md, "Praat TextGrid").
std::string to_praat_text(const TextGrid& tg);
/// to_praat_text() to a temporary file renamed onto `path` (no partial file is ever left).
void write_textgrid(const std::filesystem::path& path, const TextGrid& tg);

}  // namespace vl
