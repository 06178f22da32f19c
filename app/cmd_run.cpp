// visemelab-requires: vl_runner vl_stations
// `visemelab run`: one participant's session in a window (seed section 2; docs/formats.md §7), or,
// with --stations, the coordinator of up to four station runners (`visemelab station`;
// docs/formats.md §12). Glue over vl_runner and vl_stations.
#include <atomic>
#include <memory>
#include <string>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "session_flags.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/stations/coordinator.hpp"

namespace {

/// The CoordinatorOptions field each flag sets.
const vl::cli::FieldFlags kCoordinatorFlags = {{"stations", "--stations"},
                                               {"participant", "--stations"},
                                               {"session", "--session"},
                                               {"state", "--coordinator-state"},
                                               {"endpoint", "--listen"},
                                               {"answer_timeout_s", "--answer-timeout-s"},
                                               {"start_lead_s", "--start-lead-s"},
                                               {"away_after_s", "--away-after-s"}};

struct Options {
  vl::cli::SessionFlags alone;
  std::string stations, listen = "*:47110", away = "wait";
  vl::stations::CoordinatorOptions group;
};

std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    out.push_back(list.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (const auto& n : out) {
    if (n.empty()) throw vl::InputError("--stations", "'" + list + "' has an empty participant id");
  }
  return out;
}

int coordinate(Options& o) {
  auto& g = o.group;
  g.plan = o.alone.session.plan;
  g.session = o.alone.session.session;
  g.events = o.alone.session.events;
  g.stations = split_names(o.stations);
  g.endpoint = vl::cli::tcp_endpoint(o.listen, "--listen");
  g.schedule.away = vl::stations::parse_away_policy(o.away, "--away");
  vl::cli::validated(g, kCoordinatorFlags);
  return vl::cli::with_flags(kCoordinatorFlags, [&] {
    vl::stations::Coordinator coordinator(g);
    const std::atomic<bool> never{false};
    return coordinator.run(never) ? 0 : 1;
  });
}

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  vl::cli::add_session_flags(cmd, o->alone, /*required=*/false);
  auto* stations = cmd.add_option("--stations", o->stations,
                                  "Coordinate the station runners of these participants (1 to 4, comma-separated; "
                                  "each runs `visemelab station`) instead of running a session here");
  cmd.add_option("--listen", o->listen, "With --stations: HOST:PORT to listen on (* = every interface)")
      ->capture_default_str()->needs(stations);
  cmd.add_option("--coordinator-state", o->group.state,
                 "With --stations: the group session's state (SQLite), created if absent; rerun with it to resume")
      ->needs(stations);
  cmd.add_option("--answer-timeout-s", o->group.schedule.answer_timeout_s,
                 "With --stations: no accepted answer this long after the prompt = no response")
      ->capture_default_str()->needs(stations);
  cmd.add_option("--away", o->away,
                 "With --stations: while a station is away, wait for it, or go-on without it (its trials: absent)")
      ->capture_default_str()->needs(stations);
  cmd.add_option("--start-lead-s", o->group.schedule.start_lead_s,
                 "With --stations: from the start directive to the clip's first frame (the ready cue shows)")
      ->capture_default_str()->needs(stations);
  cmd.add_option("--away-after-s", o->group.schedule.away_after_s,
                 "With --stations: a station silent this long is away")
      ->capture_default_str()->needs(stations);
  cmd.footer(
      "Exit codes: 0 session complete (also a rerun that only ended a session whose answers were all\n"
      "in: the last run stopped after its last answer), 2 refused (bad input, preflight problems,\n"
      "complete session), 3 ended early with Escape + Y (rerun the same command to resume), 1 other failure.\n"
      "--ready-cue-s, --inter-trial-s, --closing-timeout-s: 0-60 s; --window: 320x240 to 16384x16384. The\n"
      "settings that shape what the participant sees are recorded with every answer (visemelab export).\n"
      "With --stations the command shows nothing: it coordinates one `visemelab station` per booth\n"
      "(docs/formats.md §12) and exits 0 when every trial is settled at every station; rerun it with the\n"
      "same --coordinator-state after a crash to resume the group.\n"
      "Examples:\n"
      "  visemelab run --plan PLAN --participant P03 --session 2 --stimuli sets/natural,sets/synthetic \\\n"
      "                --store P03.sqlite --fullscreen --events -\n"
      "  visemelab run --plan PLAN --session 2 --stations P01,P02,P03,P04 --listen '*:47110' \\\n"
      "                --coordinator-state group-s2.sqlite --answer-timeout-s 20 --away wait --events -");
  return [o] {
    if (!o->stations.empty()) {
      for (const auto& [given, flag] : {std::pair{!o->alone.session.participant.empty(), "--participant"},
                                        std::pair{!o->alone.stimuli.empty(), "--stimuli"},
                                        std::pair{!o->alone.session.store.empty(), "--store"}}) {
        if (given) throw vl::InputError(flag, "not with --stations: each station names its own (visemelab station)");
      }
      return coordinate(*o);
    }
    for (const auto& [given, flag] : {std::pair{!o->alone.session.participant.empty(), "--participant"},
                                      std::pair{!o->alone.stimuli.empty(), "--stimuli"},
                                      std::pair{!o->alone.session.store.empty(), "--store"}}) {
      if (!given) throw vl::InputError(flag, "is required (or --stations, to coordinate stations)");
    }
    vl::cli::finish_session_flags(o->alone, "visemelab run");
    return vl::cli::run_session_cli(o->alone.session, "run");
  };
}

const vl::cli::Registration reg{"run", "Run one participant's session in a window, or coordinate up to four stations", setup};

}  // namespace
