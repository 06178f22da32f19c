// One participant's session, start to end: the flow of a seed section 2 session (docs/formats.md §7) over the trial store.
//
//   preflight (plan, stimuli hashes, audio device) -> window + display pacing probe
//   -> instructions (any key) -> per unanswered trial: ready cue, silent clip, response prompt
//   (letters echoed, Backspace, Enter; non-words refused and kept) -> response committed to the
//   store -> feedback (clip with audio, written word on the left) -> ... -> closing screen.
// Escape asks y/n and ends cleanly (status "paused"; rerunning resumes). Rerunning after a
// crash resumes at the first trial without an accepted response (TrialStore guarantees
// exactly-once responses); a rerun after a crash that came after the last answer was committed
// (during the last feedback, say) asks nothing, marks the session complete and shows the
// closing screen. Every event is stored and printed as a JSON line (event_log.hpp).
// In a group of stations (SessionOptions::group, group_gate.hpp) the same steps run in the
// order and at the times the group's coordinator directs: one start per trial for all, the
// answer committed (or, after the timeout, a no_response event) before the station says so,
// feedback when every station has answered (docs/architecture.md, "Synchronised stations").
//
//   vl::runner::SessionOptions o; o.plan = "PLAN"; o.participant = "P03"; o.session = 2; ...
//   int exit_code = vl::runner::run_session(o);   // see ExitCode
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/common/error.hpp"
#include "visemelab/runner/group_gate.hpp"
#include "visemelab/runner/window.hpp"

namespace vl::runner {

struct SessionOptions {
  std::filesystem::path plan;
  std::string participant;
  int session = 0;
  std::vector<std::filesystem::path> stimuli;   ///< stimulus-set folders, searched in order
  std::filesystem::path store;
  std::filesystem::path lexicon;   ///< judges typed responses; "" = bundled wordlists/lexicon.tsv
  WindowOptions window;
  std::string events;              ///< "" none, "-" stdout, else a file (appended)
  bool force = false;              ///< run a complete session again (a new attempt)
  bool no_audio = false;           ///< allow running without an audio device (silent feedback)
  std::string audio_device;        ///< PortAudio device name (or part of it); "" = default
  double ready_cue_s = 1.0;        ///< fixation cross before each clip
  double inter_trial_s = 0.6;      ///< blank screen after feedback
  double closing_timeout_s = 60;   ///< the closing screen closes itself after this long
  /// Run as one station of a group (group_gate.hpp): the group picks each trial, its start and
  /// its feedback. Null: alone, trials in order. Must outlive run_session().
  GroupGate* group = nullptr;

  /// Throws vl::OptionError naming the field when a setting that shapes what the participant
  /// sees is out of range: ready_cue_s, inter_trial_s, closing_timeout_s 0..60 s;
  /// window.width_px 320..16384 and window.height_px 240..16384 (unless full screen);
  /// window.monitor >= 0. run_session() calls it first.
  void validate() const;
};

/// Exit codes of `visemelab run`.
enum class ExitCode : int {
  complete = 0,     ///< every trial answered
  failure = 1,      ///< unexpected error (message on stderr)
  refused = 2,      ///< bad input or preflight failure: nothing was run
  paused = 3,       ///< ended early by Escape + Y (or the window was closed); resumable
};

/// The session cannot start: every problem the preflight found (stimuli, audio device), one
/// line each, so the experimenter sees the whole list at once. Nothing was run or stored.
class PreflightError : public InputError {
 public:
  PreflightError(std::vector<std::string> problems, bool audio_unavailable);
  const std::vector<std::string>& problems() const { return problems_; }
  /// One of the problems is that no audio output could be opened: the caller may offer to
  /// choose another device (audio_device) or to run without feedback audio (no_audio).
  bool audio_unavailable() const { return audio_unavailable_; }

 private:
  std::vector<std::string> problems_;
  bool audio_unavailable_ = false;
};

/// Runs the session. InputError propagates (the CLI prints it, exit 2): OptionError for a bad
/// option (validate(); also "participant", "session" not in the plan, "monitor" not
/// connected), SessionCompleteError for a complete session without `force`, PreflightError
/// (after a "preflight_failed" event) when stimuli or the audio device are not ready.
/// Nothing is written before the input is checked: options, plan, store state, lexicon and
/// stimulus sets are read first (an InputError there leaves no events file and no store), the
/// events sink opens for the preflight's verdict, and the store is created only once the
/// window is open.
ExitCode run_session(const SessionOptions& options);

}  // namespace vl::runner
