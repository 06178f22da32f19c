#include "visemelab/runner/session.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <map>
#include <set>

#include "screens.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/common/clock.hpp"
#include "visemelab/experiment/plan.hpp"
#include "visemelab/experiment/trial_store.hpp"
#include "visemelab/runner/audio_output.hpp"
#include "visemelab/runner/clip_presenter.hpp"
#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/runner/event_log.hpp"
#include "visemelab/runner/frame_pacer.hpp"
#include "visemelab/runner/group_gate.hpp"
#include "visemelab/runner/preflight.hpp"
#include "visemelab/runner/response_field.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl::runner {
namespace {

using nlohmann::json;

enum class Flow { go_on, end_requested };

std::string key_name(const KeyInput& k) {
  switch (k.kind) {
    case KeyInput::Kind::backspace: return "backspace";
    case KeyInput::Kind::enter: return "enter";
    case KeyInput::Kind::escape: return "escape";
    case KeyInput::Kind::character: break;
  }
  return "char";
}

std::string utf8(char32_t c) {
  std::string s;
  if (c < 0x80) s += static_cast<char>(c);
  else if (c < 0x800) { s += static_cast<char>(0xC0 | (c >> 6)); s += static_cast<char>(0x80 | (c & 0x3F)); }
  else if (c < 0x10000) {
    s += static_cast<char>(0xE0 | (c >> 12)); s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (c >> 18)); s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F)); s += static_cast<char>(0x80 | (c & 0x3F));
  }
  return s;
}

json timing_json(const PresentationReport& r, TimePoint replaced_at) {
  return {{"first_frame_s", monotonic_s(r.first_frame)},
          {"last_frame_s", monotonic_s(r.last_frame)},
          {"end_s", monotonic_s(replaced_at)},
          {"scheduled_start_s", monotonic_s(r.scheduled_start)},
          {"start_error_s", seconds_between(r.scheduled_start, r.first_frame)},
          {"duration_s", seconds_between(r.first_frame, replaced_at)},
          {"frames_expected", r.frames_expected},
          {"frames_shown", r.frames_shown},
          {"frames_dropped", r.frames_dropped},
          {"frames_skipped", r.frames_skipped},
          {"max_lateness_s", r.max_lateness_s}};
}

/// The lexicon that judges responses: --lexicon, or the bundled one; each file loaded once.
const Lexicon& session_lexicon(const SessionOptions& opt) {
  if (opt.lexicon.empty()) return Lexicon::bundled();
  static std::map<std::filesystem::path, Lexicon> loaded;
  auto it = loaded.find(opt.lexicon);
  if (it == loaded.end()) it = loaded.emplace(opt.lexicon, Lexicon::load(opt.lexicon)).first;
  return it->second;
}

class SessionRun {
 public:
  SessionRun(const SessionOptions& opt, Window& win, EventLog& log, TrialStore& store, SessionId id,
             const DisplayPacing& pacing, AudioOutput* audio, const std::vector<StimulusManifest>& sets,
             const std::vector<PlanTrial>& trials)
      : opt_(opt), win_(win), log_(log), store_(store), id_(id), pacing_(pacing), audio_(audio), sets_(sets),
        trials_(trials), total_(static_cast<int>(trials.size())) {}

  ExitCode run(bool resumed, int first_trial) {
    if (instructions(resumed, first_trial) == Flow::end_requested) return pause();
    while (auto trial = store_.next_unanswered_trial(id_)) {
      // Ended in the blank after the last answer: nothing is left to ask, so it is complete.
      if (run_trial(*trial) == Flow::end_requested) return store_.is_complete(id_) ? complete(false) : pause();
    }
    return complete(false);
  }

  /// A session whose every answer was already in the store (the last run stopped after its
  /// last commit, before marking it complete): nothing to ask, only to end it.
  ExitCode finish_answered(const SessionStart& started) {
    log_.emit("finishing_answered_session", {{"answered", started.answered},
                                             {"total", started.total},
                                             {"previous_status", started.previous_status}});
    return complete(true);
  }

  ExitCode complete(bool already_answered) {
    log_.drain();
    log_.print_stored(store_.end_session(id_, "complete"));
    if (already_answered) {
      const SessionInfo info = store_.session_info(id_);
      std::cerr << "visemelab run: finished " << info.participant << " session " << info.session
                << ", whose answers were all in the store (" << info.answered << " of " << info.total
                << "): the last run stopped after its last answer was committed, before marking the session "
                   "complete; nothing was asked again\n";
    }
    closing(true, already_answered);
    return ExitCode::complete;
  }

