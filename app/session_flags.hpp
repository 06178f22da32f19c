// The flags of one participant's session in a window, shared by `visemelab run` (alone) and
// `visemelab station` (one booth of a group): the same session runner, the same flags, the
// same refusals told in the flags that change them.
//   auto f = std::make_shared<vl::cli::SessionFlags>();
//   vl::cli::add_session_flags(cmd, *f, /*required=*/true);
//   ... in the action:  vl::cli::finish_session_flags(*f, "visemelab run");  return vl::cli::run_session_cli(f->session, "run");
#pragma once
#include <filesystem>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "option_flags.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/experiment/trial_store.hpp"
#include "visemelab/runner/session.hpp"

namespace vl::cli {

/// The SessionOptions field (or WindowOptions field, from opening the window) each flag sets.
inline const FieldFlags kSessionFlags = {{"participant", "--participant"},
                                         {"session", "--session"},
                                         {"ready_cue_s", "--ready-cue-s"},
                                         {"inter_trial_s", "--inter-trial-s"},
                                         {"closing_timeout_s", "--closing-timeout-s"},
                                         {"window.width_px", "--window"},
                                         {"window.height_px", "--window"},
                                         {"window.monitor", "--monitor"},
                                         {"monitor", "--monitor"}};

struct SessionFlags {
  runner::SessionOptions session;
  std::string stimuli;
  std::string window;
  bool fullscreen = false;
};

inline std::vector<std::filesystem::path> split_dirs(const std::string& list) {
  std::vector<std::filesystem::path> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string part = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!part.empty()) out.emplace_back(part);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.empty()) throw InputError("--stimuli", "give at least one stimulus-set folder");
  return out;
}

/// `required`: --participant, --stimuli and --store must be given (`run` alone needs them only
/// without --stations, and checks that itself).
inline void add_session_flags(CLI::App& cmd, SessionFlags& o, bool required) {
  auto& s = o.session;
  cmd.add_option("--plan", s.plan, "Plan folder (from `visemelab plan`)")->required();
  cmd.add_option("--session", s.session, "Session number (1-based)")->required();
  auto* participant = cmd.add_option("--participant", s.participant, "Participant id, e.g. P03");
  auto* stimuli =
      cmd.add_option("--stimuli", o.stimuli, "Stimulus-set folder(s), comma-separated, searched in order");
  auto* store = cmd.add_option("--store", s.store, "Trial store (SQLite), created if absent");
  if (required) {
    participant->required();
    stimuli->required();
    store->required();
  }
  cmd.add_option("--lexicon", s.lexicon,
                 "Lexicon TSV that judges typed responses (default: bundled wordlists/lexicon.tsv); its path and "
                 "SHA-256 are recorded with the session and exported as lexicon_sha256");
  auto* fs = cmd.add_flag("--fullscreen", o.fullscreen, "Full screen on the chosen monitor");
  cmd.add_option("--window", o.window, "Windowed size WIDTHxHEIGHT (default 1280x720)")->excludes(fs);
  cmd.add_option("--monitor", s.window.monitor, "Monitor index (0 = primary)");
  cmd.add_option("--events", s.events, "Print every event as a JSON line: - for stdout, or a file (appended)");
  cmd.add_option("--audio-device", s.audio_device, "PortAudio output device name (or part of it)");
  cmd.add_flag("--no-audio", s.no_audio, "Allow running with no audio device (feedback without sound)");
  cmd.add_flag("--force", s.force, "Run a session that is already complete again, as a new attempt");
  cmd.add_option("--ready-cue-s", s.ready_cue_s, "Fixation cross before each clip, seconds")->capture_default_str();
  cmd.add_option("--inter-trial-s", s.inter_trial_s, "Blank screen after feedback, seconds")->capture_default_str();
  cmd.add_option("--closing-timeout-s", s.closing_timeout_s, "Closing screen closes itself after, seconds")
      ->capture_default_str();
}

/// Parses what the flags left as text and validates; the window is titled
/// "<title> <participant> session <n>".
inline void finish_session_flags(SessionFlags& o, const std::string& title) {
  auto& s = o.session;
  s.stimuli = split_dirs(o.stimuli);
  s.window.fullscreen = o.fullscreen;
  if (!o.window.empty()) {
    std::smatch m;
    if (!std::regex_match(o.window, m, std::regex(R"((\d{2,5})x(\d{2,5}))"))) {
      throw InputError("--window", "'" + o.window + "' is not WIDTHxHEIGHT, e.g. 1280x720");
    }
    s.window.width_px = std::stoi(m[1]);
    s.window.height_px = std::stoi(m[2]);
  }
  if (s.session < 1) throw InputError("--session", "sessions are numbered from 1");
  s.window.title = title + " " + s.participant + " session " + std::to_string(s.session);
  validated(s, kSessionFlags);
}

/// The session, with the library's refusals told in the flags that change them.
inline int run_session_cli(const runner::SessionOptions& s, const std::string& command) {
  try {
    return static_cast<int>(with_flags(kSessionFlags, [&] { return runner::run_session(s); }));
  } catch (const SessionCompleteError& e) {
    throw InputError(e.where(), e.problem() + "; pass --force to run it again as a new attempt (the old one is kept)");
  } catch (const runner::PreflightError& e) {
    std::cerr << "visemelab " << command << ": refusing to start; " << e.problems().size() << " problem(s):\n";
    for (const auto& p : e.problems()) std::cerr << "  " << p << "\n";
    if (e.audio_unavailable())
      std::cerr << "  (audio: connect a device, choose one with --audio-device, or pass --no-audio to run without "
                   "feedback audio)\n";
    return static_cast<int>(runner::ExitCode::refused);
  }
}

/// "HOST:PORT" -> "tcp://HOST:PORT" (HOST may be "*" to listen on every interface).
inline std::string tcp_endpoint(const std::string& text, const std::string& flag) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(R"(([A-Za-z0-9.*_-]+):(\d{1,5}|\*))")) ||
      (m[2] != "*" && std::stoi(m[2]) > 65535)) {
    throw InputError(flag, "'" + text + "' is not HOST:PORT, e.g. 10.0.0.1:47110");
  }
  return "tcp://" + text;
}

}  // namespace vl::cli
