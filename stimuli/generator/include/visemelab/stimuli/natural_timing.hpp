// Timing from the natural talker: for each word of a list, the phoneme boundaries of the
// natural talker's recording of that word, so that a synthetic clip can be timed to it
// (`visemelab stimuli --timing-from NATURAL_SET`, docs/formats.md §6.1 and docs/architecture.md
// "Synthetic clips timed to the natural talker").
//
// The natural set is a stimulus set folder built from the lab's recordings (video_set.hpp:
// manifest.csv with one natural talker's rows). Each word's recording is the file its row names;
// it must still hash to the row's sha256. The recording is aligned as `visemelab align` aligns it
// (vl::align::Aligner on read_word_recording(): its sound through the ffmpeg program), so the
// boundaries are exactly those `align --recordings` gives for the same file. Everything is
// checked before anything is returned: a word without a recording, a changed recording or an
// alignment that is not `ok` with at least min_confidence (a silent or short recording, the wrong
// word) is a problem naming the word, and all problems come in one InputError. Nothing is ever
// used silently.
//
//   vl::NaturalTimingOptions o;  o.with_audio = true;
//   vl::NaturalTiming t = vl::load_natural_timing({"bin", "fin"}, "stim/natural", o);
//   const vl::WordTiming& bin = t.at("bin");   // bin.segments, bin.recording_sha256, bin.audio
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/common/error.hpp"
#include "visemelab/synthesis/segments.hpp"

namespace vl {

struct NaturalTimingOptions {
  /// An alignment whose word confidence is below this is refused (the aligner's low_confidence
  /// bar, docs/formats.md §3 "Aligned recordings"). Lowering it is the one way to time a clip
  /// to a doubtful alignment, and it is recorded in clip.json with the confidence.
  double min_confidence = 0.4;
  bool with_audio = false;  ///< also decode each recording's sound (22050 Hz mono) for the clip
  int workers = 2;          ///< threads reading and aligning the recordings
  /// Throws OptionError naming the field: min_confidence in [0, 1], workers 1 to 16.
  void validate() const;
};

struct WordTiming {
  std::string word;
  std::filesystem::path recording;       ///< the natural clip file (natural set folder / its row's clip)
  std::string recording_sha256;          ///< of that file, equal to its manifest row's sha256
  Segments segments;                     ///< sil, the lexicon's phonemes, sil: 0 to the recording's end
  std::string alignment_csv;             ///< the alignment as `visemelab align` writes it (segments + confidence)
  std::string alignment_sha256;          ///< of alignment_csv
  double confidence = 0.0;               ///< the word's
  std::vector<std::int16_t> audio;       ///< with_audio: 22050 Hz mono, exactly as long as the segments
};

struct NaturalTiming {
  std::filesystem::path set_folder;      ///< the natural set, as given
  std::string talker;                    ///< its natural talker
  std::vector<WordTiming> words;         ///< in list order
  /// The word's timing; std::out_of_range for a word that was not asked for.
  const WordTiming& at(const std::string& word) const;
};

/// The refusal when the only problem is alignments below min_confidence (every recording was
/// found, unchanged, and neither silent nor short): lowering min_confidence would accept them,
/// so a command adds the option that sets it.
class LowTimingConfidenceError : public InputError {
 public:
  using InputError::InputError;
};

/// Throws InputError naming the folder (missing, or no manifest.csv; a set with no natural
/// talker or with several), or listing every word's problem (no recording in the set, a recording
/// whose hash changed or that cannot be read, an alignment refused with its status and confidence;
/// LowTimingConfidenceError when low confidences are all that is wrong).
NaturalTiming load_natural_timing(const std::vector<std::string>& words, const std::filesystem::path& natural_set,
                                  const NaturalTimingOptions& options);

}  // namespace vl
