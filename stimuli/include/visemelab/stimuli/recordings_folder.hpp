// The natural talker's folder of recordings, one file per word (docs/formats.md §6): which file
// holds a word. Filesystem only (no FFmpeg), so that light stages (`visemelab align`) can look
// recordings up too; video_set.hpp decodes and verifies them.
//
//   std::filesystem::path clip = vl::find_recording("/lab/recordings", "bin");   // .../bin.mov
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vl {

/// The video extensions a recording may have: .mp4 .mov .m4v .mkv .avi .webm .mpg .mpeg (any case).
const std::vector<std::string>& video_extensions();

/// FOLDER/<word>.<ext> for a recognised video extension, or empty; throws InputError if a word
/// has several recordings (ambiguous).
std::filesystem::path find_recording(const std::filesystem::path& folder, const std::string& word);

}  // namespace vl
