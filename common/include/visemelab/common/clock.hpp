// The project's one clock. Durations and time stamps that are compared with each other come
// from CLOCK_MONOTONIC (never jumps with NTP or daylight saving; libstdc++'s steady_clock is
// the same clock), "when did this happen" labels from UTC wall time.
//   vl::Stopwatch watch;
//   ... work ...
//   report.wall_s = watch.elapsed_s();
//   store.stamp(vl::monotonic_now_s(), vl::utc_now_iso8601());   // "2024-05-01T14:03:07.123Z"
#pragma once
#include <string>

namespace vl {

/// Seconds on CLOCK_MONOTONIC (arbitrary origin, the same for every process of this boot).
double monotonic_now_s();

/// Current UTC time, ISO 8601 with milliseconds and a trailing Z.
std::string utc_now_iso8601();

/// Seconds since construction (or the last restart()) on the monotonic clock.
class Stopwatch {
 public:
  Stopwatch() : start_s_(monotonic_now_s()) {}
  double elapsed_s() const { return monotonic_now_s() - start_s_; }
  void restart() { start_s_ = monotonic_now_s(); }

 private:
  double start_s_;
};

}  // namespace vl