 private:
  // --- screens that wait -------------------------------------------------------------------

  /// Draws `draw` and swaps; returns the swap time.
  template <class F>
  TimePoint show(F&& draw, std::optional<TimePoint> at = std::nullopt) {
    win_.begin_frame();
    draw();
    win_.finish_drawing();
    if (at) sleep_until(after_seconds(*at, -pacing_.swap_lead_s()));
    return win_.present();
  }

  /// Escape (or the window closing) asks for confirmation; true if the session should end.
  bool confirm_end(const screens::Progress& p) {
    log_.emit("escape_pressed", {{"trial_index", p.trial_index}});
    while (true) {
      if (win_.close_requested()) break;
      show([&] { screens::confirm_end(win_, p); });
      win_.wait_for_input(0.5);
      for (const KeyInput& k : win_.take_input()) {
        if (k.kind == KeyInput::Kind::character && (k.codepoint == U'y' || k.codepoint == U'Y')) {
          log_.emit("end_confirmed", {{"trial_index", p.trial_index}}, k.time);
          return true;
        }
        if ((k.kind == KeyInput::Kind::character && (k.codepoint == U'n' || k.codepoint == U'N')) ||
            k.kind == KeyInput::Kind::escape) {
          log_.emit("end_cancelled", {{"trial_index", p.trial_index}}, k.time);
          return false;
        }
      }
    }
    log_.emit("window_closed", {{"trial_index", p.trial_index}});
    return true;
  }

  /// Shows a screen for `duration_s`, handling Escape; keys other than Escape are ignored.
  template <class F>
  Flow hold(F&& draw, double duration_s, const screens::Progress& p, std::optional<TimePoint> at = std::nullopt) {
    TimePoint shown = show(draw, at);
    const TimePoint until = after_seconds(shown, duration_s);
    while (monotonic_now() < until) {
      win_.wait_for_input(std::max(0.0, seconds_between(monotonic_now(), until)));
      bool escape = win_.close_requested();
      for (const KeyInput& k : win_.take_input()) escape = escape || k.kind == KeyInput::Kind::escape;
      if (escape) {
        if (confirm_end(p)) return Flow::end_requested;
        show(draw);
      }
    }
    return Flow::go_on;
  }

  Flow instructions(bool resumed, int first_trial) {
    auto draw = [&] { screens::instructions(win_, resumed, first_trial, total_); };
    show(draw);
    log_.emit("instructions_shown", {{"resumed", resumed}, {"first_trial", first_trial}});
    while (true) {
      win_.wait_for_input(0.5);
      if (win_.close_requested() && confirm_end({first_trial, total_, false})) return Flow::end_requested;
      for (const KeyInput& k : win_.take_input()) {
        if (k.kind == KeyInput::Kind::escape) {
          if (confirm_end({first_trial, total_, false})) return Flow::end_requested;
          show(draw);
          continue;
        }
        log_.emit("instructions_done", {{"key", key_name(k)}}, k.time);
        return Flow::go_on;
      }
    }
  }

  // --- one trial ---------------------------------------------------------------------------
  // In steps: decode the clip, ready cue, silent presentation with the prompt at its end, the
  // typed answer, its commit, feedback. The response is written to the store only once all it
  // records is known, and before the feedback shows the word (docs/formats.md §6).

  Flow run_trial(const PlanTrial& trial) {
    const screens::Progress progress{trial.trial_index, total_, trial.practice};
    const LoadedClip loaded = load_clip(trial);
    if (hold([&] { screens::ready_cue(win_, progress); }, opt_.ready_cue_s, progress) == Flow::end_requested) {
      return Flow::end_requested;
    }
    const SilentPresentation silent = present_silent(trial, progress, loaded.clip);
    const std::optional<TypedAnswer> answer = collect_answer(trial, progress, silent.clip_end);
    if (!answer) return Flow::end_requested;
    commit(trial, response_of(*answer, silent, *loaded.stim.entry));
    return feedback(trial, progress, loaded);
  }

  struct LoadedClip {
    ResolvedStimulus stim;
    media::AudioFormat fmt;  ///< the audio output's format (default-constructed without audio)
    media::DecodedClip clip;
  };

