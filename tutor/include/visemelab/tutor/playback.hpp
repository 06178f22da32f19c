// The tutor's playback clock: which frame of a lesson to show at a given moment, at the lesson's
// frame rate (a slowed lesson simply has more frames), paused, stepped frame by frame, and
// optionally stopping at each segment's peak so the therapist can point at it. Pure logic on
// vl::TimePoint (no window), so that its schedule is tested exactly.
//
//   vl::tutor::Playback p(lesson.frames(), lesson.options().fps, lesson.peak_frames());
//   p.play(vl::monotonic_now());
//   while (!p.finished()) show(p.frame_at(vl::monotonic_now()));
#pragma once
#include <cstddef>
#include <vector>

#include "visemelab/common/clock.hpp"

namespace vl::tutor {

class Playback {
 public:
  /// `frames` >= 1; `peak_frames`: the frames to stop at when pause_at_peaks is on.
  Playback(std::size_t frames, double fps, std::vector<std::size_t> peak_frames = {});

  /// Starts (or resumes) from the current frame: frame current() + k is due at now + k / fps.
  /// From the end, starts again at frame 0.
  void play(TimePoint now);
  void pause();
  /// While paused: one frame on or back (clamped to the lesson).
  void step(int frames);
  void seek(std::size_t frame);
  void set_pause_at_peaks(bool on) { pause_at_peaks_ = on; }

  /// The frame to show at `now`. Pauses on reaching a peak frame (pause_at_peaks; each peak once
  /// per play()) and stops after the last frame has had its 1 / fps.
  std::size_t frame_at(TimePoint now);

  bool playing() const { return playing_; }
  /// The last frame's time is over (play() starts again from the beginning).
  bool finished() const { return finished_; }
  std::size_t current() const { return current_; }
  std::size_t frames() const { return frames_; }
  /// When the current run's frame 0 was (or would have been) due: the schedule's origin.
  TimePoint origin() const { return origin_; }
  /// A peak it stopped at in the last frame_at(), or frames() if none.
  std::size_t stopped_at_peak() const { return stopped_at_peak_; }

 private:
  std::size_t frames_;
  double fps_;
  std::vector<std::size_t> peaks_;
  bool pause_at_peaks_ = false, playing_ = false, finished_ = false;
  std::size_t current_ = 0, stopped_at_peak_ = 0;
  TimePoint origin_{};
  std::vector<bool> peak_done_;
};

}  // namespace vl::tutor
