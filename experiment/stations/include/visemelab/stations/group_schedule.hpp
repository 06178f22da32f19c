// The coordinator's decisions, without sockets (docs/architecture.md, "Synchronised stations"):
// which trial the group is on, when each station's silent clip starts, when feedback is
// released, and what the away policy does with a station that stopped answering. The
// coordinator feeds it the stations' messages and asks it, per station, for the directive in
// force; every decision is made durable in the CoordinatorState before it is acted on.
//
// The group's trial k is the first trial that is not both settled by every station and
// released. A station that has settled k waits; one that has not is told to prepare k, and
// when every station that still needs k is ready (under "go-on": every present one), all of
// them get one start time, start_lead_s ahead. A station ready later (restarted, or back)
// gets a start of its own. Feedback is released, feedback_lead_s ahead, once every station
// has settled k (answer or timeout); under "go-on" a station away at that moment is recorded
// "absent" for k instead.
//   vl::stations::GroupSchedule g(spec, options, state, log);
//   g.hello(join, now_s);  g.status("P01", status, now_s);  g.tick(now_s);
//   vl::stations::Directive d = g.directive_for("P01");
#pragma once
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "visemelab/stations/coordinator_state.hpp"
#include "visemelab/stations/messages.hpp"

namespace vl::stations {

enum class AwayPolicy { wait, go_on };
/// "wait" / "go-on"; InputError naming `field` otherwise.
AwayPolicy parse_away_policy(const std::string& text, const std::string& field);
std::string away_policy_name(AwayPolicy p);

struct ScheduleOptions {
  AwayPolicy away = AwayPolicy::wait;
  double answer_timeout_s = 30;   ///< from the response prompt; then the trial is "no response"
  double start_lead_s = 1.5;      ///< start directive -> the clip's first frame (the ready cue shows meanwhile)
  double feedback_lead_s = 0.4;   ///< release -> feedback's first frame (the audio path needs ~0.2 s)
  double away_after_s = 1.5;      ///< a station silent this long is away
  /// OptionError naming the field: answer_timeout_s 1..600, start_lead_s 0.3..10,
  /// feedback_lead_s 0.1..10, away_after_s 0.3..60.
  void validate() const;
};

class GroupSchedule {
 public:
  using Log = std::function<void(std::string_view type, const nlohmann::json& payload)>;
  GroupSchedule(GroupSpec spec, ScheduleOptions options, CoordinatorState& state, Log log);

  /// A station (re)joins. Returns why it is refused ("" if it is not): not in the group,
  /// another plan, session or trial count.
  /// A repeated hello of the same station process (`instance`) only counts as a heartbeat.
  std::string hello(const runner::GroupJoin& who, const std::string& instance, double now_s);
  void status(const std::string& station, const runner::GroupStatus& s, double now_s);
  /// Any message from the station (its heartbeat).
  void heard(const std::string& station, double now_s);
  /// Takes the decisions that are due at `now_s`.
  void tick(double now_s);
  /// The directive in force for the station (coordinator field left empty).
  Directive directive_for(const std::string& station) const;

  bool joined(const std::string& station) const { return stations_.at(station).joined; }
  bool finished() const { return state_.finished(); }
  /// Finished, and every station has said it finished or is away.
  bool done(double now_s) const;
  int current_trial() const { return current_; }

 private:
  struct StationState {
    bool joined = false;
    std::string instance;   ///< the station process that joined
    bool present = false;
    double last_heard_s = -1e300;
    runner::GroupStatus status;
  };
  bool settled(const std::string& station, int trial_index) const;
  bool is_present(const StationState& s, double now_s) const;
  void update_presence(double now_s);
  void try_start(double now_s);
  void try_release(double now_s);
  void release(double now_s);

  GroupSpec spec_;
  ScheduleOptions options_;
  CoordinatorState& state_;
  Log log_;
  std::map<std::string, StationState> stations_;
  int current_ = 0;                       ///< the group's trial k (0 before the first tick)
  bool group_started_ = false;            ///< k's common start was given
  std::map<std::string, double> starts_;  ///< station -> k's start, coordinator clock
  std::map<int, double> feedback_at_;     ///< trial -> feedback start, coordinator clock
  std::set<std::string> waiting_logged_;  ///< "wait" policy: stations already logged as waited for at k
};

}  // namespace vl::stations
