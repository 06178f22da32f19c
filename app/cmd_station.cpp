// visemelab-requires: vl_runner vl_stations
// `visemelab station`: one booth of a group coordinated by `visemelab run --stations`
// (docs/formats.md §12): the ordinary session runner, its trials started, and its feedback
// released, by the coordinator. Glue over vl_runner and vl_stations.
#include <memory>
#include <string>

#include "command_registry.hpp"
#include "session_flags.hpp"
#include "visemelab/stations/station_link.hpp"

namespace {

struct Options {
  vl::cli::SessionFlags session;
  std::string coordinator;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("--coordinator", o->coordinator, "HOST:PORT of `visemelab run --stations ...`")->required();
  vl::cli::add_session_flags(cmd, o->session, /*required=*/true);
  cmd.footer(
      "The session runs as with `visemelab run --participant ...` (the same flags, store and events), but\n"
      "the coordinator picks each trial, starts it at the same moment on every station (clocks\n"
      "synchronised, offset logged as clock_sync), and starts the feedback only when every station has\n"
      "answered or timed out. Rerun the same command after a crash: it resumes with the group.\n"
      "Exit codes as for `visemelab run`.\n"
      "Example:\n"
      "  visemelab station --coordinator 10.0.0.1:47110 --participant P02 --plan PLAN --session 2 \\\n"
      "                    --stimuli sets/natural,sets/synthetic --store P02.sqlite --fullscreen --events -");
  return [o] {
    const std::string endpoint = vl::cli::tcp_endpoint(o->coordinator, "--coordinator");
    vl::cli::finish_session_flags(o->session, "visemelab station");
    vl::stations::StationLink link({.endpoint = endpoint, .participant = o->session.session.participant});
    o->session.session.group = &link;
    return vl::cli::run_session_cli(o->session.session, "station");
  };
}

const vl::cli::Registration reg{"station", "One booth of a synchronised group: a session run by `run --stations`", setup};

}  // namespace