  /// The trial's clip, decoded (with its audio in the output's format); logs trial_start.
  LoadedClip load_clip(const PlanTrial& trial) {
    auto stim = find_stimulus(sets_, trial.word, trial.talker);
    if (!stim) throw InputError(trial.word, "no clip for talker " + trial.talker + " (preflight should have caught this)");
    const TimePoint decode_start = monotonic_now();
    media::AudioFormat fmt = audio_ ? audio_->format() : media::AudioFormat{};
    media::DecodedClip clip = media::decode_clip(stim->clip, audio_ && stim->audio.empty() ? &fmt : nullptr);
    if (audio_ && !stim->audio.empty()) {
      clip.audio = media::decode_audio(stim->audio, fmt);
      clip.audio_format = fmt;
    }
    log_.emit("trial_start", {{"trial_index", trial.trial_index}, {"practice", trial.practice},
                              {"word", trial.word}, {"talker", trial.talker}, {"clip", stim->clip.string()},
                              {"frames", clip.frames.size()}, {"fps", clip.fps},
                              {"audio_frames", clip.audio_frames()},
                              {"decode_s", seconds_between(decode_start, monotonic_now())}});
    return {std::move(*stim), fmt, std::move(clip)};
  }

  /// Where and how big clips are shown; silent (no audio) and started 50 ms ahead.
  static PresentationRequest silent_request() {
    PresentationRequest silent;
    silent.lead_s = 0.05;
    silent.centre = screens::kClipCentre;
    silent.max_width = screens::kClipMaxWidth;
    silent.max_height = screens::kClipMaxHeight;
    return silent;
  }

  struct SilentPresentation {
    std::string presented_at_utc;
    PresentationReport shown;
    TimePoint clip_end;  ///< the swap that replaced the last frame by the prompt: response times count from here
  };

  /// Silent presentation, then the (empty) prompt replaces the last frame at the clip's due end;
  /// keys typed during the clip are dropped. Logs presentation_start, presentation_end and
  /// response_prompt.
  SilentPresentation present_silent(const PlanTrial& trial, const screens::Progress& progress,
                                    const media::DecodedClip& clip, std::optional<TimePoint> start_at = std::nullopt) {
    SilentPresentation p;
    p.presented_at_utc = utc_now_iso8601();
    log_.emit("presentation_start", {{"trial_index", trial.trial_index}, {"kind", "silent"}});
    PresentationRequest request = silent_request();
    request.start_at = start_at;
    p.shown = present_clip(win_, pacing_, clip, request);
    p.clip_end = show([&] { screens::response_prompt(win_, progress, "", ""); }, p.shown.end);
    json timing = timing_json(p.shown, p.clip_end);
    timing["trial_index"] = trial.trial_index;
    timing["kind"] = "silent";
    log_.emit("presentation_end", timing);
    win_.poll();
    const std::size_t early_keys = win_.take_input().size();  // typed during the clip: not part of the answer
    log_.emit("response_prompt", {{"trial_index", trial.trial_index}, {"keys_ignored", early_keys}}, p.clip_end);
    return p;
  }

  struct TypedAnswer {
    std::string accepted;               ///< the lexicon's spelling of the accepted entry
    std::vector<std::string> refused;   ///< non-words entered before it
    ResponseTimes rt;
    bool timed_out = false;             ///< the deadline passed with no accepted entry
  };

