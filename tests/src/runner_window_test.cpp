// The runner in a real window under Xvfb, typed at by xdotool as a participant would, with
// feedback audio through a JACK dummy server (real-time, no sound card). Each test starts and
// stops its own Xvfb and jackd, makes its own small stimulus sets and plan, and runs the real
// `visemelab run` binary, following its --events JSON lines to know when to type.
#include <gtest/gtest.h>

#include <signal.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "visemelab/common/csv.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/experiment/plan.hpp"
#include "visemelab/experiment/trial_store.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/test/clip_maker.hpp"
#include "visemelab/test/desktop.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/wordlists/lexicon.hpp"
#include "window_study.hpp"

namespace vl::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class RunnerWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fresh_dir(std::string("runner_window_") + info->name());
    display_ = std::make_unique<VirtualDisplay>();
    jack_ = std::make_unique<JackDummy>(dir_);
    study_ = std::make_unique<Study>(dir_, sessions());
    env_ = jack_->env();
    env_["DISPLAY"] = display_->name();
  }

  virtual int sessions() const { return 2; }

  std::unique_ptr<Process> start_runner(const std::string& audio = "jack") {
    return std::make_unique<Process>(study_->run_args("P01", 1, audio), env_, /*capture_stdout=*/true,
                                     dir_ / "runner.stderr");
  }

  /// Waits for the runner's window and instruction screen, then presses a key to start.
  std::unique_ptr<Typist> start_typing(EventFollower& ev, Process& runner) {
    ev.wait_for("runner_start", 60);
    auto kb = typist(ev, runner);
    ev.wait_for("instructions_shown");
    kb->key("space");
    return kb;
  }

  /// The typist for the runner's window. If typing fails, the error says why: the runner's
  /// exit status, every event it printed and its stderr.
  std::unique_ptr<Typist> typist(EventFollower& ev, Process& runner) {
    return std::make_unique<Typist>(display_->name(), "visemelab run P01 session 1", [this, &ev, &runner] {
      try {
        ev.wait_for("(the rest)", 5);
      } catch (const std::exception&) {
        // reads to the end of the runner's output (or for 5 s): only what it printed matters
      }
      std::string events;
      for (const json& j : ev.seen()) events += "  " + j.dump() + "\n";
      const auto status = runner.wait(5);
      return "runner exit status: " + (status ? std::to_string(*status) : std::string("still running")) +
             "\nits events:\n" + events + "its stderr:\n" + stderr_text();
    });
  }

  /// Answers the prompt of `trial_index` with `typed` (followed by Return) and returns the
  /// response_accepted line.
  json answer(EventFollower& ev, Typist& kb, int trial_index, const std::string& typed) {
    ev.wait_for("response_prompt", 30, [&](const json& j) { return j["trial_index"] == trial_index; });
    kb.type(typed);
    kb.key("Return");
    return ev.wait_for("response_accepted", 30, [&](const json& j) { return j["trial_index"] == trial_index; });
  }

  std::string stderr_text() const {
    std::ifstream in(dir_ / "runner.stderr");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  fs::path dir_;
  std::unique_ptr<VirtualDisplay> display_;
  std::unique_ptr<JackDummy> jack_;
  std::unique_ptr<Study> study_;
  Env env_;
};

/// Reads an ImageMagick-converted raw RGB dump of a PNG.
struct Picture {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  explicit Picture(const fs::path& png) {
    RunResult size = run_program({"identify", "-format", "%w %h", png.string()});
    std::sscanf(size.output.c_str(), "%d %d", &w, &h);
    const fs::path raw = png.string() + ".rgb";
    run_program({"convert", png.string(), "-depth", "8", "rgb:" + raw.string()});
    std::ifstream in(raw, std::ios::binary);
    rgb.assign(std::istreambuf_iterator<char>(in), {});
  }
  /// Fraction of pixels in the box (fractions of the picture) that differ from `bg` by > 40.
  double ink(float x0, float y0, float x1, float y1, const unsigned char* bg) const {
    int n = 0, hit = 0;
    for (int y = int(y0 * h); y < int(y1 * h); ++y) {
      for (int x = int(x0 * w); x < int(x1 * w); ++x, ++n) {
        const unsigned char* p = &rgb[(static_cast<std::size_t>(y) * w + x) * 3];
        if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 40) ++hit;
      }
    }
    return n ? double(hit) / n : 0.0;
  }
  /// Fraction of strongly coloured pixels (testsrc's colour bars; text is grey-white).
  double colour(float x0, float y0, float x1, float y1) const {
    int n = 0, hit = 0;
    for (int y = int(y0 * h); y < int(y1 * h); ++y) {
      for (int x = int(x0 * w); x < int(x1 * w); ++x, ++n) {
        const unsigned char* p = &rgb[(static_cast<std::size_t>(y) * w + x) * 3];
        const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
        if (mx - mn > 80) ++hit;
      }
    }
    return n ? double(hit) / n : 0.0;
  }
};

