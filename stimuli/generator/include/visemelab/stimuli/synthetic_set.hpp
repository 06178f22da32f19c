// The synthetic talker's stimulus set: every word rendered by the head with one parameter set
// (docs/formats.md §5, §6.1), one subfolder per word (render/clip_renderer.hpp's clip folder), indexed in
// DIR/manifest.csv.
//
// Incremental and resumable: a word whose DIR/<word>/clip.json records the same inputs (word,
// parameter-set SHA-256, size, fps, view, model, software version) and whose clip.mp4 still has
// the recorded hash is kept; every other word is rendered. The manifest is rewritten after every
// clip, so an interrupted run loses at most the clips in flight and the next run resumes.
// Rows of other talkers in an existing manifest are kept; rows of this talker for words no
// longer in the list are dropped (their folders stay on disk).
//
// Timed to the natural talker (timing_from, natural_timing.hpp): each clip takes the segments
// aligned from the natural set's recording of the same word instead of espeak-ng's, lasts as
// long as that recording (round(duration x fps) frames, frame k at k / fps) and is silent, or,
// with audio_from_recording, carries that recording's sound. The alignment is kept beside the
// clip as DIR/<word>/timing.csv; clip.json ("timing") and the manifest (timing_* columns)
// record the natural set, the recording's SHA-256 and the alignment's (docs/formats.md §5, §6.1).
// Every word is aligned and checked before anything is written.
//
// Both cores: `workers` threads, each with its own offscreen GL context and ClipRenderer, take
// words from a shared counter (espeak-ng calls are serialised inside vl_speech).
//
//   vl::SyntheticSetOptions o;               // 640x480, 30 fps, front, 2 workers
//   auto r = vl::build_synthetic_set(words, vl::TalkerSpec{"baseline", vl::TalkerKind::Synthetic, "baseline.json"}, o, "stim/baseline");
//   r.rendered; r.reused;
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "visemelab/stimuli/talker.hpp"

namespace vl::head {
struct HeadShape;  // visemelab/head/head.hpp: a reshaped talker's rest geometry
}  // namespace vl::head

namespace vl {

struct SyntheticSetOptions {
  int width_px = 640;
  int height_px = 480;
  double fps = 30.0;
  std::string view = "front";  ///< a camera view of render/camera.hpp, the face's or one inside the mouth
  bool lips = true;            ///< the views inside the mouth: draw the lips
  /// The top view: the EPG layout whose electrodes it shows (data/epg_layouts/<name>.json).
  std::string epg_layout = "reading62";  // epg::kDefaultLayout (this header does not include vl_epg)
  int workers = 2;             ///< render threads (one GL context each)
  bool write_frames = false;   ///< also keep DIR/<word>/frames/*.png (slow: PNG encoding)
  bool quiet = false;          ///< no progress on stderr
  std::filesystem::path timing_from;   ///< a natural stimulus set: time each clip to its recording
  bool audio_from_recording = false;   ///< with timing_from: the clip's sound is that recording's
  double timing_min_confidence = 0.4;  ///< with timing_from: alignments below are refused
  /// Another talker's head (HeadOptions::shape; null: the canonical head). Its SHA-256 goes into
  /// every clip.json (head_sha256) and the manifest; a clip drawn with another head is redrawn.
  std::shared_ptr<const head::HeadShape> head_shape;

  /// Throws OptionError naming the field: sides even and within [16, 4096] (H.264 with
  /// yuv420p), fps in (0, 240], a known view, workers 1 to 16, audio_from_recording only with
  /// timing_from, timing_min_confidence in [0, 1].
  void validate() const;
};

struct SyntheticSetReport {
  std::size_t rendered = 0;
  std::size_t reused = 0;
  std::size_t frames = 0;          ///< frames of the clips rendered in this run
  double clips_duration_s = 0.0;   ///< total duration of all clips of the set
  double wall_s = 0.0;             ///< wall time of this run
  double timing_wall_s = 0.0;      ///< of which reading and aligning the natural recordings
};

/// Throws OptionError for a bad option or talker field, InputError naming the parameter-set file
/// or a word that cannot be synthesised; clips finished before the error stay in the manifest.
/// With timing_from, every problem of the natural set (load_natural_timing) is found first and
/// nothing is written.
/// `talker` must be synthetic (std::invalid_argument otherwise).
SyntheticSetReport build_synthetic_set(const std::vector<std::string>& words, const TalkerSpec& talker,
                                       const SyntheticSetOptions& options, const std::filesystem::path& out_dir);

}  // namespace vl