  /// Letters echoed, Backspace, Enter; a non-word is refused (kept, with the lexicon's message
  /// shown) and the field cleared. Every key is logged (deferred: an fsync here would delay the
  /// next key's time stamp). Nothing if Escape (or closing the window) ended the session.
  std::optional<TypedAnswer> collect_answer(const PlanTrial& trial, const screens::Progress& progress,
                                            TimePoint clip_end, std::optional<TimePoint> deadline = std::nullopt) {
    ResponseField field;
    std::string message;
    auto draw_prompt = [&] { screens::response_prompt(win_, progress, field.text(), message); };
    TypedAnswer answer;
    while (answer.accepted.empty()) {
      if (deadline && monotonic_now() >= *deadline) {
        answer.timed_out = true;
        break;
      }
      win_.wait_for_input(deadline ? std::clamp(seconds_between(monotonic_now(), *deadline), 0.0, 0.5) : 0.5);
      bool dirty = false;
      bool escape = win_.close_requested();
      for (const KeyInput& k : win_.take_input()) {
        const double rt_s = seconds_between(clip_end, k.time);
        if (k.kind == KeyInput::Kind::escape) {
          escape = true;
          continue;
        }
        answer.rt.key(k.kind, rt_s);
        json key{{"trial_index", trial.trial_index}, {"key", key_name(k)}, {"rt_s", rt_s}};
        if (k.kind == KeyInput::Kind::character) {
          key["char"] = utf8(k.codepoint);
          key["echoed"] = field.type(k.codepoint);
        } else if (k.kind == KeyInput::Kind::backspace) {
          field.backspace();
        }
        key["text"] = field.text();
        log_.emit_deferred("keystroke", key, k.time);  // an fsync here would delay the next key's timestamp
        dirty = true;
        if (k.kind != KeyInput::Kind::enter) continue;
        const Judgement j = judge_response(field.text(), session_lexicon(opt_));
        if (j.verdict == Judgement::Verdict::refused) {
          answer.refused.push_back(field.text());
          log_.emit_deferred("response_refused",
                             {{"trial_index", trial.trial_index}, {"entry", field.text()}, {"rt_s", rt_s}}, k.time);
          message = j.message;
          field.clear();
        } else if (j.verdict == Judgement::Verdict::accepted) {
          answer.accepted = j.word;
          answer.rt.enter_s = rt_s;
          break;  // keys after Enter belong to no answer
        }
      }
      if (escape && answer.accepted.empty()) {
        if (confirm_end(progress)) return std::nullopt;
        dirty = true;
      }
      if (dirty) show(draw_prompt);
    }
    return answer;
  }

  /// The store's record of the trial, from the answer, the presentation and the stimulus.
  static TrialResponse response_of(const TypedAnswer& answer, const SilentPresentation& silent,
                                   const ManifestEntry& stimulus) {
    TrialResponse response;
    response.response = answer.accepted;
    response.refused_entries = answer.refused;
    response.rt_first_key_s = answer.rt.first_key_s;
    response.rt_enter_s = answer.rt.enter_s;
    response.presented_at_utc = silent.presented_at_utc;
    response.stimulus_sha256 = stimulus.sha256;
    response.parameter_set_sha256 = stimulus.parameter_set_sha256;
    response.frames_shown = silent.shown.frames_shown;
    response.frames_dropped = silent.shown.frames_dropped;
    return response;
  }

  /// Durable before feedback (docs/formats.md §6, the trial store).
  void commit(const PlanTrial& trial, const TrialResponse& response) {
    log_.drain();  // the keystrokes are in the store before the response that ends them
    RecordResult recorded = store_.record_response(id_, trial.trial_index, response);
    if (recorded.outcome == RecordOutcome::Recorded) {
      recorded.event["committed"] = true;  // printed only now, after the commit
      log_.print_stored(recorded.event);
    } else {  // cannot happen in one runner (the trial was unanswered); kept in the log if it does
      log_.emit("response_already_recorded", {{"trial_index", trial.trial_index}, {"response", response.response}});
    }
  }

  /// Feedback: the clip again with its audio, the written word on the left; then the blank
  /// between trials. Logs feedback_start, feedback_end (with the audio's timing) and trial_end.
  Flow feedback(const PlanTrial& trial, const screens::Progress& progress, const LoadedClip& loaded,
                std::optional<TimePoint> at = std::nullopt) {
    const media::DecodedClip& clip = loaded.clip;
    PresentationRequest fb = silent_request();
    fb.start_at = at;
    fb.audio = audio_;
    fb.lead_s = audio_ ? audio_->output_latency_s() + 0.1 : 0.05;
    fb.overlay = [&] { screens::feedback_word(win_, trial.word, clip); };
    log_.emit("feedback_start", {{"trial_index", trial.trial_index}, {"word", trial.word}, {"audio", audio_ != nullptr}});
    const PresentationReport fed = present_clip(win_, pacing_, clip, fb);
    const TimePoint fb_end = show([] {}, fed.end);
    json fj = feedback_json(fed, fb_end, loaded);
    fj["trial_index"] = trial.trial_index;
    log_.emit("feedback_end", fj, fb_end);
    if (hold([&] { screens::blank(win_); }, opt_.inter_trial_s, progress, fb_end) == Flow::end_requested) {
      log_.emit("trial_end", {{"trial_index", trial.trial_index}});
      return Flow::end_requested;
    }
    log_.emit("trial_end", {{"trial_index", trial.trial_index}});
    return Flow::go_on;
  }

