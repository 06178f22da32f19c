// The stations protocol's messages (docs/formats.md §12): one JSON object per ZeroMQ message,
// "format": "visemelab.stations.v1" and a "type". Stations (DEALER, routing id = participant)
// send hello, ping and status; the coordinator (ROUTER) answers with welcome, refused, pong
// and directive, every one naming its instance so that a station notices a restarted
// coordinator. Every message is idempotent: a station re-sends its status every 100 ms and the
// coordinator answers each with the directive in force, so a lost or repeated message changes
// nothing.
//   std::string wire = vl::stations::encode(vl::stations::Ping{3, vl::monotonic_now_s()});
//   vl::stations::StationMessage m = vl::stations::decode_station_message(wire);  // InputError if malformed
#pragma once
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "visemelab/runner/group_gate.hpp"

namespace vl::stations {

inline constexpr std::string_view kProtocolFormat = "visemelab.stations.v1";

// --- station -> coordinator -----------------------------------------------------------------

/// Joining (again): who the station is and which trials its store has settled.
struct Hello {
  runner::GroupJoin who;
  std::string station;   ///< this station process's instance id: a repeated hello from it changes nothing
};
/// A clock-synchronisation probe: the station's monotonic time when sent.
struct Ping {
  int ping_id = 0;
  double station_s = 0;
};
/// What the station is doing; also its heartbeat.
struct Status {
  std::string participant;
  runner::GroupStatus status;
};
using StationMessage = std::variant<Hello, Ping, Status>;

// --- coordinator -> station -----------------------------------------------------------------

struct Welcome {
  std::string coordinator;        ///< this coordinator process's instance id
  double answer_timeout_s = 0;
  std::string away_policy;        ///< "wait" or "go-on"
};
/// The hello does not fit the group (other plan, session, trial count, unknown participant).
struct Refused {
  std::string coordinator;
  std::string message;
};
/// The answer to a ping: the coordinator's monotonic time when it answered.
struct Pong {
  std::string coordinator;
  int ping_id = 0;
  double station_s = 0, coordinator_s = 0;
};
/// What the station should do now; `at_s` on the coordinator's clock.
struct Directive {
  std::string coordinator;
  runner::GroupDirective::Kind kind = runner::GroupDirective::Kind::wait;
  int trial_index = 0;
  double at_s = 0;
  double answer_timeout_s = 0;
  std::vector<int> absent;
};
using CoordinatorMessage = std::variant<Welcome, Refused, Pong, Directive>;

std::string encode(const StationMessage& m);
std::string encode(const CoordinatorMessage& m);
/// Throw InputError("message", ...) naming what is wrong: not JSON, another format, an unknown
/// type, a missing or mistyped field.
StationMessage decode_station_message(std::string_view text);
CoordinatorMessage decode_coordinator_message(std::string_view text);

std::string phase_name(runner::GroupStatus::Phase p);
std::string kind_name(runner::GroupDirective::Kind k);

}  // namespace vl::stations
