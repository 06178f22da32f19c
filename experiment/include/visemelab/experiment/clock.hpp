// The two clocks the experiment records: a monotonic clock for response times and frame times
// (never jumps; CLOCK_MONOTONIC), and UTC wall time for "when did this happen" (ISO 8601 with
// milliseconds, "2024-05-01T14:03:07.123Z").
#pragma once
#include <string>

namespace vl {
/// Seconds on CLOCK_MONOTONIC (arbitrary origin, same for all processes of this boot).
double monotonic_now_s();
/// Current UTC time, ISO 8601 with milliseconds and a trailing Z.
std::string utc_now_iso8601();
}  // namespace vl