  /// feedback_end's timing: the frames', and with audio how its samples reached the DAC
  /// against the clip's duration of audio.
  static json feedback_json(const PresentationReport& fed, TimePoint fb_end, const LoadedClip& loaded) {
    json fj = timing_json(fed, fb_end);
    if (fed.audio) {
      const double expected_s = static_cast<double>(loaded.clip.audio_frames()) / loaded.fmt.sample_rate_hz;
      fj["audio_frames_scheduled"] = fed.audio->frames_scheduled;
      fj["audio_frames_delivered"] = fed.audio->frames_delivered;
      fj["audio_complete"] = fed.audio->completed;
      fj["audio_expected_s"] = expected_s;
      fj["audio_duration_s"] = fed.audio->duration_s();
      fj["audio_duration_error_s"] = fed.audio->duration_s() - expected_s;
      fj["audio_fitted_duration_s"] = fed.audio->fitted_duration_s;
      fj["audio_callbacks"] = fed.audio->callbacks;
      fj["audio_max_callback_gap_s"] = fed.audio->max_callback_gap_s;
      fj["audio_started_late"] = fed.audio->started_late;
      fj["audio_underflows"] = fed.audio->underflows;
      if (fed.av_offset_s) fj["av_offset_s"] = *fed.av_offset_s;
    }
    return fj;
  }

  // --- in a group of stations (group_gate.hpp; docs/architecture.md, "Synchronised stations") --
 public:
  /// The coordinator picks each trial and when its clip starts; the answer is committed (or
  /// recorded as no response at the timeout) before this station says so, and the feedback
  /// starts when the coordinator has heard from every station.
  ExitCode run_grouped(GroupGate& gate, const GroupJoin& who) {
    gate.join(who);
    std::set<int> settled;
    for (const SettledTrial& t : who.settled) settled.insert(t.trial_index);
    int first_trial = 1;  // a timed-out trial is settled too: the first one this station has not settled
    while (settled.count(first_trial)) ++first_trial;
    if (instructions(!settled.empty(), first_trial) == Flow::end_requested) return pause_group(gate);
    gate.report(group_status(GroupStatus::Phase::idle));
    using Kind = GroupDirective::Kind;
    while (true) {
      const auto d = await_group(gate, "Waiting for the other participants...", [](const GroupDirective& g) {
        return g.kind == Kind::prepare || g.kind == Kind::finished || g.kind == Kind::refused;
      });
      if (!d) return pause_group(gate);
      record_absent(d->absent, settled);
      if (d->kind == Kind::refused) throw InputError("coordinator", d->message);
      if (d->kind == Kind::finished) {
        gate.report(group_status(GroupStatus::Phase::finished));
        return complete(false);
      }
      const int k = d->trial_index;
      if (k < 1 || k > total_ || settled.count(k)) {
        throw std::runtime_error("coordinator asked for trial " + std::to_string(k) + ", which this station cannot run");
      }
      const std::optional<Flow> flow = run_group_trial(gate, trials_[static_cast<std::size_t>(k - 1)], settled);
      if (!flow || *flow == Flow::end_requested) return pause_group(gate);
    }
  }

