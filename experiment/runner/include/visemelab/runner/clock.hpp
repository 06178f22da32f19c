// The runner's one time base: the monotonic clock (CLOCK_MONOTONIC via std::chrono::steady_clock).
//
// Every time the runner logs (frame swaps, key presses, audio DAC times) is a point on this
// clock, so differences between them are immune to wall-clock adjustments (NTP, DST). It is
// the same clock as vl::monotonic_now_s() (visemelab/experiment/clock.hpp), which stamps the
// trial store's events; monotonic_s() converts. UTC appears only as a label.
//   vl::runner::TimePoint t0 = vl::runner::now();
//   double waited_s = vl::runner::seconds_between(t0, vl::runner::now());
#pragma once
#include <chrono>

namespace vl::runner {

using Clock = std::chrono::steady_clock;
using TimePoint = Clock::time_point;

inline TimePoint now() { return Clock::now(); }
inline double seconds_between(TimePoint from, TimePoint to) {
  return std::chrono::duration<double>(to - from).count();
}
inline TimePoint after_seconds(TimePoint from, double s) {
  return from + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}
/// Sleeps until `t` (returns at once if `t` is past).
void sleep_until(TimePoint t);
/// Seconds on CLOCK_MONOTONIC, the unit of the store's `monotonic_s` (libstdc++'s
/// steady_clock is CLOCK_MONOTONIC since boot).
inline double monotonic_s(TimePoint t) { return std::chrono::duration<double>(t.time_since_epoch()).count(); }

}  // namespace vl::runner
