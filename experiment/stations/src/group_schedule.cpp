#include "visemelab/stations/group_schedule.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "visemelab/common/error.hpp"

namespace vl::stations {
namespace {

using nlohmann::json;
using Phase = runner::GroupStatus::Phase;
using Kind = runner::GroupDirective::Kind;

void check_range(double v, double lo, double hi, const char* field) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw OptionError(field, (std::ostringstream() << v << " is out of range: seconds from " << lo << " to " << hi).str());
  }
}

}  // namespace

AwayPolicy parse_away_policy(const std::string& text, const std::string& field) {
  if (text == "wait") return AwayPolicy::wait;
  if (text == "go-on") return AwayPolicy::go_on;
  throw InputError(field, "'" + text + "' is not an away policy: wait or go-on");
}

std::string away_policy_name(AwayPolicy p) { return p == AwayPolicy::wait ? "wait" : "go-on"; }

void ScheduleOptions::validate() const {
  check_range(answer_timeout_s, 1, 600, "answer_timeout_s");
  check_range(start_lead_s, 0.3, 10, "start_lead_s");
  check_range(feedback_lead_s, 0.1, 10, "feedback_lead_s");
  check_range(away_after_s, 0.3, 60, "away_after_s");
}

GroupSchedule::GroupSchedule(GroupSpec spec, ScheduleOptions options, CoordinatorState& state, Log log)
    : spec_(std::move(spec)), options_(options), state_(state), log_(std::move(log)) {
  options_.validate();
  for (const auto& s : spec_.stations) stations_[s];
}

bool GroupSchedule::settled(const std::string& station, int trial_index) const {
  const auto it = state_.settled().find(station);
  return it != state_.settled().end() && it->second.count(trial_index) > 0;
}

bool GroupSchedule::is_present(const StationState& s, double now_s) const {
  return s.joined && now_s - s.last_heard_s < options_.away_after_s && s.status.phase != Phase::paused;
}

std::string GroupSchedule::hello(const runner::GroupJoin& who, const std::string& instance, double now_s) {
  const auto it = stations_.find(who.participant);
  std::string refusal;
  if (it == stations_.end()) refusal = "participant " + who.participant + " is not one of this group's stations";
  else if (who.session != spec_.session)
    refusal = "session " + std::to_string(who.session) + ", but the group runs session " + std::to_string(spec_.session);
  else if (who.plan_sha256 != spec_.plan_sha256)
    refusal = "plan " + who.plan_sha256 + " is not the group's plan " + spec_.plan_sha256;
  else if (who.trials != spec_.trials)
    refusal = std::to_string(who.trials) + " trials, but the group's session has " + std::to_string(spec_.trials);
  if (!refusal.empty()) {
    log_("station_refused", {{"station", who.participant}, {"reason", refusal}});
    return refusal;
  }
  StationState& s = it->second;
  if (s.joined && s.instance == instance) {  // the same process again (its hellos queued while we were away)
    s.last_heard_s = now_s;
    return "";
  }
  s.instance = instance;
  s.joined = true;
  s.last_heard_s = now_s;
  s.status = {};
  starts_.erase(who.participant);  // a station back from a crash needs a start of its own
  for (const auto& t : who.settled) {
    if (state_.settle(who.participant, t.trial_index, t.outcome)) {
      log_("station_settled", {{"station", who.participant}, {"trial_index", t.trial_index}, {"outcome", t.outcome},
                               {"source", "station store"}});
    }
  }
  log_("station_joined", {{"station", who.participant}, {"group", who.group}, {"settled", who.settled.size()},
                          {"trial_index", current_}});
  return "";
}

void GroupSchedule::heard(const std::string& station, double now_s) {
  const auto it = stations_.find(station);
  if (it != stations_.end() && it->second.joined) it->second.last_heard_s = now_s;
}

void GroupSchedule::status(const std::string& station, const runner::GroupStatus& st, double now_s) {
  const auto it = stations_.find(station);
  if (it == stations_.end() || !it->second.joined) return;
  it->second.last_heard_s = now_s;
  it->second.status = st;
  if (st.phase == Phase::committed && state_.settle(station, st.trial_index, st.outcome)) {
    log_("station_committed", {{"station", station}, {"trial_index", st.trial_index}, {"outcome", st.outcome}});
  }
}

void GroupSchedule::update_presence(double now_s) {
  for (auto& [name, s] : stations_) {
    const bool present = is_present(s, now_s);
    if (present == s.present) continue;
    s.present = present;
    log_(present ? "station_present" : "station_away",
         {{"station", name}, {"trial_index", current_}, {"away_policy", away_policy_name(options_.away)},
          {"phase", phase_name(s.status.phase)}});
  }
}