 private:
  /// One trial in the group; nullopt or end_requested when the participant ended the session.
  std::optional<Flow> run_group_trial(GroupGate& gate, const PlanTrial& trial, std::set<int>& settled) {
    using Kind = GroupDirective::Kind;
    const int k = trial.trial_index;
    const screens::Progress progress{k, total_, trial.practice};
    const LoadedClip loaded = load_clip(trial);
    gate.report(group_status(GroupStatus::Phase::ready, k));
    const auto s = await_group(gate, "Waiting for the other participants...", [k](const GroupDirective& g) {
      return g.kind != Kind::connecting && !(g.kind == Kind::prepare && g.trial_index == k);
    });
    if (!s) return std::nullopt;
    if (s->kind != Kind::start || s->trial_index != k) return Flow::go_on;  // the group moved on: ask again
    gate.report(group_status(GroupStatus::Phase::answering, k));
    log_.emit("group_start", {{"trial_index", k}, {"start_at_s", monotonic_s(s->at)},
                              {"start_at_group_s", gate.group_clock_s(s->at)},
                              {"answer_timeout_s", s->answer_timeout_s}});
    const double cue_s = std::max(0.0, seconds_between(monotonic_now(), s->at) - 0.1);
    if (hold([&] { screens::ready_cue(win_, progress); }, cue_s, progress) == Flow::end_requested) return std::nullopt;
    const SilentPresentation silent = present_silent(trial, progress, loaded.clip, s->at);
    log_.emit("group_onset", {{"trial_index", k}, {"first_frame_s", monotonic_s(silent.shown.first_frame)},
                              {"onset_group_s", gate.group_clock_s(silent.shown.first_frame)},
                              {"scheduled_group_s", gate.group_clock_s(s->at)},
                              {"start_error_s", seconds_between(s->at, silent.shown.first_frame)}});
    const auto answer =
        collect_answer(trial, progress, silent.clip_end, after_seconds(silent.clip_end, s->answer_timeout_s));
    if (!answer) return std::nullopt;
    std::string outcome = "answered";
    if (answer->timed_out) {
      outcome = "timeout";
      log_.emit("no_response", {{"trial_index", k}, {"reason", outcome}, {"refused_entries", answer->refused},
                                {"answer_timeout_s", s->answer_timeout_s}});
    } else {
      commit(trial, response_of(*answer, silent, *loaded.stim.entry));
    }
    settled.insert(k);
    gate.report(group_status(GroupStatus::Phase::committed, k, outcome));
    // Until this trial's feedback; or the group went on without releasing it (a new trial, the end).
    const auto f = await_group(gate, "Waiting for the other participants...", [k](const GroupDirective& g) {
      return g.kind != Kind::connecting && g.kind != Kind::wait &&
             !((g.kind == Kind::start || g.kind == Kind::prepare) && g.trial_index == k);
    });
    if (!f) return std::nullopt;
    Flow flow = Flow::go_on;
    if (f->kind == Kind::feedback && f->trial_index == k) {
      flow = feedback(trial, progress, loaded, f->at);
    } else {
      log_.emit("feedback_skipped", {{"trial_index", k}, {"directive_trial_index", f->trial_index}});
    }
    gate.report(group_status(GroupStatus::Phase::idle, k));
    return flow;
  }

  /// Shows `message` until the directive satisfies `done`, logging clock synchronisations;
  /// nullopt if the participant ended the session (Escape + Y) meanwhile.
  template <class Done>
  std::optional<GroupDirective> await_group(GroupGate& gate, const std::string& message, Done done) {
    const screens::Progress none{0, total_, false};
    auto draw = [&] { screens::waiting(win_, message); };
    show(draw);
    while (true) {
      if (auto c = gate.take_clock_sync()) {
        log_.emit("clock_sync", {{"generation", c->generation}, {"offset_s", c->offset_s}, {"rtt_s", c->rtt_s},
                                 {"samples", c->samples}, {"coordinator", c->coordinator}});
      }
      GroupDirective d = gate.directive();
      if (done(d)) return d;
      win_.wait_for_input(0.005);
      bool escape = win_.close_requested();
      for (const KeyInput& k : win_.take_input()) escape = escape || k.kind == KeyInput::Kind::escape;
      if (escape) {
        if (confirm_end(none)) return std::nullopt;
        show(draw);
      }
    }
  }

  /// Trials the group did while this station was away: no response, reason "absent".
  void record_absent(const std::vector<int>& absent, std::set<int>& settled) {
    for (int k : absent) {
      if (!settled.insert(k).second) continue;
      log_.emit("no_response", {{"trial_index", k}, {"reason", "absent"}});
    }
  }

  ExitCode pause_group(GroupGate& gate) {
    gate.report(group_status(GroupStatus::Phase::paused));
    return pause();
  }

  // --- the end -------------------------------------------------------------------------------

  ExitCode pause() {
    log_.drain();  // the store is used directly below: no deferred writer in flight
    log_.print_stored(store_.end_session(id_, "paused"));
    closing(false, false);
    return ExitCode::paused;
  }

  void closing(bool complete, bool already_answered) {
    const SessionInfo info = store_.session_info(id_);
    auto draw = [&] { screens::closing(win_, complete, info.answered, info.total, already_answered); };
    show(draw);
    log_.emit("closing_shown", {{"complete", complete}, {"already_answered", already_answered}});
    win_.take_input();
    const TimePoint until = after_seconds(monotonic_now(), complete ? opt_.closing_timeout_s : std::min(3.0, opt_.closing_timeout_s));
    std::string reason = "timeout";
    while (monotonic_now() < until) {
      if (win_.close_requested()) {
        reason = "window_closed";
        break;
      }
      win_.wait_for_input(std::max(0.0, seconds_between(monotonic_now(), until)));
      const auto keys = win_.take_input();
      if (!keys.empty()) {
        reason = "key " + key_name(keys.front());
        break;
      }
      show(draw);
    }
    log_.emit("closing_done", {{"reason", reason}});
  }

