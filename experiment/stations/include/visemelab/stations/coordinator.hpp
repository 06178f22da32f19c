// The coordinator of up to four stations (`visemelab run --stations ...`): a ZeroMQ ROUTER
// bound to a TCP endpoint, answering each station's hello, pings and status with the
// directive in force (group_schedule.hpp), its session state durable in a SQLite file
// (coordinator_state.hpp) and every decision printed as a JSON line (docs/formats.md §12).
// It shows nothing itself; the stations are ordinary session runners (group_gate.hpp).
//   vl::stations::CoordinatorOptions o; o.plan = "PLAN"; o.session = 1; o.stations = {"P01", "P02"};
//   o.endpoint = "tcp://127.0.0.1:47110"; o.state = "group.sqlite"; o.events = "-";
//   vl::stations::Coordinator c(o);           // binds; c.endpoint() is the bound address
//   std::atomic<bool> stop{false};  c.run(stop);   // returns when the group session is over
#pragma once
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "visemelab/stations/group_schedule.hpp"

namespace vl::stations {

struct CoordinatorOptions {
  std::filesystem::path plan;
  int session = 0;
  std::vector<std::string> stations;   ///< participants, 1 to 4, each in the plan
  /// ZeroMQ endpoint to bind, "tcp://HOST:PORT" (port "*": any free one, see Coordinator::endpoint()).
  std::string endpoint = "tcp://*:47110";
  std::filesystem::path state;         ///< the coordinator's SQLite state, created if absent
  std::string events;                  ///< "" none, "-" stdout, else a file (appended)
  ScheduleOptions schedule;
  /// OptionError naming the field: stations (1 to 4, no repeats), session (>= 1), state
  /// (required), endpoint (tcp://...), and schedule's fields.
  void validate() const;
};

class Coordinator {
 public:
  /// Reads the plan (InputError for a participant it does not list, or stations whose sessions
  /// differ in length), opens the state and binds.
  explicit Coordinator(const CoordinatorOptions& options);
  ~Coordinator();
  Coordinator(const Coordinator&) = delete;
  Coordinator& operator=(const Coordinator&) = delete;

  /// The bound endpoint ("tcp://127.0.0.1:40123").
  std::string endpoint() const;
  /// Serves the stations until the group session is over (every trial settled by every
  /// station and released, and every present station told so) or `stop` is set.
  /// Returns true if the session is over.
  bool run(const std::atomic<bool>& stop);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vl::stations
