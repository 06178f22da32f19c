// clip.json: what a rendered clip is and what made it (format "visemelab.clip.v1",
// docs/formats.md). Written last into a clip folder, so its presence marks a complete
// clip; the stimulus generator reads it back to decide whether a clip must be re-rendered.
//
//   vl::render::ClipMetadata m = vl::render::read_clip_metadata("out/bin/clip.json");
//   if (m.parameter_set_sha256 != set.sha256()) { ... re-render ... }
#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "visemelab/synthesis/segments.hpp"

namespace vl::render {

inline constexpr const char* kClipFormat = "visemelab.clip.v1";

/// Where a clip's timing came from when it was timed to a natural recording (`stimuli
/// --timing-from`, docs/formats.md §5 "timing"): the natural set, the recording and the alignment.
struct ClipTiming {
  std::string natural_set;        ///< the natural stimulus set's folder, as given
  std::string talker;             ///< the natural talker's name in that set's manifest
  std::string recording;          ///< the recording the clip was timed from (the natural clip file)
  std::string recording_sha256;   ///< of that file (= the natural manifest's sha256)
  std::string alignment;          ///< the alignment file in the clip folder ("timing.csv")
  std::string alignment_sha256;   ///< of that file
  double confidence = 0.0;        ///< the alignment's word confidence, in [0, 1]
  bool operator==(const ClipTiming&) const = default;
};

struct ClipMetadata {
  std::string word;
  Segments segments;
  std::string parameter_set;         ///< the set's name
  std::string parameter_set_path;    ///< file it was loaded from (empty if built in memory)
  std::string parameter_set_sha256;
  std::string coarticulation_model;  ///< "cohen-massaro"
  double fps = 30.0;
  std::size_t frames = 0;
  double duration_s = 0.0;
  int width_px = 0, height_px = 0;
  std::string view;                  ///< camera.hpp's view names: "front", ..., "side-cut", "top"
  std::string audio_source;          ///< "espeak-ng", "silence" or "recording"
  int audio_sample_rate_hz = 0;
  std::string speech_sha256;         ///< of speech.wav
  std::string clip_sha256;           ///< of clip.mp4 (empty if no video was written)
  std::string video_codec;           ///< e.g. "libx264 veryfast crf 18 yuv420p, no B-frames"
  std::string audio_codec;           ///< "aac 64 kbit/s"
  bool frames_written = true;        ///< frames/NNNNN.png present
  std::string renderer;              ///< GL_RENDERER; GL_VERSION
  std::string software_version;
  std::optional<ClipTiming> timing;  ///< only for a clip timed to a natural recording
  /// Only for a set that gives parameters per side: the head's midline compromise (HeadOptions).
  std::optional<double> midline_blend_mm;
  /// Only for a view inside the mouth: whether the lips were drawn, and how many EPG electrodes
  /// the top view showed.
  std::optional<bool> lips;
  std::optional<std::size_t> electrodes;
  /// Only for a reshaped talker's head (HeadOptions::shape): the SHA-256 of its talker file
  /// (docs/formats.md §5 "head_sha256"). Absent, or "canonical" in a file, for the built-in head.
  std::optional<std::string> head_sha256;
};

nlohmann::ordered_json to_json(const ClipMetadata& m);
/// Throws InputError naming the file and the key on a missing or mistyped field.
ClipMetadata read_clip_metadata(const std::filesystem::path& path);

}  // namespace vl::render