  const SessionOptions& opt_;
  Window& win_;
  EventLog& log_;
  TrialStore& store_;
  SessionId id_;
  DisplayPacing pacing_;
  AudioOutput* audio_;
  const std::vector<StimulusManifest>& sets_;
  const std::vector<PlanTrial>& trials_;
  int total_;
};

/// The store refuses a complete session in begin_session(); asking first avoids opening a
/// window (and the preflight) for nothing.
void refuse_if_complete(const SessionOptions& opt) {
  if (opt.force || !std::filesystem::exists(opt.store)) return;
  const TrialStore store = TrialStore::open_read_only(opt.store);
  for (const SessionInfo& s : store.latest_sessions()) {
    if (s.participant == opt.participant && s.session == opt.session && s.status == "complete") {
      throw SessionCompleteError(opt.store.string(), opt.participant, opt.session, s.answered, s.total);
    }
  }
}

/// The trials of a session that a group need not run again: answered, or recorded as no
/// response (timeout, absent) by a no_response event (docs/formats.md §7).
std::vector<SettledTrial> settled_trials(const TrialStore& store, SessionId id) {
  std::map<int, std::string> settled;
  for (const StoredTrial& t : store.trials(id)) {
    if (t.response) settled[t.plan.trial_index] = "answered";
  }
  for (const StoredEvent& e : store.events(id)) {
    if (e.type == "no_response") settled.emplace(e.payload.at("trial_index").get<int>(), e.payload.at("reason").get<std::string>());
  }
  std::vector<SettledTrial> out;
  for (const auto& [k, outcome] : settled) out.push_back({k, outcome});
  return out;
}

json pacing_json(const DisplayPacing& p) {
  return {{"nominal_refresh_hz", p.nominal_refresh_hz},
          {"measured_swap_interval_s", p.measured_swap_interval_s},
          {"swap_interval", 1},
          {"swap_returns_early", p.swap_returns_early},
          {"measured_swap_cost_s", p.measured_swap_cost_s},
          {"pacing", p.swap_returns_early ? "clock (swaps return early: vsync is not pacing this display)"
                                          : "vsync + clock"},
          {"swap_lead_s", p.swap_lead_s()}};
}

json presentation_json(const PresentationSettings& p) {
  return {{"ready_cue_s", p.ready_cue_s},   {"inter_trial_s", p.inter_trial_s},     {"fullscreen", p.fullscreen},
          {"monitor", p.monitor},           {"window_width_px", p.window_width_px}, {"window_height_px", p.window_height_px}};
}

void check_seconds(double value_s, const char* field) {
  if (!std::isfinite(value_s) || value_s < 0.0 || value_s > 60.0)
    throw OptionError(field, (std::ostringstream() << value_s).str() + " is out of range: seconds from 0 to 60");
}

void check_side(int px, int min_px, const char* field, const char* side) {
  if (px < min_px || px > 16384)
    throw OptionError(field, std::string(side) + " " + std::to_string(px) +
                                 " px is out of range: windows are from 320x240 to 16384x16384 px");
}

}  // namespace

void SessionOptions::validate() const {
  check_seconds(ready_cue_s, "ready_cue_s");
  check_seconds(inter_trial_s, "inter_trial_s");
  check_seconds(closing_timeout_s, "closing_timeout_s");
  if (!window.fullscreen) {
    check_side(window.width_px, 320, "window.width_px", "width");
    check_side(window.height_px, 240, "window.height_px", "height");
  }
  if (window.monitor < 0)
    throw OptionError("window.monitor", "monitors are numbered from 0, not " + std::to_string(window.monitor));
}

namespace {
std::string problem_list(const std::vector<std::string>& problems) {
  std::string text = std::to_string(problems.size()) + " problem(s):";
  for (const auto& p : problems) text += "\n  " + p;
  return text;
}
}  // namespace

PreflightError::PreflightError(std::vector<std::string> problems, bool audio_unavailable)
    : InputError("preflight", problem_list(problems)),
      problems_(std::move(problems)),
      audio_unavailable_(audio_unavailable) {}

