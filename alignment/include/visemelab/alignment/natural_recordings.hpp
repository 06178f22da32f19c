// A word's recording in the natural talker's folder (docs/formats.md §6, one file per word):
// FOLDER/<word>.wav if there is one, else the word's video (vl::find_recording: .mp4 .mov ...),
// whose sound the `ffmpeg` program (Debian ffmpeg) extracts to a temporary mono 16-bit WAV.
// ffmpeg runs as a separate process, so `visemelab align` loads no FFmpeg library itself.
//
//   std::filesystem::path f = vl::align::word_recording_file("/lab/recordings", "bin");  // bin.wav or bin.mov
//   vl::align::Recording r = vl::align::read_word_recording(f);
#pragma once
#include <filesystem>
#include <string>

#include "visemelab/alignment/recording.hpp"

namespace vl::align {

/// FOLDER/<word>.wav, else the video find_recording() finds, else empty. Throws InputError
/// when the word has several videos.
std::filesystem::path word_recording_file(const std::filesystem::path& folder, const std::string& word);

/// read_recording() for a .wav file; for a video, its sound through ffmpeg (InputError naming
/// the video when ffmpeg is missing or cannot read it). The Recording's source is `file`.
Recording read_word_recording(const std::filesystem::path& file);

}  // namespace vl::align
