// Four booths on one Xvfb: `visemelab run --stations` coordinating four `visemelab station`
// windows (each its own store and JACK audio), typed at by xdotool with random delays, as
// four participants would. Checked from the events each process printed: one onset for all
// (measured on the synchronised clock, printed), feedback never before the last answer or its
// timeout, and after kill -9 of a station and of the coordinator, nothing lost or doubled.
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "visemelab/common/random.hpp"
#include "visemelab/experiment/trial_store.hpp"
#include "visemelab/test/desktop.hpp"
#include "visemelab/test/process.hpp"
#include "window_study.hpp"

namespace vl::test {
namespace {

using nlohmann::json;
const std::vector<std::string> kBooths = {"P01", "P02", "P03", "P04"};

/// A TCP port on loopback that nothing listens on now.
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    ::close(fd);
    throw std::runtime_error("no free port");
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

/// One booth: its station process, the events it printed (across restarts) and its keyboard.
struct Booth {
  std::string participant;
  std::unique_ptr<Process> process;
  std::unique_ptr<EventFollower> events;
  std::unique_ptr<Typist> keyboard;
  std::vector<json> seen;              ///< every line of earlier runs (killed ones)
  std::map<int, std::string> typed;    ///< trial -> the accepted answer we typed
  int returns_resent = 0;
  std::vector<json> all() const {
    std::vector<json> out = seen;
    if (events) out.insert(out.end(), events->seen().begin(), events->seen().end());
    return out;
  }
};

class Stations : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(std::string("stations_window_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    display_ = std::make_unique<VirtualDisplay>();
    jack_ = std::make_unique<JackDummy>(dir_);
    study_ = std::make_unique<Study>(dir_, /*sessions=*/2, /*participants=*/4);
    env_ = jack_->env();
    env_["DISPLAY"] = display_->name();
    port_ = free_port();
  }

  std::unique_ptr<Process> start_coordinator(const std::string& away, double timeout_s) {
    return std::make_unique<Process>(
        std::vector<std::string>{VISEMELAB_CLI, "run", "--plan", study_->plan.string(), "--session", "1", "--stations",
                                 "P01,P02,P03,P04", "--listen", "127.0.0.1:" + std::to_string(port_),
                                 "--coordinator-state", (dir_ / "group.sqlite").string(), "--answer-timeout-s",
                                 std::to_string(timeout_s), "--away", away, "--events", "-"},
        Env{}, /*capture_stdout=*/true, dir_ / "coordinator.stderr");
  }

  fs::path store(const std::string& p) const { return dir_ / (p + ".sqlite"); }

  /// Starts (or restarts) the booth's station and presses a key on its instruction screen.
  void start_station(Booth& b) {
    if (b.events) b.seen.insert(b.seen.end(), b.events->seen().begin(), b.events->seen().end());
    b.keyboard.reset();
    b.events.reset();
    b.process = std::make_unique<Process>(
        std::vector<std::string>{VISEMELAB_CLI, "station", "--coordinator", "127.0.0.1:" + std::to_string(port_),
                                 "--participant", b.participant, "--plan", study_->plan.string(), "--session", "1",
                                 "--stimuli", study_->sets[0].string() + "," + study_->sets[1].string(), "--store",
                                 store(b.participant).string(), "--window", "640x480", "--events", "-",
                                 "--ready-cue-s", "0.3", "--inter-trial-s", "0.2", "--closing-timeout-s", "1",
                                 "--audio-device", "jack"},
        env_, /*capture_stdout=*/true, dir_ / (b.participant + ".stderr"));
    b.events = std::make_unique<EventFollower>(*b.process);
    b.events->wait_for("runner_start", 60);
    b.keyboard = std::make_unique<Typist>(display_->name(), "visemelab station " + b.participant + " session 1");
    b.events->wait_for("instructions_shown");
    b.keyboard->key("space");
  }

  /// Types the trial's own word (each participant's plan has its own) after a random delay.
  void answer(Booth& b, int k, SeededRandom& random) {
    b.events->wait_for("response_prompt", 60, [k](const json& j) { return j["trial_index"] == k; });
    std::this_thread::sleep_for(std::chrono::milliseconds(random.below(400)));
    const std::string word = study_->loaded.session_trials(b.participant, 1)[static_cast<std::size_t>(k - 1)].word;
    b.keyboard->type(word);
    b.keyboard->key("Return");
    // Now and then a window stops taking xdotool's Return (XSendEvent, time stamp 0) while it
    // still takes letters and BackSpace: GLFW 3.3 drops a key press whose time stamp is not
    // after the last one it saw for that key (its XIM duplicate filter). The keypad's Enter (a
    // key of its own, which the runner takes as Enter) then submits; counted.
    json a;
    for (int attempt = 0;; ++attempt) {
      try {
        a = b.events->wait_for("response_accepted", 5, [k](const json& j) { return j["trial_index"] == k; });
        break;
      } catch (const std::runtime_error&) {
        if (attempt == 2) throw;
        ++b.returns_resent;
        b.keyboard->key("KP_Enter");
      }
    }
    EXPECT_EQ(a["response"], word);
    b.typed[k] = word;
  }

  std::vector<Booth> booths() const {
    std::vector<Booth> out(kBooths.size());
    for (std::size_t i = 0; i < kBooths.size(); ++i) out[i].participant = kBooths[i];
    return out;
  }

  /// Every accepted answer in the booth's store is the one typed, each trial at most once.
  void expect_store_holds(const Booth& b, const std::set<int>& no_response) {
    const TrialStore s = TrialStore::open_read_only(store(b.participant));
    const auto sessions = s.latest_sessions();
    ASSERT_EQ(sessions.size(), 1u) << b.participant;
    EXPECT_EQ(sessions[0].status, "complete") << b.participant;
    for (const StoredTrial& t : s.trials(sessions[0].id)) {
      const int k = t.plan.trial_index;
      if (no_response.count(k)) {
        EXPECT_FALSE(t.response) << b.participant << " trial " << k;
        continue;
      }
      ASSERT_TRUE(t.response) << b.participant << " trial " << k << " lost";
      EXPECT_EQ(t.response->response, b.typed.at(k)) << b.participant << " trial " << k;
    }
    std::map<int, int> accepted;
    for (const StoredEvent& e : s.events(sessions[0].id)) {
      if (e.type == "response_accepted") ++accepted[e.payload["trial_index"].get<int>()];
    }
    for (const auto& [k, n] : accepted) EXPECT_EQ(n, 1) << b.participant << " trial " << k << " doubled";
  }

  /// The station's events of `type` for trial k, with their time on the group clock (the
  /// offset of the last clock_sync before each).
  static std::vector<double> group_times(const Booth& b, const std::string& type, int k, const char* field = "monotonic_s") {
    std::vector<double> out;
    double offset_s = 0;
    for (const json& j : b.all()) {
      if (j["type"] == "clock_sync") offset_s = j["offset_s"].get<double>();
      if (j["type"] == type && j.value("trial_index", 0) == k) out.push_back(j[field].get<double>() + offset_s);
    }
    return out;
  }

  /// Feedback (its start event and its first frame) at every booth after the last commit.
  /// Returns the smallest margin seen, seconds.
  double expect_feedback_after_last_answer(const std::vector<Booth>& bs, int k) {
    double last_s = -1e300;
    for (const Booth& b : bs) {
      for (double t : group_times(b, "response_accepted", k)) last_s = std::max(last_s, t);
      for (double t : group_times(b, "no_response", k)) last_s = std::max(last_s, t);
    }
    double margin_s = 1e300;
    for (const Booth& b : bs) {
      const auto started = group_times(b, "feedback_start", k);
      const auto shown = group_times(b, "feedback_end", k, "first_frame_s");
      EXPECT_FALSE(started.empty()) << b.participant << " showed no feedback for trial " << k;
      for (double t : started) {
        EXPECT_GT(t, last_s) << b.participant << " trial " << k << ": feedback before the last answer";
        margin_s = std::min(margin_s, t - last_s);
      }
      for (double t : shown) EXPECT_GT(t, last_s) << b.participant << " trial " << k;
    }
    return margin_s;
  }

  /// Spread of the silent clip's first frame across the booths for trial k (group clock).
  double onset_spread_s(const std::vector<Booth>& bs, int k) {
    double lo = 1e300, hi = -1e300;
    for (const Booth& b : bs) {
      const auto onsets = group_times(b, "group_onset", k, "onset_group_s");
      EXPECT_FALSE(onsets.empty()) << b.participant << " trial " << k;
      if (onsets.empty()) continue;
      lo = std::min(lo, onsets.back());
      hi = std::max(hi, onsets.back());
    }
    return hi - lo;
  }

  fs::path dir_;
  std::unique_ptr<VirtualDisplay> display_;
  std::unique_ptr<JackDummy> jack_;
  std::unique_ptr<Study> study_;
  Env env_;
  int port_ = 0;
};

TEST_F(Stations, FourBoothsSeeEachTrialTogetherAndFeedbackWaitsForTheLastAnswerOrTheTimeout) {
  std::set<std::string> groups;
  for (const auto& p : kBooths) groups.insert(study_->loaded.group_of(p));
  ASSERT_GT(groups.size(), 1u) << "the four participants belong to different counterbalancing groups";
  auto coordinator = start_coordinator("wait", 4);
  EventFollower cev(*coordinator);
  cev.wait_for("coordinator_start", 30);
  auto bs = booths();
  for (Booth& b : bs) start_station(b);
  const int trials = static_cast<int>(study_->loaded.session_trials("P01", 1).size());
  constexpr int kTimeoutTrial = 3;   // P04 does not answer it
  // Four participants typing at once, each at their own pace.
  std::vector<std::thread> typing;
  for (std::size_t i = 0; i < bs.size(); ++i) {
    typing.emplace_back([&, i] {
      SeededRandom random(11 + i);
      try {
        for (int k = 1; k <= trials; ++k) {
          if (!(k == kTimeoutTrial && bs[i].participant == "P04")) answer(bs[i], k, random);
          bs[i].events->wait_for("feedback_end", 30, [k](const json& j) { return j["trial_index"] == k; });
        }
      } catch (const std::exception& e) {
        ADD_FAILURE() << bs[i].participant << ": " << e.what();
      }
    });
  }
  for (auto& t : typing) t.join();
  ASSERT_FALSE(HasFailure());
  for (Booth& b : bs) {
    b.events->wait_for("closing_done", 30);
    EXPECT_EQ(b.process->wait(30), 0) << b.participant;
  }
  EXPECT_EQ(coordinator->wait(30), 0);

  // The timeout: P04's trial 3 is no response, and every booth's feedback waited for it.
  const auto p04_no = group_times(bs[3], "no_response", kTimeoutTrial);
  ASSERT_EQ(p04_no.size(), 1u);
  double worst_spread_s = 0, min_margin_s = 1e300;
  for (int k = 1; k <= trials; ++k) {
    min_margin_s = std::min(min_margin_s, expect_feedback_after_last_answer(bs, k));
    worst_spread_s = std::max(worst_spread_s, onset_spread_s(bs, k));
  }
  std::printf("stations: onset spread across 4 booths, worst of %d trials: %.2f ms; feedback at least %.0f ms after "
              "the last answer\n", trials, worst_spread_s * 1e3, min_margin_s * 1e3);
  EXPECT_LT(worst_spread_s, 0.020);
  int resent = 0;
  for (const Booth& b : bs) resent += b.returns_resent;
  std::printf("stations: %d Enter resent as KP_Enter\n", resent);
  // Mixed groups: at some trial k the booths showed different talkers, each its own plan's.
  bool talkers_differ = false;
  for (int k = 1; k <= trials; ++k) {
    std::set<std::string> talkers;
    for (const auto& p : kBooths) talkers.insert(study_->loaded.session_trials(p, 1)[static_cast<std::size_t>(k - 1)].talker);
    talkers_differ = talkers_differ || talkers.size() > 1;
  }
  EXPECT_TRUE(talkers_differ);
  for (const Booth& b : bs) {
    expect_store_holds(b, b.participant == "P04" ? std::set<int>{kTimeoutTrial} : std::set<int>{});
    // Each booth showed its own plan's word and talker for trial k (the clip it loaded).
    const auto planned = study_->loaded.session_trials(b.participant, 1);
    int shown = 0;
    for (const json& j : b.all()) {
      if (j["type"] != "trial_start") continue;
      const PlanTrial& t = planned.at(j["trial_index"].get<std::size_t>() - 1);
      EXPECT_EQ(j["talker"], t.talker) << b.participant << " trial " << t.trial_index;
      EXPECT_EQ(j["word"], t.word) << b.participant << " trial " << t.trial_index;
      EXPECT_EQ(j["clip"], study_->clip_of.at({t.word, t.talker}).string());
      ++shown;
    }
    EXPECT_EQ(shown, trials) << b.participant;
  }
  // The coordinator logged each station's clock offset? The stations did, per synchronisation.
  for (const Booth& b : bs) {
    bool synced = false;
    for (const json& j : b.all()) synced = synced || (j["type"] == "clock_sync" && j["rtt_s"].get<double>() < 0.05);
    EXPECT_TRUE(synced) << b.participant;
  }
}

TEST_F(Stations, KillNineOfAStationAndOfTheCoordinatorMidTrialLosesAndDoublesNothing) {
  auto coordinator = start_coordinator("wait", 20);
  auto cev = std::make_unique<EventFollower>(*coordinator);
  cev->wait_for("coordinator_start", 30);
  auto bs = booths();
  for (Booth& b : bs) start_station(b);
  SeededRandom random(5);
  const int trials = static_cast<int>(study_->loaded.session_trials("P01", 1).size());
  for (int k = 1; k <= trials; ++k) {
    if (k == 2) {  // P02 killed while trial 2's silent clip plays; the others answer and wait
      bs[1].events->wait_for("presentation_start", 60, [](const json& j) { return j["trial_index"] == 2; });
      bs[1].process->kill_now(SIGKILL);
      ASSERT_EQ(bs[1].process->wait(10), 128 + SIGKILL);
      for (std::size_t i : {0u, 2u, 3u}) answer(bs[i], k, random);
      cev->wait_for("away_policy", 30, [](const json& j) { return j["station"] == "P02" && j["action"] == "waiting"; });
      start_station(bs[1]);   // resumes at trial 2, the one it had not answered
      answer(bs[1], k, random);
    } else if (k == 3) {  // the coordinator killed while trial 3's silent clip plays at every booth
      bs[0].events->wait_for("presentation_start", 60, [](const json& j) { return j["trial_index"] == 3; });
      coordinator->kill_now(SIGKILL);
      ASSERT_EQ(coordinator->wait(10), 128 + SIGKILL);
      for (std::size_t i : {2u, 0u, 3u, 1u}) answer(bs[i], k, random);   // committed at each booth meanwhile
      coordinator = start_coordinator("wait", 20);
      cev = std::make_unique<EventFollower>(*coordinator);
      const json again = cev->wait_for("coordinator_start", 30);
      EXPECT_TRUE(again["resumed"].get<bool>());
    } else {
      for (std::size_t i = 0; i < bs.size(); ++i) answer(bs[i], k, random);
    }
    for (Booth& b : bs) b.events->wait_for("feedback_end", 60, [k](const json& j) { return j["trial_index"] == k; });
    expect_feedback_after_last_answer(bs, k);
  }
  for (Booth& b : bs) {
    b.events->wait_for("closing_done", 30);
    EXPECT_EQ(b.process->wait(30), 0) << b.participant;
  }
  EXPECT_EQ(coordinator->wait(30), 0);
  for (const Booth& b : bs) expect_store_holds(b, {});
  int resent = 0;
  for (const Booth& b : bs) resent += b.returns_resent;
  std::printf("stations: kill -9 of P02 during a silent clip and of the coordinator during another: every answer "
              "kept once (%d Enter resent as KP_Enter)\n", resent);
  // The restarted P02 asked nothing twice: its first run answered trial 1 only.
  int p02_prompts_1 = 0;
  for (const json& j : bs[1].all()) p02_prompts_1 += j["type"] == "response_prompt" && j["trial_index"] == 1;
  EXPECT_EQ(p02_prompts_1, 1);
}

}  // namespace
}  // namespace vl::test