void GroupSchedule::tick(double now_s) {
  update_presence(now_s);
  if (state_.finished()) return;
  int k = 0;
  for (int t = 1; t <= spec_.trials && k == 0; ++t) {
    bool all = state_.released().count(t) > 0;
    for (const auto& name : spec_.stations) all = all && settled(name, t);
    if (!all) k = t;
  }
  if (k == 0) {
    state_.finish();
    log_("group_finished", {{"trials", spec_.trials}});
    return;
  }
  if (k != current_) {
    current_ = k;
    group_started_ = false;
    starts_.clear();
    waiting_logged_.clear();
    log_("group_trial", {{"trial_index", k}});
  }
  try_start(now_s);
  try_release(now_s);
  // A station whose feedback is due but whose time was lost (a restarted coordinator).
  for (const auto& [name, s] : stations_) {
    if (s.status.phase == Phase::committed && state_.released().count(s.status.trial_index) &&
        !feedback_at_.count(s.status.trial_index)) {
      feedback_at_[s.status.trial_index] = now_s + options_.feedback_lead_s;
    }
  }
}

void GroupSchedule::try_start(double now_s) {
  std::vector<std::string> ready, blocking;
  bool all_joined = true;
  for (const auto& [name, s] : stations_) {
    all_joined = all_joined && s.joined;
    if (settled(name, current_) || starts_.count(name)) continue;
    const bool is_ready = s.present && s.status.phase == Phase::ready && s.status.trial_index == current_;
    const bool answering = s.status.phase == Phase::answering && s.status.trial_index == current_;
    if (is_ready) ready.push_back(name);
    else if (!answering && (s.present || options_.away == AwayPolicy::wait)) blocking.push_back(name);
  }
  if (ready.empty()) return;
  const double at = now_s + options_.start_lead_s;
  if (group_started_) {  // late: restarted or back, and the others have started already
    for (const auto& name : ready) {
      starts_[name] = at;
      log_("late_start", {{"station", name}, {"trial_index", current_}, {"start_at_s", at}});
    }
    return;
  }
  if (!all_joined || !blocking.empty()) return;
  group_started_ = true;
  std::vector<std::string> away;
  for (const auto& [name, s] : stations_) {
    if (!settled(name, current_) && !s.present) away.push_back(name);
  }
  for (const auto& name : ready) starts_[name] = at;
  log_("group_start", {{"trial_index", current_}, {"start_at_s", at}, {"stations", ready}, {"away", away},
                       {"away_policy", away_policy_name(options_.away)}});
}

void GroupSchedule::try_release(double now_s) {
  if (state_.released().count(current_)) return;
  std::vector<std::string> unsettled;
  bool present_unsettled = false;
  for (const auto& [name, s] : stations_) {
    if (settled(name, current_)) continue;
    unsettled.push_back(name);
    present_unsettled = present_unsettled || s.present;
  }
  if (unsettled.empty()) return release(now_s);
  if (!group_started_) return;
  if (options_.away == AwayPolicy::wait) {
    for (const auto& name : unsettled) {
      if (stations_.at(name).present || !waiting_logged_.insert(name).second) continue;
      log_("away_policy", {{"away_policy", "wait"}, {"station", name}, {"trial_index", current_}, {"action", "waiting"}});
    }
    return;
  }
  if (present_unsettled) return;
  for (const auto& name : unsettled) {
    state_.settle(name, current_, "absent");
    log_("away_policy", {{"away_policy", "go-on"}, {"station", name}, {"trial_index", current_}, {"action", "absent"}});
  }
  release(now_s);
}

void GroupSchedule::release(double now_s) {
  const double at = now_s + options_.feedback_lead_s;
  feedback_at_[current_] = at;
  state_.release(current_);
  json outcomes = json::object();
  for (const auto& name : spec_.stations) outcomes[name] = state_.settled().at(name).at(current_);
  log_("feedback_release", {{"trial_index", current_}, {"feedback_at_s", at}, {"outcomes", outcomes}});
}

Directive GroupSchedule::directive_for(const std::string& station) const {
  Directive d;
  const StationState& s = stations_.at(station);
  if (const auto it = state_.settled().find(station); it != state_.settled().end()) {
    for (const auto& [t, outcome] : it->second) {
      if (outcome == "absent") d.absent.push_back(t);
    }
  }
  d.answer_timeout_s = options_.answer_timeout_s;
  const int t = s.status.trial_index;
  if (s.status.phase == Phase::committed && state_.released().count(t) && feedback_at_.count(t)) {
    d.kind = Kind::feedback;
    d.trial_index = t;
    d.at_s = feedback_at_.at(t);
  } else if (state_.finished()) {
    d.kind = Kind::finished;
  } else if (current_ == 0 || settled(station, current_)) {
    d.kind = Kind::wait;
    d.trial_index = current_;
  } else if (const auto st = starts_.find(station); st != starts_.end()) {
    d.kind = Kind::start;
    d.trial_index = current_;
    d.at_s = st->second;
  } else {
    d.kind = Kind::prepare;
    d.trial_index = current_;
  }
  return d;
}

bool GroupSchedule::done(double now_s) const {
  if (!state_.finished()) return false;
  for (const auto& [name, s] : stations_) {
    if (is_present(s, now_s) && s.status.phase != Phase::finished) return false;
  }
  return true;
}

}  // namespace vl::stations
