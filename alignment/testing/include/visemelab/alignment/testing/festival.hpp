// Festival as an independent talker for the aligner's accuracy test and benchmark and the timed
// stimuli test (vl_alignment_testing, not part of
// vl_alignment): Debian's `festival` with the `kal_diphone` voice (festvox-kallpc16k) speaks
// words at a duration stretch and saves the wave (16 kHz) and its segment end times, which are
// exact for a diphone synthesiser: they are where it joined its units.
//
// Festival's US phone set (radio phones) is CMUdict's ARPAbet in lower case, plus `pau`
// (silence), `ax` (schwa) and `axr` (r-coloured schwa); festival_to_arpabet() maps ax to ah and
// axr to er, as CMUdict writes them, pau to sil (docs/formats.md, "Aligned recordings").
//
//   auto words = vl::align::testing::speak_with_festival({"stew", "bat"}, 1.3, dir);
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "visemelab/synthesis/segments.hpp"

namespace vl::align::testing {

std::optional<Phoneme> festival_to_arpabet(const std::string& phone);

/// A `.segs` file of utt.save.segs: header lines up to "#", then "END_S 100 PHONE" per line.
/// Returns contiguous segments from 0 (pau as sil). Throws InputError naming file and line.
Segments read_festival_segs(const std::filesystem::path& path);

struct FestivalWord {
  std::string word;
  std::filesystem::path wav;
  Segments segments;
};

/// One `festival -b` run that speaks every word with Duration_Stretch `stretch` into
/// dir/<word>.wav and dir/<word>.segs. Throws std::runtime_error if festival fails.
std::vector<FestivalWord> speak_with_festival(const std::vector<std::string>& words, double stretch,
                                              const std::filesystem::path& dir);

/// True if `festival` and the kal_diphone voice are installed.
bool festival_available();

}  // namespace vl::align::testing
