// A talker of a stimulus set, as given on the command line:
//   NAME=synthetic:PARAMS.json   the head driven by a parameter set
//   NAME=video:FOLDER            the lab's own recordings, one file per word (bin.mp4, bin.mov…)
//
//   vl::TalkerSpec t = vl::parse_talker("natural=video:/lab/recordings");
#pragma once
#include <filesystem>
#include <string>

namespace vl {

enum class TalkerKind { Synthetic, Video };

struct TalkerSpec {
  std::string name;               ///< written to the manifest's talker column
  TalkerKind kind = TalkerKind::Synthetic;
  std::filesystem::path source;   ///< parameter-set file or recordings folder
};

/// Throws InputError("--talker", ...) naming what is wrong with the text.
TalkerSpec parse_talker(const std::string& text);

}  // namespace vl
