// The natural talker's stimulus set: the lab's own recordings, one file per word, indexed and
// verified into a manifest (docs/formats.md §6.1).
//
// For each word of the list, FOLDER/<word>.<ext> (any container FFmpeg reads: .mp4, .mov, .mkv,
// .avi, .webm…) is opened and decoded completely with FFmpeg's libraries. A file without a video
// or an audio stream, or that fails to decode, is a problem named by file; words without a
// recording are listed. Unless every word is present and sound (or allow_missing is set, which
// tolerates missing words but never broken files), nothing is written and InputError lists
// everything (OptionError naming allow_missing when missing words are the only problem). Clips are referenced in place (manifest paths relative to DIR) or copied into DIR.
//
//   vl::VideoSetOptions o;  o.copy = true;
//   vl::build_video_set(words, {"natural", vl::TalkerKind::Video, "/lab/rec"}, o, "stimuli/natural");
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/stimuli/recordings_folder.hpp"
#include "visemelab/stimuli/talker.hpp"

namespace vl {

struct VideoSetOptions {
  bool allow_missing = false;  ///< write the set without the words that have no recording
  bool copy = false;           ///< copy recordings into DIR/<word>/ instead of referencing them
  bool quiet = false;          ///< no progress on stderr
};

struct VideoSetReport {
  std::vector<std::string> missing_words;  ///< words of the list with no recording
  std::size_t clips = 0;
};

VideoSetReport build_video_set(const std::vector<std::string>& words, const TalkerSpec& talker,
                               const VideoSetOptions& options, const std::filesystem::path& out_dir);

}  // namespace vl