TEST_F(RunnerWindow, ParticipantTypesRefusedWordCorrectsAndCompletesSession) {
  auto runner = start_runner();
  EventFollower ev(*runner);
  const json start = ev.wait_for("runner_start", 60);
  EXPECT_FALSE(start["resumed"].get<bool>());
  EXPECT_EQ(start["total"], 5);
  const json pacing = ev.wait_for("display_pacing");
  EXPECT_TRUE(pacing["swap_returns_early"].get<bool>()) << "Xvfb swaps return early; the runner must notice";
  auto kbp = typist(ev, *runner);
  Typist& kb = *kbp;
  ev.wait_for("instructions_shown");
  kb.key("space");

  const std::vector<PlanTrial> trials = study_->loaded.session_trials("P01", 1);
  ASSERT_EQ(trials.size(), 5u);
  ASSERT_TRUE(trials[0].practice);
  std::map<int, std::string> expected;   // trial_index -> accepted response

  // Trial 1: a non-word (refused), then a word typed with a slip corrected by BackSpace.
  ev.wait_for("response_prompt", 30, [](const json& j) { return j["trial_index"] == 1; });
  kb.type("zzkq");
  kb.key("Return");
  const json refused = ev.wait_for("response_refused");
  EXPECT_EQ(refused["entry"], "zzkq");
  kb.type("Peax");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  screenshot(display_->name(), kb.window_id(), dir_ / "response.png");   // typed text + refusal message
  kb.key("BackSpace");
  kb.key("Return");
  const json first = ev.wait_for("response_accepted", 30);
  EXPECT_EQ(first["response"], "pea");
  EXPECT_EQ(first["refused_entries"], json::array({"zzkq"}));
  expected[1] = "pea";
  // Feedback: screenshot mid-clip (the word on the left, the clip in the middle).
  ev.wait_for("feedback_start");
  std::this_thread::sleep_for(std::chrono::milliseconds(450));
  screenshot(display_->name(), kb.window_id(), dir_ / "feedback.png");
  const json fb1 = ev.wait_for("feedback_end");

  // Trials 2-5: the word itself for some, another lexicon word (mixed case) for others.
  const std::vector<std::string> typed = {trials[1].word, "Fan", trials[3].word, "tie"};
  for (int i = 0; i < 4; ++i) {
    expected[i + 2] = Lexicon::normalise(typed[i]);
    const json a = answer(ev, kb, i + 2, typed[i]);
    EXPECT_EQ(a["response"], expected[i + 2]);
  }
  ev.wait_for("session_end", 60);
  ev.wait_for("closing_shown");
  ASSERT_TRUE(runner->running()) << stderr_text();
  kb.key("Return");
  EXPECT_EQ(ev.wait_for("closing_done")["reason"], "key enter");
  ASSERT_EQ(runner->wait(30), 0) << stderr_text();

  // --- the events: timing as measured (figures printed; limits allow a loaded 2-core machine) ---
  std::map<int, int> silent_frames_shown;
  for (const json& p : ev.of_type("presentation_end")) {
    const int t = p["trial_index"].get<int>();
    silent_frames_shown[t] = p["frames_shown"].get<int>();
    EXPECT_EQ(p["frames_expected"], kClipFrames);
    EXPECT_EQ(p["frames_shown"].get<int>() + p["frames_skipped"].get<int>(), kClipFrames) << p.dump();
    EXPECT_GE(p["frames_dropped"].get<int>(), p["frames_skipped"].get<int>());
    // The prompt replaces the last frame no earlier than the clip's end (30 frames at 30/s),
    // counted from the scheduled start: a late start is caught up by skipping frames, so the
    // clip keeps its schedule rather than its length.
    EXPECT_GT(p["end_s"].get<double>() - p["scheduled_start_s"].get<double>(), kClip_s - 1.0 / kClipFps) << p.dump();
    EXPECT_LT(p["duration_s"].get<double>(), kClip_s + 0.3) << p.dump();
    std::printf("silent trial %d: duration %.4f s, start error %+.2f ms, %d shown, %d dropped (%d skipped), "
                "max lateness %.2f ms\n",
                t, p["duration_s"].get<double>(), p["start_error_s"].get<double>() * 1e3,
                p["frames_shown"].get<int>(), p["frames_dropped"].get<int>(), p["frames_skipped"].get<int>(),
                p["max_lateness_s"].get<double>() * 1e3);
  }
  const auto fbs = ev.of_type("feedback_end");
  ASSERT_EQ(fbs.size(), 5u);
  EXPECT_GT(start["audio"]["output_latency_s"].get<double>(), 0.0);
  // The renderer (llvmpipe on both cores) competes with jackd and the audio thread, neither
  // real-time here, on a VM whose host stalls it now and then. Every feedback must deliver
  // all its audio in about the clip's time; the precise figures are asked of the best
  // feedback (a systematic error would show in all five), as in audio_output_test.cpp.
  std::vector<double> audio_errors;
  int on_time = 0;
  for (const json& f : fbs) {
    EXPECT_EQ(f["audio_frames_delivered"], f["audio_frames_scheduled"]);
    EXPECT_GT(f["audio_frames_scheduled"].get<int>(), 22050 * 0.95);
    EXPECT_TRUE(f["audio_complete"].get<bool>());
    EXPECT_LT(std::abs(f["av_offset_s"].get<double>()), 0.1) << f.dump();
    EXPECT_LT(std::abs(f["audio_duration_error_s"].get<double>()), 0.2) << f.dump();
    audio_errors.push_back(std::abs(f["audio_duration_error_s"].get<double>()));
    if (!f["audio_started_late"].get<bool>()) {
      ++on_time;
      // Audio starts at frame 0's due time: the A/V offset is exactly minus frame 0's lateness.
      EXPECT_NEAR(f["av_offset_s"].get<double>(), -f["start_error_s"].get<double>(), 0.0005) << f.dump();
    }
    std::printf("feedback trial %d: A/V offset %+.2f ms, audio duration error %+.2f ms (fitted %+.2f ms, longest "
                "callback gap %.1f ms), %d shown, %d dropped, max lateness %.2f ms\n",
                f["trial_index"].get<int>(), f["av_offset_s"].get<double>() * 1e3,
                f["audio_duration_error_s"].get<double>() * 1e3,
                (f["audio_fitted_duration_s"].get<double>() - f["audio_expected_s"].get<double>()) * 1e3,
                f["audio_max_callback_gap_s"].get<double>() * 1e3, f["frames_shown"].get<int>(),
                f["frames_dropped"].get<int>(), f["max_lateness_s"].get<double>() * 1e3);
  }
  EXPECT_GE(on_time, 1) << "no feedback's audio started on time";
  EXPECT_LT(*std::min_element(audio_errors.begin(), audio_errors.end()), 0.008)
      << "best |audio duration error| over the 5 feedbacks";
  (void)fb1;

  // --- the store, row by row ---
  const TrialStore store = TrialStore::open_read_only(study_->store);
  ASSERT_EQ(store.sessions().size(), 1u);
  const SessionInfo info = store.sessions()[0];
  EXPECT_EQ(info.status, "complete");
  EXPECT_EQ(info.answered, 5);
  const auto stored = store.trials(info.id);
  ASSERT_EQ(stored.size(), 5u);
  for (const StoredTrial& t : stored) {
    SCOPED_TRACE("trial " + std::to_string(t.plan.trial_index));
    EXPECT_EQ(t.plan, trials[t.plan.trial_index - 1]);
    ASSERT_TRUE(t.response.has_value());
    EXPECT_EQ(t.response->response, expected[t.plan.trial_index]);
    EXPECT_EQ(t.response->refused_entries,
              t.plan.trial_index == 1 ? std::vector<std::string>{"zzkq"} : std::vector<std::string>{});
    EXPECT_GT(*t.response->rt_first_key_s, 0.0);
    EXPECT_GT(*t.response->rt_enter_s, *t.response->rt_first_key_s);
    EXPECT_EQ(t.response->stimulus_sha256, sha256_file(study_->clip_of.at({t.plan.word, t.plan.talker})));
    EXPECT_EQ(t.response->parameter_set_sha256,
              t.plan.talker == "synthetic" ? sha256_hex("test parameter set") : std::string());
    EXPECT_EQ(*t.response->frames_shown, silent_frames_shown.at(t.plan.trial_index));
    EXPECT_EQ(t.software_version, software_version());
  }
  // Event log: every keystroke of trial 1 is there, with the refused entry.
  std::vector<std::string> keys;
  bool refused_logged = false;
  for (const StoredEvent& e : store.events(info.id)) {
    if (e.type == "keystroke" && e.payload["trial_index"] == 1) keys.push_back(e.payload["key"].get<std::string>());
    if (e.type == "response_refused") refused_logged = e.payload["entry"] == "zzkq";
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"char", "char", "char", "char", "enter", "char", "char", "char", "char",
                                            "backspace", "enter"}));
  EXPECT_TRUE(refused_logged);

  // --- the export, row by row ---
  const fs::path csv = dir_ / "trials.csv";
  RunResult ex = run_program({VISEMELAB_CLI, "export", "--store", study_->store.string(), "-o", csv.string()});
  ASSERT_EQ(ex.exit_code, 0) << ex.output;
  const CsvTable table = read_csv(csv);
  ASSERT_EQ(table.rows.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const CsvRow& row = table.rows[i];
    const PlanTrial& t = trials[i];
    SCOPED_TRACE("csv row " + std::to_string(i + 1));
    EXPECT_EQ(table.text(row, "participant"), "P01");
    EXPECT_EQ(table.text(row, "group"), t.group);
    EXPECT_EQ(table.integer(row, "session"), 1);
    EXPECT_EQ(table.integer(row, "trial_index"), t.trial_index);
    EXPECT_EQ(table.integer(row, "practice"), t.practice ? 1 : 0);
    EXPECT_EQ(table.text(row, "word"), t.word);
    EXPECT_EQ(table.text(row, "talker"), t.talker);
    EXPECT_EQ(table.text(row, "response"), expected[t.trial_index]);
    EXPECT_EQ(table.text(row, "refused_entries"), i == 0 ? "zzkq" : "");
    EXPECT_GT(table.number(row, "rt_enter_s"), table.number(row, "rt_first_key_s"));
    EXPECT_EQ(table.text(row, "stimulus_sha256"), sha256_file(study_->clip_of.at({t.word, t.talker})));
    EXPECT_EQ(table.integer(row, "frames_shown"), silent_frames_shown.at(t.trial_index));
    EXPECT_EQ(table.text(row, "software_version"), software_version());
    EXPECT_FALSE(table.text(row, "presented_at_utc").empty());
  }

  // --- the screenshots: legible text where it belongs, the clip centred ---
  const unsigned char bg[3] = {107, 107, 107};
  const Picture resp(dir_ / "response.png");
  ASSERT_EQ(resp.w, 1280);
  ASSERT_EQ(resp.h, 720);
  EXPECT_GT(resp.ink(0.35f, 0.42f, 0.65f, 0.58f, bg), 0.02) << "typed text in the middle";
  EXPECT_GT(resp.ink(0.2f, 0.64f, 0.8f, 0.72f, bg), 0.01) << "refusal message";
  EXPECT_LT(resp.colour(0, 0, 1, 0.6f), 0.001) << "no clip on the response screen";
  const Picture fb(dir_ / "feedback.png");
  EXPECT_GT(fb.colour(0.3f, 0.2f, 0.7f, 0.8f), 0.3) << "the clip, centred";
  EXPECT_LT(fb.colour(0.0f, 0.0f, 0.2f, 1.0f), 0.001) << "nothing of the clip on the far left";
  EXPECT_GT(fb.ink(0.02f, 0.4f, 0.2f, 0.6f, bg), 0.03) << "the written word on the left";
  EXPECT_LT(fb.ink(0.8f, 0.3f, 1.0f, 0.7f, bg), 0.001) << "nothing on the right";

  // VISEMELAB_UPDATE_DOCS=1 refreshes the screenshots in docs/ (docs/formats.md).
  if (const char* u = std::getenv("VISEMELAB_UPDATE_DOCS"); u && std::string(u) == "1") {
    fs::copy_file(dir_ / "response.png", fs::path(VISEMELAB_SOURCE_DIR) / "docs/runner-response.png",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(dir_ / "feedback.png", fs::path(VISEMELAB_SOURCE_DIR) / "docs/runner-feedback.png",
                  fs::copy_options::overwrite_existing);
  }

  // A complete session refuses to run again.
  RunResult again = run_program(study_->run_args("P01", 1), env_, 60);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("participant P01 session 1 is already complete (5 of 5 trials answered); pass --force"),
            std::string::npos)
      << again.output;
}

