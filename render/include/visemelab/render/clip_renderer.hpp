// ClipRenderer: one word's clip from its segments and audio, the whole pipeline
//   segments -> Cohen–Massaro tracks at the frame times -> head deform -> draw -> readback
//   -> PNG frames + H.264/AAC MP4
// with the stages overlapped: this thread deforms and draws (llvmpipe rasterises on its own
// worker threads), one thread encodes the video and another writes the PNGs, handed frames
// through bounded queues. Reuse one ClipRenderer for many clips (the stimulus set generator
// renders hundreds): the GL context, head and encoder set-up are made once.
//
// Output folder (docs/formats.md):
//   DIR/frames/00000.png ...   every video frame, as drawn (frame k shows time k / fps)
//   DIR/speech.wav             the audio whose timing produced the segments
//   DIR/clip.mp4               H.264 (yuv420p, no B-frames) + AAC, exactly the PNG frames
//   DIR/tracks.csv             the parameter values drawn, one row per frame
//   DIR/clip.json              metadata; written last, so its presence marks a complete clip
// Each file is written to a temporary and renamed; the frames go to a hidden folder renamed
// onto DIR/frames. A failure leaves no clip.json and no partial file.
//
//   vl::render::ClipRenderer clips(vl::ParameterSet::load(path), {});
//   vl::render::ClipRequest req{"bin", vl::to_segments(speech), speech, "espeak-ng"};
//   vl::render::ClipResult r = clips.render(req, "out/bin");
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "visemelab/head/head.hpp"
#include "visemelab/render/camera.hpp"
#include "visemelab/render/image.hpp"
#include "visemelab/media/video_writer.hpp"
#include "visemelab/render/clip_metadata.hpp"
#include "visemelab/speech/speech.hpp"
#include "visemelab/synthesis/parameter_set.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/synthesis/tracks.hpp"

namespace vl::render {

struct ClipSettings {
  int width_px = 640;
  int height_px = 480;
  double fps = 30.0;
  View view = View::Front;
  std::string model = "cohen-massaro";
  int msaa_samples = 4;
  bool write_frames = true;   ///< DIR/frames/*.png
  bool write_video = true;    ///< DIR/clip.mp4
  std::string x264_preset = "veryfast";
  int crf = 18;
  head::HeadOptions head;     ///< how the head is built (the midline compromise of a set given per side)
  /// The views inside the mouth (inside-front, inside-side, side-cut, top; inside_view.hpp):
  /// whether the lips are drawn, and the EPG electrodes the top view shows (head millimetres, on
  /// the palate; vl::epg::place_electrodes), each filled while the tongue touches it.
  bool lips = true;
  std::vector<glm::vec3> electrodes_mm;
};

struct ClipRequest {
  std::string word;
  Segments segments;                     ///< contiguous, from 0 s; the clip lasts until the last end
  Speech speech;                         ///< its samples become speech.wav and the MP4's audio
  std::string audio_source = "espeak-ng";  ///< recorded in clip.json ("espeak-ng", "silence", "recording")
  /// Frames to draw, frame k at k / fps. Default frame_times(): up to and including the last
  /// end. A clip timed to a recording takes the recording's round(duration x fps) instead, so
  /// that both clips have as many frames (docs/formats.md §5).
  std::optional<std::size_t> frames = std::nullopt;
  std::optional<ClipTiming> timing = std::nullopt;  ///< recorded in clip.json when the clip is timed to a recording
};

struct ClipResult {
  std::size_t frames = 0;
  double duration_s = 0.0;
  double render_wall_s = 0.0;  ///< wall time of render(), all stages
  std::filesystem::path folder;
};

class ClipRenderer {
 public:
  /// Creates the offscreen GL context on the calling thread; use the object from this thread.
  ClipRenderer(const ParameterSet& set, const ClipSettings& settings);
  ~ClipRenderer();
  ClipRenderer(const ClipRenderer&) = delete;
  ClipRenderer& operator=(const ClipRenderer&) = delete;

  /// Renders and writes the clip folder (see above). Throws InputError for bad segments.
  ClipResult render(const ClipRequest& request, const std::filesystem::path& folder);

  /// The tracks the clip shows: the model at frame_times(duration, fps), or at k / fps for
  /// k < frames when a frame count is given.
  Tracks tracks(const Segments& segments, std::optional<std::size_t> frames = std::nullopt) const;
  /// One picture of the head at the given parameter values (set order).
  Image draw(std::span<const double> values);
  /// One picture at time t of the utterance (the model evaluated at t).
  Image draw_at(const Segments& segments, double t_s);
  /// Parameter values with every parameter at its neutral.
  std::vector<double> neutral_values() const;

  const ClipSettings& settings() const;
  const ParameterSet& parameter_set() const;
  const head::Head& head() const;
  /// GL renderer description (recorded in clip.json).
  std::string renderer_description() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// The Cohen–Massaro peak of segment `index`: its centre plus the median peak offset of the
/// phoneme's definitions (the moment a still of that phoneme shows).
double peak_time_s(const ParameterSet& set, const Segments& segments, std::size_t index);

/// A still picture asked for beside a clip: a phoneme's peak, or the neutral face.
struct Still {
  std::string name;               ///< ARPAbet phoneme ("aa") or "neutral"
  std::optional<double> time_s;   ///< peak_time_s of the phoneme's first segment; none: neutral
};

/// Resolves still names against the utterance before any rendering, so a bad name costs no
/// clip. Throws OptionError("stills", ...) for a name that is neither an ARPAbet phoneme nor
/// "neutral", or a phoneme that does not occur in the segments (`word` names the utterance).
std::vector<Still> resolve_stills(const ParameterSet& set, const Segments& segments,
                                  const std::vector<std::string>& names, const std::string& word);

/// Draws a still with the renderer (the utterance's tracks at its time, or the neutral face)
/// and writes it, atomically, as DIR/still-<name>.png. Returns the path.
std::filesystem::path write_still(ClipRenderer& renderer, const Segments& segments, const Still& still,
                                  const std::filesystem::path& dir);

/// Silent audio (22050 Hz) as long as the segments, for clips rendered from a segments file.
Speech silent_speech(const std::string& word, const Segments& segments);

}  // namespace vl::render
