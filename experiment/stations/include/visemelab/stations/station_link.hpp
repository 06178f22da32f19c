// A station's connection to its coordinator: the runner's GroupGate over a ZeroMQ DEALER
// (routing id = the participant), served by a background thread so that heartbeats and clock
// probes go on while the session thread draws frames or commits to its store.
//
// The thread says hello until welcomed, then synchronises its clock (`pings` round trips, the
// one with the smallest RTT kept; clock_sync.hpp), then sends the session's status every
// `heartbeat_s` and at once when it changes. A message from another coordinator instance (the
// coordinator was restarted) or `coordinator_silent_s` without a word starts over with a new
// hello, carrying every trial settled so far, and a new synchronisation. ZeroMQ reconnects the
// TCP connection itself.
//   vl::stations::StationLink link({.endpoint = "tcp://10.0.0.1:47110", .participant = "P01"});
//   session_options.group = &link;   vl::runner::run_session(session_options);
#pragma once
#include <memory>
#include <string>

#include "visemelab/runner/group_gate.hpp"

namespace vl::stations {

struct StationLinkOptions {
  std::string endpoint;       ///< "tcp://HOST:PORT"
  std::string participant;
  int pings = 8;
  double heartbeat_s = 0.1;
  double coordinator_silent_s = 1.5;
};

class StationLink final : public runner::GroupGate {
 public:
  explicit StationLink(const StationLinkOptions& options);
  /// Sends the last status (paused, finished) before closing.
  ~StationLink() override;
  StationLink(const StationLink&) = delete;
  StationLink& operator=(const StationLink&) = delete;

  void join(const runner::GroupJoin& who) override;
  void report(const runner::GroupStatus& status) override;
  runner::GroupDirective directive() override;
  std::optional<runner::GroupClockSync> take_clock_sync() override;
  double group_clock_s(TimePoint t) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vl::stations
