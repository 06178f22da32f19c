// The files `visemelab align` writes (docs/formats.md §3, "Aligned recordings"):
//
// - the segments CSV with a confidence column: `phoneme,start_s,end_s,confidence`, read back by
//   every --segments reader (segments.hpp) as ordinary segments;
// - or a Praat TextGrid with interval tiers "words" (the word over its phonemes), "phones"
//   (ARPAbet labels, "" for silence, as Praat aligners write them), "confidence" (each phone's
//   figure) and a point tier "alignment" with one point mid-word: "status=ok confidence=0.94";
// - for a batch, OUT/alignment.csv: one row per word (pinned):
//   `word,recording,segments,status,confidence,problem`.
//
//   vl::align::write_alignment_csv("stew.csv", a);
//   vl::write_textgrid("stew.TextGrid", vl::align::to_textgrid(a));
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/alignment/aligner.hpp"
#include "visemelab/synthesis/textgrid.hpp"

namespace vl::align {

/// "phoneme,start_s,end_s,confidence" rows, numbers by format_number (confidence to 3 decimals).
std::string alignment_csv(const WordAlignment& a);
void write_alignment_csv(const std::filesystem::path& path, const WordAlignment& a);  ///< atomically

TextGrid to_textgrid(const WordAlignment& a);

/// The batch summary; `segment_files[i]` is the file written for alignments[i], relative to the
/// summary's folder.
void write_alignment_summary(const std::filesystem::path& path, const std::vector<WordAlignment>& alignments,
                             const std::vector<std::string>& segment_files);

/// One line for stderr: "stew.wav: 'stew' low confidence 0.31 (...)".
std::string flag_message(const WordAlignment& a);

}  // namespace vl::align
