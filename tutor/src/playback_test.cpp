// The tutor's playback clock (playback.hpp) on made-up times: the frame due at each moment, the
// end after the last frame's 1 / fps (so a quarter-speed lesson, four times the frames, lasts
// four times as long), pausing at peaks once each, stepping and resuming.
#include <gtest/gtest.h>

#include "visemelab/tutor/playback.hpp"

namespace vl::tutor {
namespace {

TimePoint at(TimePoint t0, double s) { return after_seconds(t0, s); }

TEST(Playback, ShowsTheFrameDueAndEndsAfterTheLastFramesTime) {
  const TimePoint t0 = monotonic_now();
  Playback p(20, 30.0);
  p.play(t0);
  EXPECT_EQ(p.frame_at(at(t0, 0.0)), 0u);
  EXPECT_EQ(p.frame_at(at(t0, 0.034)), 1u);
  EXPECT_EQ(p.frame_at(at(t0, 0.5)), 15u);
  EXPECT_FALSE(p.finished());
  EXPECT_EQ(p.frame_at(at(t0, 19.5 / 30)), 19u);
  EXPECT_FALSE(p.finished()) << "the last frame still has its 1/30 s";
  EXPECT_EQ(p.frame_at(at(t0, 20.0 / 30 + 1e-6)), 19u);
  EXPECT_TRUE(p.finished());
  EXPECT_FALSE(p.playing());
  // A quarter-speed lesson of the same word: 4 x 19 + 1 frames, over four times as long.
  Playback q(77, 30.0);
  q.play(t0);
  q.frame_at(at(t0, 77.0 / 30 - 0.001));
  EXPECT_FALSE(q.finished());
  q.frame_at(at(t0, 77.0 / 30 + 0.001));
  EXPECT_TRUE(q.finished());
}

TEST(Playback, PausesAtEachPeakOnceAndResumesFromIt) {
  const TimePoint t0 = monotonic_now();
  Playback p(30, 30.0, {10, 20});
  p.set_pause_at_peaks(true);
  p.play(t0);
  EXPECT_EQ(p.frame_at(at(t0, 0.2)), 6u);
  EXPECT_EQ(p.frame_at(at(t0, 0.4)), 10u) << "stopped at the first peak though the clock ran on";
  EXPECT_EQ(p.stopped_at_peak(), 10u);
  EXPECT_FALSE(p.playing());
  EXPECT_EQ(p.frame_at(at(t0, 5.0)), 10u) << "held while paused";
  const TimePoint t1 = at(t0, 5.0);
  p.play(t1);
  EXPECT_EQ(p.frame_at(at(t1, 1.0 / 30 + 1e-6)), 11u) << "resumed from the peak, not stopped there again";
  EXPECT_EQ(p.frame_at(at(t1, 0.5)), 20u);
  EXPECT_EQ(p.stopped_at_peak(), 20u);
  p.play(at(t1, 1.0));
  EXPECT_EQ(p.frame_at(at(t1, 2.0)), 29u);
  EXPECT_TRUE(p.finished());
}

TEST(Playback, StepsFrameByFrameWithinTheLessonAndPlaysAgainFromTheEnd) {
  const TimePoint t0 = monotonic_now();
  Playback p(5, 30.0);
  p.step(-1);
  EXPECT_EQ(p.current(), 0u);
  p.step(3);
  EXPECT_EQ(p.current(), 3u);
  p.step(10);
  EXPECT_EQ(p.current(), 4u);
  p.play(t0);
  p.frame_at(at(t0, 1.0));
  EXPECT_TRUE(p.finished());
  p.play(at(t0, 2.0));
  EXPECT_EQ(p.frame_at(at(t0, 2.0)), 0u) << "from the end, again from the start";
  EXPECT_THROW(Playback(0, 30.0), std::invalid_argument);
}

}  // namespace
}  // namespace vl::tutor
