// vl::tutor::Playback (playback.hpp).
#include "visemelab/tutor/playback.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vl::tutor {

Playback::Playback(std::size_t frames, double fps, std::vector<std::size_t> peak_frames)
    : frames_(frames), fps_(fps), peaks_(std::move(peak_frames)), stopped_at_peak_(frames) {
  if (frames_ == 0) throw std::invalid_argument("Playback: a lesson has at least one frame");
  if (!(fps_ > 0.0)) throw std::invalid_argument("Playback: fps must be positive");
  std::sort(peaks_.begin(), peaks_.end());
}

void Playback::play(TimePoint now) {
  if (finished_) current_ = 0;
  finished_ = false;
  playing_ = true;
  // The current frame is due now: frame 0 of this run's schedule was due current / fps before.
  origin_ = after_seconds(now, -static_cast<double>(current_) / fps_);
  // A peak at the frame resumed from is not stopped at again.
  peak_done_.assign(peaks_.size(), false);
  for (std::size_t i = 0; i < peaks_.size(); ++i) peak_done_[i] = peaks_[i] <= current_;
}

void Playback::pause() { playing_ = false; }

void Playback::step(int frames) {
  playing_ = false;
  finished_ = false;
  const long next = static_cast<long>(current_) + frames;
  current_ = static_cast<std::size_t>(std::clamp<long>(next, 0, static_cast<long>(frames_) - 1));
}

void Playback::seek(std::size_t frame) {
  finished_ = false;
  current_ = std::min(frame, frames_ - 1);
}

std::size_t Playback::frame_at(TimePoint now) {
  stopped_at_peak_ = frames_;
  if (!playing_) return current_;
  const double elapsed_s = seconds_between(origin_, now);
  if (elapsed_s >= static_cast<double>(frames_) / fps_) {
    current_ = frames_ - 1;
    playing_ = false;
    finished_ = true;
  } else {
    current_ = static_cast<std::size_t>(std::max(0.0, std::floor(elapsed_s * fps_)));
  }
  if (pause_at_peaks_) {
    for (std::size_t i = 0; i < peaks_.size(); ++i) {
      if (peak_done_[i] || peaks_[i] > current_) continue;
      // Stop at the first peak reached (even if the clock ran past it: it is shown, held).
      peak_done_[i] = true;
      current_ = peaks_[i];
      playing_ = false;
      finished_ = false;
      stopped_at_peak_ = peaks_[i];
      break;
    }
  }
  return current_;
}

}  // namespace vl::tutor
