#include "visemelab/stations/coordinator.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>

#include <zmq.hpp>

#include "receive_all.hpp"

#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/experiment/plan.hpp"
#include "visemelab/stations/coordinator_state.hpp"

namespace vl::stations {
namespace {

using nlohmann::json;

GroupSpec group_spec(const CoordinatorOptions& o, const Plan& plan, json& groups) {
  GroupSpec spec;
  spec.plan_sha256 = plan.sha256();
  spec.session = o.session;
  spec.stations = o.stations;
  spec.away_policy = away_policy_name(o.schedule.away);
  spec.answer_timeout_s = o.schedule.answer_timeout_s;
  groups = json::object();
  for (const auto& p : o.stations) {
    const int n = static_cast<int>(plan.session_trials(p, o.session).size());  // throws for an unknown participant
    groups[p] = plan.group_of(p);
    if (spec.trials == 0) spec.trials = n;
    if (n != spec.trials) {
      throw InputError("stations", p + "'s session " + std::to_string(o.session) + " has " + std::to_string(n) +
                                       " trials, " + o.stations.front() + "'s " + std::to_string(spec.trials) +
                                       ": a group's stations must have sessions of one length");
    }
  }
  return spec;
}

std::string instance_id() {
  return "c" + std::to_string(::getpid()) + "-" + std::to_string(MonotonicClock::now().time_since_epoch().count());
}

}  // namespace

void CoordinatorOptions::validate() const {
  if (stations.empty() || stations.size() > 4)
    throw OptionError("stations", "give 1 to 4 participants, not " + std::to_string(stations.size()));
  std::set<std::string> seen;
  for (const auto& s : stations) {
    if (!seen.insert(s).second) throw OptionError("stations", "participant " + s + " is given twice");
  }
  if (session < 1) throw OptionError("session", "sessions are numbered from 1");
  if (state.empty()) throw OptionError("state", "the coordinator needs a state file");
  if (endpoint.rfind("tcp://", 0) != 0) throw OptionError("endpoint", "'" + endpoint + "' is not tcp://HOST:PORT");
  schedule.validate();
}

struct Coordinator::Impl {
  explicit Impl(const CoordinatorOptions& o)
      : options(o),
        plan(Plan::load(o.plan)),
        spec(group_spec(o, plan, groups)),
        state(CoordinatorState::open(o.state, spec)),
        schedule(spec, o.schedule, state, [this](std::string_view type, const json& payload) { log(type, payload); }),
        router(context, zmq::socket_type::router) {
    if (o.events == "-") out = &std::cout;
    else if (!o.events.empty()) {
      file.open(o.events, std::ios::app);
      if (!file) throw InputError(o.events, "cannot open the event log for appending");
      out = &file;
    }
    router.set(zmq::sockopt::router_handover, 1);
    router.set(zmq::sockopt::linger, 0);
    try {
      router.bind(o.endpoint);
    } catch (const zmq::error_t& e) {
      throw OptionError("endpoint", "cannot listen on " + o.endpoint + ": " + e.what());
    }
    log("coordinator_start", {{"coordinator", instance}, {"endpoint", router.get(zmq::sockopt::last_endpoint)},
                              {"stations", o.stations}, {"groups", groups}, {"session", o.session},
                              {"trials", spec.trials}, {"plan_sha256", spec.plan_sha256},
                              {"away_policy", spec.away_policy}, {"answer_timeout_s", spec.answer_timeout_s},
                              {"resumed", state.previous_opens() > 0}, {"state", o.state.string()}});
  }

  void log(std::string_view type, const json& payload) {
    json line = state.log_event(type, payload);
    if (out) {
      *out << line.dump(-1, ' ', false, json::error_handler_t::replace) << '\n';
      out->flush();
    }
  }

  void send(const std::string& to, const CoordinatorMessage& m) {
    const std::string body = encode(m);
    router.send(zmq::buffer(to), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
    router.send(zmq::buffer(body), zmq::send_flags::dontwait);
  }

  void send_directive(const std::string& to) {
    Directive d = schedule.directive_for(to);
    d.coordinator = instance;
    last_sent[to] = encode(d);
    send(to, d);
  }

  void handle(const std::string& from, const std::string& body) {
    StationMessage m;
    try {
      m = decode_station_message(body);
    } catch (const InputError& e) {
      log("message_refused", {{"from", from}, {"problem", e.what()}});
      return;
    }
    const double now = monotonic_now_s();
    if (const auto* p = std::get_if<Ping>(&m)) {
      schedule.heard(from, now);
      send(from, Pong{instance, p->ping_id, p->station_s, monotonic_now_s()});
    } else if (const auto* h = std::get_if<Hello>(&m)) {
      const std::string refusal =
          h->who.participant == from ? schedule.hello(h->who, h->station, now) : "routing id " + from + " is not " + h->who.participant;
      if (!refusal.empty()) return send(from, Refused{instance, refusal});
      send(from, Welcome{instance, options.schedule.answer_timeout_s, away_policy_name(options.schedule.away)});
    } else {
      const auto& s = std::get<Status>(m);
      if (s.participant != from || !schedule_knows(from) || !schedule.joined(from)) {
        Directive d;  // a restarted coordinator: the station sees another instance and says hello
        d.coordinator = instance;
        d.kind = runner::GroupDirective::Kind::connecting;
        return send(from, d);
      }
      schedule.status(from, s.status, now);
      schedule.tick(monotonic_now_s());
      send_directive(from);
    }
  }

  bool schedule_knows(const std::string& station) const {
    return std::find(spec.stations.begin(), spec.stations.end(), station) != spec.stations.end();
  }

  bool run(const std::atomic<bool>& stop) {
    while (!stop.load()) {
      detail::receive_all(router, std::chrono::milliseconds(5), [this](const std::vector<std::string>& frames) {
        if (frames.size() == 2) handle(frames[0], frames[1]);
      });
      const double now = monotonic_now_s();
      schedule.tick(now);
      for (const auto& name : spec.stations) {  // push a changed directive at once
        if (!schedule.joined(name)) continue;
        Directive d = schedule.directive_for(name);
        d.coordinator = instance;
        if (encode(d) != last_sent[name]) send_directive(name);
      }
      if (schedule.done(now)) {
        if (!done_at) done_at = now;
        if (now - *done_at > 0.5) return true;  // the last directives have gone out
      }
    }
    return false;
  }

  CoordinatorOptions options;
  Plan plan;
  json groups;
  GroupSpec spec;
  CoordinatorState state;
  std::ostream* out = nullptr;
  std::ofstream file;
  std::string instance = instance_id();
  GroupSchedule schedule;
  zmq::context_t context;
  zmq::socket_t router;
  std::map<std::string, std::string> last_sent;
  std::optional<double> done_at;
};

Coordinator::Coordinator(const CoordinatorOptions& options) {
  options.validate();
  impl_ = std::make_unique<Impl>(options);
}
Coordinator::~Coordinator() = default;
std::string Coordinator::endpoint() const { return impl_->router.get(zmq::sockopt::last_endpoint); }
bool Coordinator::run(const std::atomic<bool>& stop) { return impl_->run(stop); }

}  // namespace vl::stations
