#include "visemelab/runner/clip_presenter.hpp"

#include <algorithm>

namespace vl::runner {

PresentationReport present_clip(Window& window, const DisplayPacing& pacing, const media::DecodedClip& clip,
                                const PresentationRequest& req) {
  const int n = static_cast<int>(clip.frames.size());
  auto draw = [&](int k) {
    window.begin_frame();
    if (req.overlay) req.overlay();
    window.draw_video_frame(clip.frame(k), req.centre, req.max_width, req.max_height);
    window.finish_drawing();
  };
  draw(0);
  const TimePoint earliest = after_seconds(monotonic_now(), req.lead_s);
  const TimePoint start = !req.start_at ? earliest : req.audio ? std::max(*req.start_at, earliest) : *req.start_at;
  FrameSchedule schedule(start, clip.fps, n);
  const double swap_lead_s = pacing.swap_lead_s();
  if (req.audio) req.audio->play_at(clip.audio, start);

  for (int k = 0; k < n; ++k) {
    if (k > 0) {
      if (schedule.should_skip(k, monotonic_now())) {
        schedule.skipped(k);
        continue;
      }
      draw(k);
    }
    sleep_until(after_seconds(schedule.due(k), -swap_lead_s));
    schedule.shown(k, window.present());
    window.poll();  // keep the window responsive; keys stay queued for the caller
  }

  PresentationReport r;
  r.scheduled_start = start;
  r.first_frame = schedule.first_shown();
  r.last_frame = schedule.last_shown();
  r.end = schedule.end();
  r.frames_expected = n;
  r.frames_shown = schedule.frames_shown();
  r.frames_dropped = schedule.frames_dropped();
  r.frames_skipped = schedule.frames_skipped();
  r.max_lateness_s = schedule.max_lateness_s();
  if (req.audio) {
    const double audio_s = clip.audio_format.sample_rate_hz > 0
                               ? static_cast<double>(clip.audio_frames()) / clip.audio_format.sample_rate_hz
                               : 0.0;
    const double remaining_s = seconds_between(monotonic_now(), start) + audio_s;
    r.audio = req.audio->wait_until_done(std::max(0.0, remaining_s) + 2.0 + req.audio->output_latency_s());
    if (r.audio->frames_delivered > 0) r.av_offset_s = seconds_between(r.first_frame, r.audio->first_sample_dac);
  }
  return r;
}

}  // namespace vl::runner
