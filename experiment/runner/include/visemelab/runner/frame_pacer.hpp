// Frame pacing that does not trust vsync blindly.
//
// The runner asks for swap interval 1, so on a real display glfwSwapBuffers blocks until the
// next vertical blank. Under Xvfb (and with some drivers or compositors) swaps return at once
// (2,000+ frames/s measured under Xvfb; docs/architecture.md, "Pitfalls").
// probe_display_pacing() measures the swap interval once per session; the presenter then
// sleeps until each frame's due time on the
// monotonic clock before swapping: right up to the due time when swaps return early, or to
// half a refresh before it when swaps block (the swap then lands on the blank nearest the due
// time). Frame k of a clip starting at T0 is due at T0 + k / fps (its native rate).
//
//   vl::runner::DisplayPacing p = vl::runner::probe_display_pacing(window, draw_screen);
//   if (p.swap_returns_early) log("pacing by clock");
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "visemelab/runner/window.hpp"

namespace vl::runner {

struct DisplayPacing {
  double nominal_refresh_hz = 0;     ///< what the platform reports (0 = unknown)
  double measured_swap_interval_s = 0;  ///< median time between consecutive swap returns
  bool swap_returns_early = false;   ///< swaps do not wait for a refresh: pace by the clock
  double measured_swap_cost_s = 0;   ///< median duration of a swap call of a drawn frame
  /// Refresh interval assumed for scheduling (nominal, else 60 Hz).
  double refresh_interval_s() const { return nominal_refresh_hz > 0 ? 1.0 / nominal_refresh_hz : 1.0 / 60.0; }
  /// How long before a frame's due time the presenter issues its swap: the swap's own cost
  /// when swaps return early (so the swap completes at the due time), half a refresh when they
  /// block until the vertical blank.
  double swap_lead_s() const { return swap_returns_early ? measured_swap_cost_s : 0.5 * refresh_interval_s(); }
};

/// Decides from measured swap intervals (seconds between consecutive swap returns): swaps
/// "return early" when the median interval is under half the refresh interval.
DisplayPacing classify_swap_intervals(double nominal_refresh_hz, std::vector<double> intervals_s,
                                      std::vector<double> swap_costs_s = {});

/// Swaps `swaps` frames drawn by `draw` (between begin_frame and present) and classifies them.
DisplayPacing probe_display_pacing(Window& window, const std::function<void()>& draw, int swaps = 24);

/// Per-frame bookkeeping of one presentation: which frames were shown on time, late or skipped.
class FrameSchedule {
 public:
  FrameSchedule(TimePoint start, double fps, int frames);
  TimePoint due(int k) const;          ///< start + k / fps
  TimePoint end() const { return due(frames_); }
  double period_s() const { return 1.0 / fps_; }
  int frames() const { return frames_; }
  /// True if frame k should be skipped because its whole display period has already passed
  /// at `t` (showing it would only delay every later frame and the audio it is in step with).
  bool should_skip(int k, TimePoint t) const { return t >= due(k + 1); }
  /// Records that frame k was shown at `t` (swap return). A frame shown more than half a frame
  /// period after its due time counts as dropped too: the previous frame stood in for it.
  void shown(int k, TimePoint t);
  void skipped(int k);

  int frames_shown() const { return shown_; }
  int frames_dropped() const { return dropped_; }
  int frames_skipped() const { return skipped_; }
  double max_lateness_s() const { return max_late_s_; }
  TimePoint first_shown() const { return first_; }
  TimePoint last_shown() const { return last_; }

 private:
  TimePoint start_;
  double fps_;
  int frames_;
  int shown_ = 0, dropped_ = 0, skipped_ = 0;
  double max_late_s_ = 0;
  TimePoint first_, last_;
};

}  // namespace vl::runner
