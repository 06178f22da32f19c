#include "visemelab/stations/messages.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "visemelab/common/error.hpp"

namespace vl::stations {
namespace {

using nlohmann::json;
using Phase = runner::GroupStatus::Phase;
using Kind = runner::GroupDirective::Kind;

constexpr std::array<std::pair<Phase, const char*>, 6> kPhases = {{{Phase::idle, "idle"},
                                                                   {Phase::ready, "ready"},
                                                                   {Phase::answering, "answering"},
                                                                   {Phase::committed, "committed"},
                                                                   {Phase::paused, "paused"},
                                                                   {Phase::finished, "finished"}}};
constexpr std::array<std::pair<Kind, const char*>, 7> kKinds = {{{Kind::connecting, "connecting"},
                                                                 {Kind::wait, "wait"},
                                                                 {Kind::prepare, "prepare"},
                                                                 {Kind::start, "start"},
                                                                 {Kind::feedback, "feedback"},
                                                                 {Kind::finished, "finished"},
                                                                 {Kind::refused, "refused"}}};

template <class T, std::size_t N>
T parse_name(const std::array<std::pair<T, const char*>, N>& names, const std::string& s, const char* field) {
  for (const auto& [value, name] : names) {
    if (s == name) return value;
  }
  throw InputError("message", std::string("field '") + field + "': unknown value '" + s + "'");
}

json envelope(const char* type) { return {{"format", kProtocolFormat}, {"type", type}}; }

[[noreturn]] void wrong_type(const char* name, const json& v) {
  throw InputError("message", std::string("field '") + name + "' has the wrong type: " + v.dump().substr(0, 80));
}

/// The field, of the type asked for; InputError naming it otherwise. Integers must be JSON
/// integers in int's range (a float is not truncated), numbers finite.
template <class T>
T field(const json& j, const char* name) {
  const auto it = j.find(name);
  if (it == j.end()) throw InputError("message", std::string("field '") + name + "' is missing");
  if constexpr (std::is_same_v<T, int>) {
    if (!it->is_number_integer()) wrong_type(name, *it);
    const auto v = it->is_number_unsigned() ? static_cast<long double>(it->get<std::uint64_t>())
                                            : static_cast<long double>(it->get<std::int64_t>());
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) wrong_type(name, *it);
    return static_cast<int>(v);
  } else if constexpr (std::is_same_v<T, double>) {
    if (!it->is_number()) wrong_type(name, *it);
    const double v = it->get<double>();
    if (!std::isfinite(v)) wrong_type(name, *it);
    return v;
  } else if constexpr (std::is_same_v<T, std::vector<int>>) {
    if (!it->is_array()) wrong_type(name, *it);
    std::vector<int> out;
    for (std::size_t i = 0; i < it->size(); ++i) out.push_back(field<int>(json{{name, (*it)[i]}}, name));
    return out;
  } else {
    try {
      return it->get<T>();
    } catch (const json::exception&) {
      wrong_type(name, *it);
    }
  }
}

json parse(std::string_view text, std::string& type) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception&) {
    throw InputError("message", "not a JSON object: " + std::string(text.substr(0, 80)));
  }
  if (!j.is_object()) throw InputError("message", "not a JSON object: " + std::string(text.substr(0, 80)));
  const auto format = field<std::string>(j, "format");
  if (format != kProtocolFormat)
    throw InputError("message", "format '" + format + "' is not " + std::string(kProtocolFormat));
  type = field<std::string>(j, "type");
  return j;
}

json settled_json(const std::vector<runner::SettledTrial>& settled) {
  json a = json::array();
  for (const auto& s : settled) a.push_back({{"trial_index", s.trial_index}, {"outcome", s.outcome}});
  return a;
}

}  // namespace

std::string phase_name(Phase p) {
  for (const auto& [value, name] : kPhases) {
    if (value == p) return name;
  }
  return "?";
}

std::string kind_name(Kind k) {
  for (const auto& [value, name] : kKinds) {
    if (value == k) return name;
  }
  return "?";
}

