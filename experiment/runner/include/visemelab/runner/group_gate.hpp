// What a session needs from the group it runs in: up to four stations whose participants see
// trial k together (docs/architecture.md, "Synchronised stations"; protocol: docs/formats.md
// §12). The runner knows only this interface; vl_stations implements it over the network
// (StationLink), and tests can implement it in-process.
//
// The session tells the group what it is doing (report()) and does what the group says
// (directive()): load trial k, start its silent clip at a time on the local clock, start the
// feedback at a time, wait, or end. Every call is non-blocking and thread-safe; the session
// polls between window events.
//   vl::runner::SessionOptions o; ...; o.group = &link;      // a vl::stations::StationLink
//   vl::runner::run_session(o);                              // joins, then follows the directives
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "visemelab/common/clock.hpp"

namespace vl::runner {

/// A trial this station has settled: "answered" (a response in the store), "timeout" or
/// "absent" (no response, a no_response event in the store).
struct SettledTrial {
  int trial_index = 0;
  std::string outcome;
  bool operator==(const SettledTrial&) const = default;
};

/// Who the session is, sent when it joins the group (and again to a restarted coordinator).
struct GroupJoin {
  std::string participant, group;
  int session = 0;
  std::string plan_sha256;
  int trials = 0;
  std::vector<SettledTrial> settled;
};

/// What the session is doing now.
struct GroupStatus {
  enum class Phase { idle, ready, answering, committed, paused, finished };
  Phase phase = Phase::idle;
  int trial_index = 0;    ///< the trial of ready/answering/committed
  std::string outcome;    ///< committed: "answered" or "timeout"
  bool operator==(const GroupStatus&) const = default;
};

inline GroupStatus group_status(GroupStatus::Phase phase, int trial_index = 0, std::string outcome = {}) {
  return GroupStatus{phase, trial_index, std::move(outcome)};
}

/// What the group asks of the session. Times are on the local monotonic clock, converted from
/// the coordinator's clock with the measured offset.
struct GroupDirective {
  enum class Kind { connecting, wait, prepare, start, feedback, finished, refused };
  Kind kind = Kind::connecting;
  int trial_index = 0;
  TimePoint at;                  ///< start: the silent clip's first frame; feedback: its first frame
  double answer_timeout_s = 0;   ///< start: no accepted answer this long after the prompt = no response
  std::vector<int> absent;       ///< trials the group did without this station (recorded as no response)
  std::string message;           ///< refused: why
};

/// The latest clock synchronisation with the coordinator (NTP-style, the round trip with the
/// smallest RTT of several): coordinator clock = local clock + offset_s.
struct GroupClockSync {
  int generation = 0;             ///< +1 per synchronisation (a restarted coordinator is synchronised anew)
  double offset_s = 0, rtt_s = 0;
  int samples = 0;
  std::string coordinator;        ///< the coordinator instance it was measured against
};

class GroupGate {
 public:
  virtual ~GroupGate() = default;
  virtual void join(const GroupJoin& who) = 0;
  virtual void report(const GroupStatus& status) = 0;
  virtual GroupDirective directive() = 0;
  /// A synchronisation not yet returned by this call (to be logged), if any.
  virtual std::optional<GroupClockSync> take_clock_sync() = 0;
  /// The local time `t` on the coordinator's clock, in seconds (the group's common clock).
  virtual double group_clock_s(TimePoint t) const = 0;
};

}  // namespace vl::runner