ExitCode run_session(const SessionOptions& opt) {
  opt.validate();
  const Plan plan = Plan::load(opt.plan);
  const std::vector<PlanTrial> trials = plan.session_trials(opt.participant, opt.session);
  refuse_if_complete(opt);
  const Lexicon& lexicon = session_lexicon(opt);  // load now (it throws naming the file if broken), not at the first Enter

  // Preflight: stimuli and the audio device, every problem listed.
  std::vector<StimulusManifest> sets;
  for (const auto& dir : opt.stimuli) sets.push_back(StimulusManifest::load(dir));
  std::vector<std::string> problems = preflight_stimuli(sets, trials);
  std::unique_ptr<AudioOutput> audio;
  bool audio_unavailable = false;
  if (!opt.no_audio) {
    try {
      audio = AudioOutput::open(opt.audio_device);
    } catch (const InputError& e) {
      problems.push_back(e.what());
      audio_unavailable = true;
    }
  }
  // The --events sink only now: input refused above (an InputError) leaves no file behind.
  std::unique_ptr<EventLog> log_ptr = EventLog::for_sink(opt.events);
  EventLog& log = *log_ptr;
  log.set_identity(opt.participant, opt.session);
  if (!problems.empty()) {
    log.print_only("preflight_failed", {{"problems", problems}});
    throw PreflightError(std::move(problems), audio_unavailable);
  }
  const auto needed = clips_needed(trials);
  log.print_only("preflight_ok", {{"clips_verified", needed.size()}, {"stimulus_sets", opt.stimuli.size()}});

  // The window first: a missing display or monitor must not leave a new store file behind.
  auto window = open_window(opt.window);
  const DisplayPacing pacing = probe_display_pacing(*window, [] {});
  TrialStore store = TrialStore::open(opt.store);
  // Destroyed before `store`: no deferred event may be written into a closed store.
  struct DrainFirst {
    EventLog& log;
    ~DrainFirst() {
      try {
        log.drain();
      } catch (...) {
        // already failing: the exception in flight says why
      }
    }
  } drain_first{log};

  SessionSpec spec;
  spec.plan_path = opt.plan.string();
  spec.plan_sha256 = plan.sha256();
  spec.participant = opt.participant;
  spec.group = plan.group_of(opt.participant);
  spec.session = opt.session;
  for (const auto& s : sets) spec.stimuli.push_back({s.folder().string(), s.sha256()});
  spec.software_version = software_version();
  json audio_info = audio ? json{{"device", audio->device_description()},
                                 {"sample_rate_hz", audio->format().sample_rate_hz},
                                 {"channels", audio->format().channels},
                                 {"output_latency_s", audio->output_latency_s()}}
                          : json{{"device", nullptr}, {"disabled_by", "no_audio"}};
  spec.extra = {{"display", window->description()}, {"pacing", pacing_json(pacing)}, {"audio", audio_info},
                {"lexicon", {{"path", lexicon.path().string()}, {"sha256", lexicon.sha256()}}}};
  // What shaped what the participant saw in this sitting, with the window as it opened.
  spec.presentation = PresentationSettings{opt.ready_cue_s,    opt.inter_trial_s,  opt.window.fullscreen,
                                           opt.window.monitor, window->width_px(), window->height_px()};
  const SessionStart started =
      store.begin_session(spec, trials, opt.force ? RerunPolicy::NewAttempt : RerunPolicy::RefuseComplete);
  log.attach(store, started.id);

  const auto next = store.next_unanswered_trial(started.id);
  const int first_trial = next ? next->trial_index : static_cast<int>(trials.size()) + 1;
  log.emit("runner_start", {{"attempt", started.attempt}, {"resumed", started.resumed},
                            {"answered", started.answered}, {"total", started.total}, {"first_trial", first_trial},
                            {"display", window->description()}, {"audio", audio_info},
                            {"software_version", software_version()},
                            {"presentation", presentation_json(*spec.presentation)}});
  log.emit("display_pacing", pacing_json(pacing));
  if (pacing.swap_returns_early) {
    std::cerr << "visemelab run: swaps return early (measured " << pacing.measured_swap_interval_s * 1e3
              << " ms apart, refresh " << pacing.refresh_interval_s() * 1e3
              << " ms): vsync is not pacing this display; frames are paced by the clock\n";
  }
  SessionRun run(opt, *window, log, store, started.id, pacing, audio.get(), sets, trials);
  if (opt.group) {
    const GroupJoin who{opt.participant, spec.group, opt.session, spec.plan_sha256, started.total,
                        settled_trials(store, started.id)};
    return run.run_grouped(*opt.group, who);
  }
  if (started.all_answered()) return run.finish_answered(started);
  return run.run(started.resumed && started.answered > 0, first_trial);
}

}  // namespace vl::runner
