// A talker of a stimulus set: the synthetic head driven by a parameter set, or the lab's own
// recordings, one file per word (bin.mp4, bin.mov...). The command line spells it
// NAME=synthetic:PARAMS.json or NAME=video:FOLDER (parsed in app/talker_option.hpp).
//
//   vl::TalkerSpec t{"natural", vl::TalkerKind::Video, "/lab/recordings"};
//   t.validate();
#pragma once
#include <filesystem>
#include <string>

namespace vl {

enum class TalkerKind { Synthetic, Video };

struct TalkerSpec {
  std::string name;               ///< written to the manifest's talker column
  TalkerKind kind = TalkerKind::Synthetic;
  std::filesystem::path source;   ///< parameter-set file or recordings folder

  /// Throws OptionError naming the field: `name` must be non-empty, without spaces, commas,
  /// quotes or '/' (it is a CSV field and a folder name); `source` must be given.
  void validate() const;
};

}  // namespace vl
