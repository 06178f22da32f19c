// Phoneme boundaries of a natural recording of a known word, by alignment via synthesis.
//
// The method (Malfrère & Dutoit 1997, "High-quality speech synthesis for phonetic speech
// segmentation"; the DTW of Sakoe & Chiba 1978): espeak-ng speaks the word with the lexicon's
// pronunciation, as `tracks --text` does (vl_speech), so the phoneme boundaries of that
// reference rendering are known (after two corrections of espeak-ng's conventions: a stop
// inside the word starts at its silent closure, and a liquid, glide or nasal before a vowel ends
// where the reference's spectrum changes fastest; docs/formats.md §3). MFCCs of the reference and of the recording (mfcc.hpp) are
// matched frame to frame by dynamic time warping (dtw.hpp), and each reference boundary is
// carried along the warping path into the recording's time (a sonorant-vowel boundary is then
// placed again at the recording's own fastest spectral change within the consonant); a
// word-initial stop is given initial_closure_s of silent closure before its burst. The result has exactly the
// lexicon's phonemes, with a leading and a trailing sil over the rest of the recording.
//
// Confidence (cohort normalisation, as in utterance verification): the recording is also
// warped against espeak-ng renderings of a fixed cohort of 16 other words. Over a stretch of the
// recording, the ratio of the named word's mean frame distance to the best-fitting other word's
// is mapped to a figure in [0, 1]: 1 at 0.8 or less (the named word fits clearly better than
// any other), 0 at 1.3 or more (some other word fits clearly better), linear between. Each
// segment's confidence is that figure over its frames, the word's over all its phonemes' frames
// (the sil rows carry the word's). A recording is flagged
// (status, and a message the CLI prints on stderr), never aligned silently, when it is
//   silent:          its loudest 10 ms is below silence_dbfs (confidence 0);
//   too_short:       its speech (frames within speech_range_db of the loudest) lasts less than
//                    min_length_ratio of the reference's phonemes (confidence 0);
//   low_confidence:  the word's confidence is below min_confidence (the wrong word, noise).
//
//   vl::align::Aligner aligner(vl::Lexicon::bundled());
//   vl::align::WordAlignment a = aligner.align("stew", vl::align::read_recording("stew.wav"));
//   if (a.status != vl::align::AlignStatus::Ok) warn(a.problem);
#pragma once
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/alignment/mfcc.hpp"
#include "visemelab/alignment/recording.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl {
struct Speech;
}

namespace vl::align {

/// The cohort of other words the confidence compares with (lexicon words covering the viseme
/// classes and the vowel space; a word of the cohort being aligned is left out of its own).
const std::vector<std::string>& default_cohort();

struct AlignOptions {
  MfccOptions mfcc;
  double min_confidence = 0.4;    ///< below: low_confidence (a distance ratio above 1.1)
  double min_length_ratio = 0.4;  ///< recording's speech / reference's phonemes, below: too_short
  double silence_dbfs = -50.0;    ///< loudest 10 ms below this: silent
  double speech_range_db = 35.0;  ///< frames within this of the loudest are speech
  std::vector<std::string> cohort = default_cohort();
  int max_slope = 2;              ///< DTW slope constraint (dtw.hpp): Sakoe & Chiba's P = 1
  /// Silent closure given to a word-initial stop or affricate before its burst: within the
  /// 50-100 ms closures of English stops (Lisker 1957, Crystal & House 1988).
  double initial_closure_s = 0.05;
  int workers = 2;                ///< threads for a batch
  /// Throws OptionError naming the field.
  void validate() const;
};

enum class AlignStatus { Ok, Silent, TooShort, LowConfidence };
std::string_view to_string(AlignStatus status);  ///< "ok", "silent", "too_short", "low_confidence"

struct WordAlignment {
  std::string word;
  std::string recording;             ///< the file, as given
  std::vector<Phoneme> phonemes;     ///< the lexicon pronunciation used
  Segments segments;                 ///< sil, phonemes, sil: contiguous, 0 to the recording's end
  std::vector<double> confidence;    ///< per segment, in [0, 1]
  double word_confidence = 0.0;      ///< in [0, 1]
  AlignStatus status = AlignStatus::Ok;
  std::string problem;               ///< plain-language reason when status is not Ok
};

struct AlignItem {
  std::string word;
  Recording recording;
};

class Aligner {
 public:
  /// Renders the cohort once. Throws OptionError for bad options.
  explicit Aligner(const Lexicon& lexicon, AlignOptions options = {});
  ~Aligner();
  Aligner(const Aligner&) = delete;
  Aligner& operator=(const Aligner&) = delete;

  /// Every word must be in the lexicon (InputError naming the word otherwise; callers with a
  /// list name its line first). The references are rendered together (synthesize_words).
  std::vector<WordAlignment> align(const std::vector<AlignItem>& items) const;
  WordAlignment align(const std::string& word, const Recording& recording) const;

 private:
  struct Reference;
  Reference reference(const Speech& speech) const;
  const MfccExtractor& extractor(int sample_rate_hz) const;
  WordAlignment align_one(const Reference& ref, const std::string& word, const Recording& rec) const;

  const Lexicon& lexicon_;
  AlignOptions options_;
  std::vector<std::unique_ptr<Reference>> cohort_;
  mutable std::map<int, std::unique_ptr<MfccExtractor>> extractors_;
};

}  // namespace vl::align