TEST_F(RunnerWindow, Sigkill_MidTrialAndAfterAcceptedResponse_ResumesWithNothingLostOrDoubled) {
  const std::vector<PlanTrial> trials = study_->loaded.session_trials("P01", 1);
  {  // Run 1: answer trial 1, then kill -9 while trial 2's silent clip plays.
    auto runner = start_runner();
    EventFollower ev(*runner);
    auto kb = start_typing(ev, *runner);
    answer(ev, *kb, 1, trials[0].word);
    ev.wait_for("presentation_start", 30, [](const json& j) { return j["trial_index"] == 2; });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    runner->kill_now(SIGKILL);
    ASSERT_EQ(runner->wait(10), 128 + SIGKILL);
  }
  {  // Run 2: resumes at trial 2; kill -9 right after its response is accepted.
    auto runner = start_runner();
    EventFollower ev(*runner);
    const json start = ev.wait_for("runner_start", 60);
    EXPECT_TRUE(start["resumed"].get<bool>());
    EXPECT_EQ(start["answered"], 1);
    EXPECT_EQ(start["first_trial"], 2);
    auto kbp = typist(ev, *runner);
    Typist& kb = *kbp;
    ev.wait_for("instructions_shown");
    kb.key("space");
    EXPECT_EQ(ev.wait_for("trial_start")["trial_index"], 2);
    answer(ev, kb, 2, "fan");
    runner->kill_now(SIGKILL);
    ASSERT_EQ(runner->wait(10), 128 + SIGKILL);
  }
  {  // Run 3: resumes at trial 3 and completes.
    auto runner = start_runner();
    EventFollower ev(*runner);
    const json start = ev.wait_for("runner_start", 60);
    EXPECT_EQ(start["answered"], 2);
    EXPECT_EQ(start["first_trial"], 3);
    auto kbp = typist(ev, *runner);
    Typist& kb = *kbp;
    ev.wait_for("instructions_shown");
    kb.key("space");
    for (int t = 3; t <= 5; ++t) answer(ev, kb, t, trials[t - 1].word);
    EXPECT_EQ(ev.wait_for("session_end", 60)["status"], "complete");
    ev.wait_for("closing_shown");
    kb.key("Return");
    ASSERT_EQ(runner->wait(30), 0) << stderr_text();
    for (const json& t : ev.of_type("trial_start")) EXPECT_GE(t["trial_index"].get<int>(), 3);
  }

  const TrialStore store = TrialStore::open_read_only(study_->store);
  ASSERT_EQ(store.sessions().size(), 1u) << "resuming must not start a new attempt";
  const SessionInfo info = store.sessions()[0];
  EXPECT_EQ(info.status, "complete");
  EXPECT_EQ(info.answered, 5);
  const auto stored = store.trials(info.id);
  ASSERT_EQ(stored.size(), 5u);
  const std::vector<std::string> want = {trials[0].word, "fan", trials[2].word, trials[3].word, trials[4].word};
  for (std::size_t i = 0; i < stored.size(); ++i) {
    ASSERT_TRUE(stored[i].response.has_value()) << "trial " << i + 1;
    EXPECT_EQ(stored[i].response->response, want[i]) << "trial " << i + 1;
  }
  int starts = 0;
  for (const StoredEvent& e : store.events(info.id)) starts += e.type == "runner_start";
  EXPECT_EQ(starts, 3);

  const fs::path csv = dir_ / "trials.csv";
  RunResult ex = run_program({VISEMELAB_CLI, "export", "--store", study_->store.string(), "-o", csv.string()});
  ASSERT_EQ(ex.exit_code, 0) << ex.output;
  const CsvTable table = read_csv(csv);
  ASSERT_EQ(table.rows.size(), 5u) << "one row per trial: nothing lost, nothing doubled";
  std::set<long long> indices;
  for (const CsvRow& row : table.rows) {
    indices.insert(table.integer(row, "trial_index"));
    EXPECT_EQ(table.text(row, "response"), want[table.integer(row, "trial_index") - 1]);
  }
  EXPECT_EQ(indices, (std::set<long long>{1, 2, 3, 4, 5}));
}

