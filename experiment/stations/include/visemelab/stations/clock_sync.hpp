// Clock synchronisation of a station with its coordinator, NTP-style (RFC 5905's on-wire
// offset and delay with one coordinator timestamp): the station sends a ping at t0 (its
// clock), the coordinator answers with its clock T, the station receives at t1. Then
//   rtt = t1 - t0,   offset = T - (t0 + t1) / 2      (coordinator clock = station clock + offset)
// with an error of at most rtt / 2. Of several round trips the one with the smallest RTT is
// kept: queueing delays only ever lengthen a round trip, so the shortest is the least skewed.
//   vl::stations::ClockSyncEstimator est;
//   est.add({t0, coordinator_s, t1});  ...
//   std::optional<vl::stations::ClockSample> best = est.best();   // best->offset_s()
#pragma once
#include <optional>
#include <vector>

namespace vl::stations {

struct ClockSample {
  double sent_s = 0;          ///< station clock, ping sent
  double coordinator_s = 0;   ///< coordinator clock, pong sent
  double received_s = 0;      ///< station clock, pong received
  double rtt_s() const { return received_s - sent_s; }
  double offset_s() const { return coordinator_s - 0.5 * (sent_s + received_s); }
};

class ClockSyncEstimator {
 public:
  /// Keeps a sample whose round trip is not negative (a pong cannot come before its ping).
  void add(const ClockSample& s);
  /// The sample with the smallest RTT; nullopt before the first.
  std::optional<ClockSample> best() const;
  int samples() const { return static_cast<int>(samples_.size()); }
  void clear() { samples_.clear(); }

 private:
  std::vector<ClockSample> samples_;
};

}  // namespace vl::stations