std::string encode(const StationMessage& m) {
  json j;
  if (const auto* h = std::get_if<Hello>(&m)) {
    j = envelope("hello");
    j.update({{"participant", h->who.participant}, {"group", h->who.group}, {"session", h->who.session},
              {"plan_sha256", h->who.plan_sha256}, {"trials", h->who.trials}, {"settled", settled_json(h->who.settled)},
              {"station", h->station}});
  } else if (const auto* p = std::get_if<Ping>(&m)) {
    j = envelope("ping");
    j.update({{"ping_id", p->ping_id}, {"station_s", p->station_s}});
  } else {
    const auto& s = std::get<Status>(m);
    j = envelope("status");
    j.update({{"participant", s.participant}, {"phase", phase_name(s.status.phase)},
              {"trial_index", s.status.trial_index}, {"outcome", s.status.outcome}});
  }
  return j.dump();
}

std::string encode(const CoordinatorMessage& m) {
  json j;
  if (const auto* w = std::get_if<Welcome>(&m)) {
    j = envelope("welcome");
    j.update({{"coordinator", w->coordinator}, {"answer_timeout_s", w->answer_timeout_s}, {"away_policy", w->away_policy}});
  } else if (const auto* r = std::get_if<Refused>(&m)) {
    j = envelope("refused");
    j.update({{"coordinator", r->coordinator}, {"message", r->message}});
  } else if (const auto* p = std::get_if<Pong>(&m)) {
    j = envelope("pong");
    j.update({{"coordinator", p->coordinator}, {"ping_id", p->ping_id}, {"station_s", p->station_s},
              {"coordinator_s", p->coordinator_s}});
  } else {
    const auto& d = std::get<Directive>(m);
    j = envelope("directive");
    j.update({{"coordinator", d.coordinator}, {"kind", kind_name(d.kind)}, {"trial_index", d.trial_index},
              {"at_s", d.at_s}, {"answer_timeout_s", d.answer_timeout_s}, {"absent", d.absent}});
  }
  return j.dump();
}

StationMessage decode_station_message(std::string_view text) {
  std::string type;
  const json j = parse(text, type);
  if (type == "hello") {
    Hello h;
    h.who.participant = field<std::string>(j, "participant");
    h.who.group = field<std::string>(j, "group");
    h.who.session = field<int>(j, "session");
    h.who.plan_sha256 = field<std::string>(j, "plan_sha256");
    h.who.trials = field<int>(j, "trials");
    h.station = field<std::string>(j, "station");
    const json settled = field<json>(j, "settled");
    if (!settled.is_array()) wrong_type("settled", settled);
    for (const json& s : settled) {
      h.who.settled.push_back({field<int>(s, "trial_index"), field<std::string>(s, "outcome")});
    }
    return h;
  }
  if (type == "ping") return Ping{field<int>(j, "ping_id"), field<double>(j, "station_s")};
  if (type == "status") {
    Status s;
    s.participant = field<std::string>(j, "participant");
    s.status.phase = parse_name(kPhases, field<std::string>(j, "phase"), "phase");
    s.status.trial_index = field<int>(j, "trial_index");
    s.status.outcome = field<std::string>(j, "outcome");
    return s;
  }
  throw InputError("message", "unknown station message type '" + type + "'");
}

CoordinatorMessage decode_coordinator_message(std::string_view text) {
  std::string type;
  const json j = parse(text, type);
  if (type == "welcome") {
    return Welcome{field<std::string>(j, "coordinator"), field<double>(j, "answer_timeout_s"),
                   field<std::string>(j, "away_policy")};
  }
  if (type == "refused") return Refused{field<std::string>(j, "coordinator"), field<std::string>(j, "message")};
  if (type == "pong") {
    return Pong{field<std::string>(j, "coordinator"), field<int>(j, "ping_id"), field<double>(j, "station_s"),
                field<double>(j, "coordinator_s")};
  }
  if (type == "directive") {
    Directive d;
    d.coordinator = field<std::string>(j, "coordinator");
    d.kind = parse_name(kKinds, field<std::string>(j, "kind"), "kind");
    d.trial_index = field<int>(j, "trial_index");
    d.at_s = field<double>(j, "at_s");
    d.answer_timeout_s = field<double>(j, "answer_timeout_s");
    d.absent = field<std::vector<int>>(j, "absent");
    return d;
  }
  throw InputError("message", "unknown coordinator message type '" + type + "'");
}

}  // namespace vl::stations