TEST_F(RunnerWindow, PreflightRefusesTamperedOrMissingClipsAndListsEveryProblem) {
  const std::vector<PlanTrial> trials = study_->loaded.session_trials("P01", 1);
  const fs::path tampered = study_->clip_of.at({trials[1].word, trials[1].talker});
  const fs::path missing = study_->clip_of.at({trials[2].word, trials[2].talker});
  const std::string original = [&] {
    std::ifstream in(tampered, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  std::ofstream(tampered, std::ios::app | std::ios::binary) << 'x';
  fs::rename(missing, missing.string() + ".away");

  RunResult r = run_program(study_->run_args("P01", 1, "no-such-audio-device"), env_, 60);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("refusing to start; 3 problem(s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(tampered.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(missing.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("choose one with --audio-device, or pass --no-audio"), std::string::npos) << r.output;
  const auto line = r.output.find("{\"");
  ASSERT_NE(line, std::string::npos) << r.output;
  const json failed = json::parse(r.output.substr(line, r.output.find('\n', line) - line));
  EXPECT_EQ(failed["type"], "preflight_failed");
  EXPECT_EQ(failed["problems"].size(), 3u);
  EXPECT_FALSE(fs::exists(study_->store)) << "nothing may be written when the runner refuses";

  // Restored, the same session starts (here without audio, allowed by --no-audio); Escape
  // then Y ends it cleanly as "paused" (exit 3), resumable.
  std::ofstream(tampered, std::ios::binary | std::ios::trunc) << original;
  fs::rename(missing.string() + ".away", missing);
  auto runner = start_runner("");
  EventFollower ev(*runner);
  const json start = ev.wait_for("runner_start", 60);
  EXPECT_TRUE(start["audio"]["device"].is_null());
  EXPECT_EQ(start["audio"]["disabled_by"], "no_audio");  // the SessionOptions field
  Typist kb(display_->name(), "visemelab run P01 session 1");
  ev.wait_for("instructions_shown");
  kb.key("Escape");
  ev.wait_for("escape_pressed");
  kb.type("n");
  ev.wait_for("end_cancelled");
  kb.key("space");
  ev.wait_for("response_prompt", 30);
  kb.key("Escape");
  ev.wait_for("escape_pressed");
  kb.type("y");
  EXPECT_EQ(ev.wait_for("session_end")["status"], "paused");
  EXPECT_EQ(runner->wait(30), 3) << stderr_text();
  const TrialStore store = TrialStore::open_read_only(study_->store);
  EXPECT_EQ(store.sessions().at(0).status, "paused");
  EXPECT_EQ(store.sessions().at(0).answered, 0);
}


// --- kill -9 after the last answer was committed -----------------------------------------------

/// Where the first run is killed, all after the last response_accepted line.
enum class KillPoint {
  after_last_commit,    ///< at once on the last response_accepted line
  during_feedback,      ///< 300 ms into the last feedback clip
  in_blank,             ///< on the last feedback_end: the inter-trial blank
  before_session_end,   ///< on the last trial_end: only end_session() is left
  on_closing_screen,    ///< after session_end, on the closing screen: the session is complete
};

std::string kill_point_name(const ::testing::TestParamInfo<KillPoint>& info) {
  switch (info.param) {
    case KillPoint::after_last_commit: return "AfterLastCommit";
    case KillPoint::during_feedback: return "DuringLastFeedback";
    case KillPoint::in_blank: return "InTheBlankAfterIt";
    case KillPoint::before_session_end: return "BeforeSessionEnd";
    case KillPoint::on_closing_screen: return "OnTheClosingScreen";
  }
  return "?";
}

/// The reported reproduction: --no-audio, --events, a plan of 1 practice + 2 test trials per
/// session; the first run answers every trial and is killed at the point; the rerun must end
/// the session (or, once it is complete, refuse to run it again) with every answer as typed
/// and none doubled.
class RunnerKilledAfterLastAnswer : public RunnerWindow, public ::testing::WithParamInterface<KillPoint> {
 protected:
  int sessions() const override { return 4; }
};

TEST_P(RunnerKilledAfterLastAnswer, RerunFinishesTheSessionWithEveryAnswerOnce) {
  const KillPoint point = GetParam();
  const std::vector<PlanTrial> trials = study_->loaded.session_trials("P01", 1);
  ASSERT_EQ(trials.size(), 3u);
  const int last = static_cast<int>(trials.size());
  std::vector<json> first_run;
  // before_session_end races the runner's end_session() commit (a few fsyncs): if the runner
  // wins, the store already says complete and the point was not hit, so the run is repeated.
  for (int attempt = 1;; ++attempt) {
    std::filesystem::remove(study_->store);
    auto runner = start_runner("");
    EventFollower ev(*runner);
    auto kb = start_typing(ev, *runner);
    answer(ev, *kb, 1, trials[0].word);
    // Trial 2: Enter on the empty field first; the response time starts with the first letter.
    ev.wait_for("response_prompt", 30, [](const json& j) { return j["trial_index"] == 2; });
    kb->key("Return");
    ev.wait_for("keystroke", 30, [](const json& j) { return j["trial_index"] == 2 && j["key"] == "enter"; });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kb->type(trials[1].word);
    kb->key("Return");
    ev.wait_for("response_accepted", 30, [](const json& j) { return j["trial_index"] == 2; });
    answer(ev, *kb, last, trials[last - 1].word);
    auto of_last = [&](const json& j) { return j["trial_index"] == last; };
    switch (point) {
      case KillPoint::after_last_commit: break;
      case KillPoint::during_feedback:
        ev.wait_for("feedback_start", 30, of_last);
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        break;
      case KillPoint::in_blank: ev.wait_for("feedback_end", 30, of_last); break;
      case KillPoint::before_session_end: ev.wait_for("trial_end", 30, of_last); break;
      case KillPoint::on_closing_screen: ev.wait_for("closing_shown", 30); break;
    }
    runner->kill_now(SIGKILL);
    ASSERT_EQ(runner->wait(10), 128 + SIGKILL) << stderr_text();
    first_run = ev.seen();
    const TrialStore store = TrialStore::open_read_only(study_->store);
    const SessionInfo info = store.sessions().at(0);
    ASSERT_EQ(info.answered, last);
    if (point == KillPoint::on_closing_screen) {
      EXPECT_EQ(info.status, "complete");
      break;
    }
    if (info.status != "complete") break;
    ASSERT_EQ(point, KillPoint::before_session_end) << "killed after session_end at " << kill_point_name({point, 0});
    std::printf("attempt %d: the runner committed session_end before the kill landed; again\n", attempt);
    ASSERT_LT(attempt, 4) << "the kill never landed between trial_end and session_end";
  }
  // Every line the first run printed, but preflight_ok (before the session exists), has a seq.
  for (const json& j : first_run) {
    if (j["type"] != "preflight_ok") {
      EXPECT_TRUE(j.contains("seq")) << j.dump();
    }
  }

  const RunResult rerun = [&] {
    if (point == KillPoint::on_closing_screen) return run_program(study_->run_args("P01", 1, ""), env_, 60);
    auto runner = start_runner("");
    EventFollower ev(*runner);
    const json start = ev.wait_for("runner_start", 60);
    EXPECT_TRUE(start["resumed"].get<bool>());
    EXPECT_EQ(start["answered"], last);
    EXPECT_EQ(start["first_trial"], last + 1);
    auto kb = typist(ev, *runner);
    const json finishing = ev.wait_for("finishing_answered_session");
    EXPECT_EQ(finishing["answered"], last);
    EXPECT_EQ(finishing["previous_status"], "open");
    const json end = ev.wait_for("session_end");
    EXPECT_EQ(end["status"], "complete");
    EXPECT_EQ(end["answered"], last);
    EXPECT_TRUE(end.contains("seq"));
    const json closing = ev.wait_for("closing_shown");
    EXPECT_TRUE(closing["complete"].get<bool>());
    EXPECT_TRUE(closing["already_answered"].get<bool>());
    kb->key("Return");
    EXPECT_EQ(ev.wait_for("closing_done")["reason"], "key enter");
    RunResult r;
    r.exit_code = runner->wait(30).value_or(-1);
    r.output = stderr_text();
    for (const json& j : ev.seen()) {
      EXPECT_NE(j["type"], "instructions_shown") << "nothing is asked again";
      EXPECT_NE(j["type"], "trial_start") << "nothing is asked again";
    }
    return r;
  }();
  if (point == KillPoint::on_closing_screen) {
    EXPECT_EQ(rerun.exit_code, 2) << rerun.output;
    EXPECT_NE(rerun.output.find("already complete"), std::string::npos) << rerun.output;
  } else {
    EXPECT_EQ(rerun.exit_code, 0) << rerun.output;
    EXPECT_NE(rerun.output.find("finished P01 session 1, whose answers were all in the store (3 of 3)"),
              std::string::npos)
        << rerun.output;
  }

  // The store: one attempt, complete, every answer as typed, none doubled.
  const TrialStore store = TrialStore::open_read_only(study_->store);
  ASSERT_EQ(store.sessions().size(), 1u) << "no new attempt";
  const SessionInfo info = store.sessions()[0];
  EXPECT_EQ(info.status, "complete");
  const auto stored = store.trials(info.id);
  ASSERT_EQ(stored.size(), trials.size());
  for (std::size_t i = 0; i < stored.size(); ++i) {
    ASSERT_TRUE(stored[i].response) << "trial " << i + 1;
    EXPECT_EQ(stored[i].response->response, trials[i].word) << "trial " << i + 1;
    ASSERT_TRUE(stored[i].response->presentation);
    EXPECT_EQ(*stored[i].response->presentation, (PresentationSettings{0.3, 0.2, false, 0, 1280, 720}));
  }
  int accepted = 0, ends = 0;
  std::vector<double> keys_of_2;  // rt_s of trial 2's keystrokes: Enter (empty field), letters...
  for (const StoredEvent& e : store.events(info.id)) {
    accepted += e.type == "response_accepted";
    if (e.type == "session_end") {
      ++ends;
      EXPECT_EQ(e.payload["status"], "complete");
    }
    if (e.type == "keystroke" && e.payload["trial_index"] == 2) keys_of_2.push_back(e.payload["rt_s"].get<double>());
  }
  EXPECT_EQ(accepted, last) << "each answer committed once";
  EXPECT_EQ(ends, 1);
  // rt_first_key_s is the first letter's time, not the earlier Enter on the empty field.
  ASSERT_GE(keys_of_2.size(), 3u);
  EXPECT_EQ(*stored[1].response->rt_first_key_s, keys_of_2[1]);
  EXPECT_GT(*stored[1].response->rt_first_key_s, keys_of_2[0] + 0.15);

  const fs::path csv = dir_ / "trials.csv";
  RunResult ex = run_program({VISEMELAB_CLI, "export", "--store", study_->store.string(), "-o", csv.string()});
  ASSERT_EQ(ex.exit_code, 0) << ex.output;
  const CsvTable table = read_csv(csv);
  ASSERT_EQ(table.rows.size(), trials.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    EXPECT_EQ(table.text(table.rows[i], "response"), trials[i].word);
    EXPECT_EQ(table.number(table.rows[i], "ready_cue_s"), 0.3);
    EXPECT_EQ(table.number(table.rows[i], "inter_trial_s"), 0.2);
    EXPECT_EQ(table.integer(table.rows[i], "window_width_px"), 1280);
    EXPECT_EQ(table.integer(table.rows[i], "fullscreen"), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPointAfterTheLastCommit, RunnerKilledAfterLastAnswer,
                         ::testing::Values(KillPoint::after_last_commit, KillPoint::during_feedback,
                                           KillPoint::in_blank, KillPoint::before_session_end,
                                           KillPoint::on_closing_screen),
                         kill_point_name);

}  // namespace
}  // namespace vl::test
