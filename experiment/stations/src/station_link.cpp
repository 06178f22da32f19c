#include "visemelab/stations/station_link.hpp"

#include <unistd.h>

#include <atomic>
#include <iterator>
#include <map>
#include <mutex>
#include <thread>

#include <zmq.hpp>

#include "receive_all.hpp"

#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/stations/clock_sync.hpp"
#include "visemelab/stations/messages.hpp"

namespace vl::stations {
namespace {
using Kind = runner::GroupDirective::Kind;
using Phase = runner::GroupStatus::Phase;
constexpr double kHelloEvery_s = 0.25;
constexpr double kPingTimeout_s = 0.25;
}  // namespace

struct StationLink::Impl {
  explicit Impl(const StationLinkOptions& o) : opt(o), dealer(context, zmq::socket_type::dealer) {
    dealer.set(zmq::sockopt::routing_id, o.participant);
    dealer.set(zmq::sockopt::linger, 300);
    dealer.set(zmq::sockopt::reconnect_ivl, 50);
    // Queue nothing while the coordinator is away: a restarted one must not receive seconds of
    // stale hellos and statuses (each hello it logs costs a commit).
    dealer.set(zmq::sockopt::immediate, 1);
    dealer.connect(o.endpoint);
    worker = std::thread([this] { loop(); });
  }

