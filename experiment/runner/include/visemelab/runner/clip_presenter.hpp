// Shows a decoded clip at its native frame rate, optionally with its audio started in step
// with the frame that carries time zero, and reports what actually happened.
//
// The clip is already in memory (visemelab/media/decoded_clip.hpp). Frame 0 is drawn first (the first upload
// of a clip's texture can take a while); then the start T0 = now + lead_s is fixed, the audio
// (if any) armed to reach the DAC at T0, and frame k is due at T0 + k / fps: drawn ahead,
// swapped at its due time (frame_pacer.hpp). A frame whose whole period has passed before it
// could be drawn is skipped (counted as dropped) so the picture stays in step with the clock
// and the sound. The A/V offset reported is (first audio sample at the DAC) - (swap return of
// frame 0): positive means the sound came late.
//
//   vl::runner::PresentationReport r = vl::runner::present_clip(window, pacing, clip, request);
//   r.frames_shown; r.frames_dropped; r.av_offset_s;
#pragma once
#include <functional>
#include <optional>

#include "visemelab/runner/audio_output.hpp"
#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/runner/frame_pacer.hpp"
#include "visemelab/runner/window.hpp"

namespace vl::runner {

struct PresentationRequest {
  /// Frame 0 is due this long after it has been drawn (and the audio armed): long enough for
  /// the audio path (AudioOutput::output_latency_s) so that sound and picture start together.
  double lead_s = 0.05;
  ScreenPoint centre{0.5f, 0.5f};
  float max_width = 0.6f, max_height = 0.75f;  ///< fractions of the window
  std::function<void()> overlay;            ///< drawn on every frame (e.g. the feedback word)
  AudioOutput* audio = nullptr;             ///< play the clip's audio (feedback); null = silent
  /// Frame 0 due at this time instead of lead_s after it was drawn (a group's common start,
  /// group_gate.hpp). With audio it is not earlier than lead_s after drawing (the audio path
  /// needs that long); silent, a start already past skips the frames whose time has gone.
  std::optional<TimePoint> start_at;
};

struct PresentationReport {
  TimePoint scheduled_start;
  TimePoint first_frame;       ///< swap return of the first frame shown
  TimePoint last_frame;        ///< swap return of the last frame shown
  TimePoint end;               ///< due end of the last frame (start + frames / fps)
  int frames_expected = 0;
  int frames_shown = 0;
  int frames_dropped = 0;      ///< skipped + shown more than half a period late
  int frames_skipped = 0;      ///< never drawn: their period had passed
  double max_lateness_s = 0;   ///< worst (swap return - due time) over the frames shown
  std::optional<PlaybackReport> audio;
  std::optional<double> av_offset_s;
};

/// Presents the clip and returns after its last frame's period has begun (the caller swaps
/// the next screen at report.end) and, with audio, after every sample was delivered.
PresentationReport present_clip(Window& window, const DisplayPacing& pacing, const media::DecodedClip& clip,
                                const PresentationRequest& request);

}  // namespace vl::runner