  ~Impl() {
    // The last status (paused, finished) should reach the coordinator: wait briefly for it.
    const TimePoint until = after_seconds(monotonic_now(), 0.5);
    while (monotonic_now() < until) {
      {
        std::lock_guard lock(mutex);
        if (!status_changed || !synced_shared) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    stop = true;
    worker.join();
  }

  void send(const StationMessage& m) { dealer.send(zmq::buffer(encode(m)), zmq::send_flags::dontwait); }

  void restart_handshake() {
    welcomed = false;
    synced = false;
    std::lock_guard lock(mutex);
    synced_shared = false;
    directive = {};
  }

  void receive(const CoordinatorMessage& m, double now) {
    if (const auto* w = std::get_if<Welcome>(&m)) {
      if (welcomed && w->coordinator == coordinator) return;
      coordinator = w->coordinator;
      welcomed = true;
      synced = false;
      estimator.clear();
      outstanding_ping = -1;
      last_heard_s = now;
      return;
    }
    const std::string& from = std::visit([](const auto& x) -> const std::string& { return x.coordinator; }, m);
    if (!welcomed || from != coordinator) {  // another coordinator instance: start over
      if (welcomed) restart_handshake();
      return;
    }
    last_heard_s = now;
    if (const auto* r = std::get_if<Refused>(&m)) {
      std::lock_guard lock(mutex);
      directive = {};
      directive.kind = Kind::refused;
      directive.message = r->message;
    } else if (const auto* p = std::get_if<Pong>(&m)) {
      if (p->ping_id != outstanding_ping) return;
      estimator.add({p->station_s, p->coordinator_s, now});
      outstanding_ping = -1;
    } else if (const auto* d = std::get_if<Directive>(&m)) {
      if (!synced || d->kind == Kind::connecting) {
        if (d->kind == Kind::connecting) restart_handshake();
        return;
      }
      std::lock_guard lock(mutex);
      directive.kind = d->kind;
      directive.trial_index = d->trial_index;
      directive.at = after_seconds(TimePoint{}, d->at_s - offset_s);
      directive.answer_timeout_s = d->answer_timeout_s;
      directive.absent = d->absent;
      directive.message.clear();
    }
  }

  void finish_sync() {
    const auto best = estimator.best();
    if (!best) {  // no pong came back: ask again
      estimator.clear();
      return;
    }
    synced = true;
    std::lock_guard lock(mutex);
    offset_s = best->offset_s();
    last_sync = {++generation, best->offset_s(), best->rtt_s(), estimator.samples(), coordinator};
    pending_sync = last_sync;
    synced_shared = true;
    status_changed = true;
  }

  void step(double now) {
    std::optional<runner::GroupJoin> who_now;
    {
      std::lock_guard lock(mutex);
      who_now = who;
      if (who_now) {
        who_now->settled.clear();
        for (const auto& [k, outcome] : settled) who_now->settled.push_back({k, outcome});
      }
    }
    if (!who_now) return;
    if (welcomed && now - last_heard_s > opt.coordinator_silent_s) restart_handshake();
    if (!welcomed) {
      if (now - last_hello_s >= kHelloEvery_s) {
        send(Hello{*who_now, instance});
        last_hello_s = now;
      }
      return;
    }
    if (!synced) {
      if (outstanding_ping >= 0 && now - ping_sent_s < kPingTimeout_s) return;
      if (estimator.samples() >= opt.pings || pings_sent >= 3 * opt.pings) {
        finish_sync();
        pings_sent = 0;
        if (!synced) return;
      } else {
        outstanding_ping = ++ping_id;
        ping_sent_s = monotonic_now_s();
        ++pings_sent;
        send(Ping{outstanding_ping, ping_sent_s});
        return;
      }
    }
    runner::GroupStatus s;
    {
      std::lock_guard lock(mutex);
      if (!status_changed && now - last_status_s < opt.heartbeat_s) return;
      s = status;
      status_changed = false;
    }
    send(Status{opt.participant, s});
    last_status_s = now;
  }

  void loop() {
    while (!stop.load()) {
      detail::receive_all(dealer, std::chrono::milliseconds(2), [this](const std::vector<std::string>& frames) {
        if (frames.size() != 1) return;
        try {
          receive(decode_coordinator_message(frames[0]), monotonic_now_s());
        } catch (const InputError&) {
          // not a coordinator of this protocol: ignored (the coordinator logs what it refuses)
        }
      });
      step(monotonic_now_s());
    }
  }

  StationLinkOptions opt;
  zmq::context_t context;
  zmq::socket_t dealer;
  std::atomic<bool> stop{false};
  std::thread worker;

  // Shared with the session thread (under `mutex`).
  std::mutex mutex;
  std::optional<runner::GroupJoin> who;
  std::map<int, std::string> settled;
  runner::GroupStatus status;
  bool status_changed = false;
  runner::GroupDirective directive;
  double offset_s = 0;
  int generation = 0;
  runner::GroupClockSync last_sync;
  std::optional<runner::GroupClockSync> pending_sync;
  bool synced_shared = false;

  // The worker's own.
  const std::string instance =
      "s" + std::to_string(::getpid()) + "-" + std::to_string(MonotonicClock::now().time_since_epoch().count());
  std::string coordinator;
  bool welcomed = false, synced = false;
  ClockSyncEstimator estimator;
  int ping_id = 0, outstanding_ping = -1, pings_sent = 0;
  double ping_sent_s = 0, last_heard_s = 0, last_hello_s = -1e300, last_status_s = -1e300;
};

StationLink::StationLink(const StationLinkOptions& options) : impl_(std::make_unique<Impl>(options)) {}
StationLink::~StationLink() = default;

void StationLink::join(const runner::GroupJoin& who) {
  std::lock_guard lock(impl_->mutex);
  impl_->who = who;
  for (const auto& s : who.settled) impl_->settled[s.trial_index] = s.outcome;
}

void StationLink::report(const runner::GroupStatus& status) {
  std::lock_guard lock(impl_->mutex);
  if (status.phase == Phase::committed) impl_->settled[status.trial_index] = status.outcome;
  if (status == impl_->status) return;
  impl_->status = status;
  impl_->status_changed = true;
}

runner::GroupDirective StationLink::directive() {
  std::lock_guard lock(impl_->mutex);
  for (int k : impl_->directive.absent) impl_->settled.emplace(k, "absent");
  return impl_->directive;
}

std::optional<runner::GroupClockSync> StationLink::take_clock_sync() {
  std::lock_guard lock(impl_->mutex);
  return std::exchange(impl_->pending_sync, std::nullopt);
}

double StationLink::group_clock_s(TimePoint t) const {
  std::lock_guard lock(impl_->mutex);
  return monotonic_s(t) + impl_->offset_s;
}

}  // namespace vl::stations
