// The protocol end to end without windows: a real Coordinator on loopback TCP and fake
// stations (threads with real StationLinks) that "answer" after random delays, as fast as
// the schedule allows.
#include "visemelab/stations/coordinator.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "visemelab/common/random.hpp"
#include "visemelab/experiment/plan.hpp"
#include "visemelab/stations/station_link.hpp"
#include "visemelab/test/process.hpp"

namespace vl::stations {
namespace {

namespace fs = std::filesystem;
using Kind = runner::GroupDirective::Kind;
using Phase = runner::GroupStatus::Phase;

void write_list(const fs::path& p, const std::vector<std::string>& words) {
  std::ofstream out(p);
  for (const auto& w : words) out << w << "\n";
}

/// A 4-participant plan (groups A-D with two talkers... as make_plan assigns them) whose
/// session 1 has 1 practice + 4 test trials.
fs::path make_test_plan(const fs::path& dir) {
  write_list(dir / "test.txt", {"bin", "fan", "sue", "tie", "go", "pea", "bat", "dog"});
  write_list(dir / "practice.txt", {"cat"});
  PlanOptions o;
  o.words = dir / "test.txt";
  o.practice = dir / "practice.txt";
  o.talkers = {"natural", "synthetic"};
  o.participants = 4;
  o.seed = 3;
  o.sessions = 4;
  o.practice_per_session = 1;
  make_plan(o).write(dir / "PLAN");
  return dir / "PLAN";
}

/// What a fake station saw, on the group clock.
struct Seen {
  std::map<int, double> start_s, commit_s, feedback_s;
  std::map<int, std::string> outcome;
  int prepared_settled = 0;   ///< asked to prepare a trial it had settled (must stay 0)
  int feedbacks_twice = 0;
};

/// Follows the directives like a session would, "answering" each trial after a random delay
/// (or never, for trials in `silent`: it reports a timeout after `timeout_s`). Stops when
/// finished or when `stop_after` trials are committed (then it vanishes, as if killed).
void fake_station(const std::string& endpoint, const runner::GroupJoin& who, Seen& seen, std::mutex& mu,
                  std::uint64_t seed, int stop_after = 1000, std::set<int> silent = {}) {
  StationLink link({.endpoint = endpoint, .participant = who.participant});
  link.join(who);
  link.report(runner::group_status(Phase::idle));
  SeededRandom random(seed);
  std::set<int> settled;
  for (const auto& s : who.settled) settled.insert(s.trial_index);
  int committed = 0;
  const TimePoint give_up = after_seconds(monotonic_now(), 60);
  auto await = [&](auto done) {
    while (monotonic_now() < give_up) {
      const runner::GroupDirective d = link.directive();
      if (done(d)) return d;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    throw std::runtime_error(who.participant + ": no directive came");
  };
  while (true) {
    const auto d = await([](const runner::GroupDirective& g) { return g.kind == Kind::prepare || g.kind == Kind::finished; });
    for (int k : d.absent) settled.insert(k);
    if (d.kind == Kind::finished) {
      link.report(runner::group_status(Phase::finished));
      return;
    }
    const int k = d.trial_index;
    if (settled.count(k)) {
      std::lock_guard lock(mu);
      ++seen.prepared_settled;
      return;
    }
    link.report(runner::group_status(Phase::ready, k));
    const auto s = await([k](const runner::GroupDirective& g) {
      return g.kind != Kind::connecting && !(g.kind == Kind::prepare && g.trial_index == k);
    });
    if (s.kind != Kind::start || s.trial_index != k) continue;
    link.report(runner::group_status(Phase::answering, k));
    sleep_until(s.at);
    std::string outcome = "answered";
    if (silent.count(k)) {
      outcome = "timeout";
      sleep_until(after_seconds(s.at, s.answer_timeout_s));
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(random.below(60000)));
    }
    const double commit_s = link.group_clock_s(monotonic_now());
    settled.insert(k);
    {
      std::lock_guard lock(mu);
      seen.start_s[k] = link.group_clock_s(s.at);
      seen.commit_s[k] = commit_s;
      seen.outcome[k] = outcome;
    }
    if (++committed > stop_after) return;  // "killed" after committing, before telling anyone
    link.report(runner::group_status(Phase::committed, k, outcome));
    const auto f = await([k](const runner::GroupDirective& g) {
      return g.kind != Kind::connecting && g.kind != Kind::wait && !((g.kind == Kind::start || g.kind == Kind::prepare) && g.trial_index == k);
    });
    if (f.kind == Kind::feedback && f.trial_index == k) {
      std::lock_guard lock(mu);
      if (seen.feedback_s.count(k)) ++seen.feedbacks_twice;
      seen.feedback_s[k] = link.group_clock_s(f.at);
    }
    link.report(runner::group_status(Phase::idle, k));
  }
}

class GroupProtocol : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_dir(std::string("stations_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    plan_path_ = make_test_plan(dir_);
    plan_ = Plan::load(plan_path_);
  }
  CoordinatorOptions options(const std::vector<std::string>& stations, AwayPolicy away = AwayPolicy::wait) const {
    CoordinatorOptions o;
    o.plan = plan_path_;
    o.session = 1;
    o.stations = stations;
    o.endpoint = "tcp://127.0.0.1:*";
    o.state = dir_ / "group.sqlite";
    o.events = (dir_ / "coordinator.jsonl").string();
    o.schedule.away = away;
    o.schedule.answer_timeout_s = 1;
    o.schedule.start_lead_s = 0.3;
    o.schedule.feedback_lead_s = 0.1;
    o.schedule.away_after_s = 0.5;
    return o;
  }
  runner::GroupJoin who(const std::string& p, std::vector<runner::SettledTrial> settled = {}) const {
    return {p, plan_.group_of(p), 1, plan_.sha256(), static_cast<int>(plan_.session_trials(p, 1).size()), settled};
  }
  std::vector<nlohmann::json> events(const std::string& type) const {
    std::vector<nlohmann::json> out;
    std::ifstream in(dir_ / "coordinator.jsonl");
    for (std::string line; std::getline(in, line);) {
      auto j = nlohmann::json::parse(line);
      if (j["type"] == type) out.push_back(j);
    }
    return out;
  }
  fs::path dir_, plan_path_;
  Plan plan_;
};

TEST_F(GroupProtocol, FourStationsStartTogetherAndFeedbackWaitsForTheLastAnswerOrItsTimeout) {
  const std::vector<std::string> names = {"P01", "P02", "P03", "P04"};
  std::set<std::string> groups;
  for (const auto& p : names) groups.insert(plan_.group_of(p));
  EXPECT_GT(groups.size(), 1u) << "the four belong to different counterbalancing groups";
  Coordinator c(options(names));
  std::atomic<bool> stop{false};
  bool over = false;
  std::thread coordinator([&] { over = c.run(stop); });
  std::mutex mu;
  std::map<std::string, Seen> seen;
  std::vector<std::thread> stations;
  for (std::size_t i = 0; i < names.size(); ++i) {
    // P03 never answers trial 2: its timeout is its commit.
    std::set<int> silent = names[i] == "P03" ? std::set<int>{2} : std::set<int>{};
    stations.emplace_back(fake_station, c.endpoint(), who(names[i]), std::ref(seen[names[i]]), std::ref(mu), i + 1,
                          1000, silent);
  }
  for (auto& t : stations) t.join();
  coordinator.join();
  ASSERT_TRUE(over);
  const int trials = static_cast<int>(plan_.session_trials("P01", 1).size());
  for (int k = 1; k <= trials; ++k) {
    double last_commit_s = 0;
    for (const auto& p : names) {
      ASSERT_TRUE(seen[p].commit_s.count(k)) << p << " trial " << k;
      last_commit_s = std::max(last_commit_s, seen[p].commit_s[k]);
      EXPECT_NEAR(seen[p].start_s[k], seen["P01"].start_s[k], 1e-6) << "one start time for all, trial " << k;
    }
    for (const auto& p : names) {
      ASSERT_TRUE(seen[p].feedback_s.count(k)) << p << " trial " << k;
      EXPECT_GT(seen[p].feedback_s[k], last_commit_s) << p << " feedback before the last answer, trial " << k;
      EXPECT_NEAR(seen[p].feedback_s[k], seen["P01"].feedback_s[k], 1e-6) << "one feedback time for all, trial " << k;
    }
  }
  EXPECT_EQ(seen["P03"].outcome[2], "timeout");
  // The timed-out trial's feedback came after the timeout (1 s after the start).
  EXPECT_GT(seen["P01"].feedback_s[2], seen["P01"].start_s[2] + 1.0);
  for (const auto& p : names) {
    EXPECT_EQ(seen[p].prepared_settled, 0);
    EXPECT_EQ(seen[p].feedbacks_twice, 0);
  }
  EXPECT_EQ(static_cast<int>(events("feedback_release").size()), trials);
  EXPECT_EQ(events("group_finished").size(), 1u);
}

TEST_F(GroupProtocol, GoOnRecordsAnAwayStationAbsentAndItRejoinsWithItsAnswersKept) {
  const std::vector<std::string> names = {"P01", "P02"};
  Coordinator c(options(names, AwayPolicy::go_on));
  std::atomic<bool> stop{false};
  bool over = false;
  std::thread coordinator([&] { over = c.run(stop); });
  std::mutex mu;
  Seen a, b1, b2;
  std::thread sa(fake_station, c.endpoint(), who("P01"), std::ref(a), std::ref(mu), 1, 1000, std::set<int>{});
  // P02 commits trials 1 and 2, "dies" before telling the coordinator about 2 ...
  fake_station(c.endpoint(), who("P02"), b1, mu, 2, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));   // ... the group goes on without it ...
  // ... and comes back with its store: trials 1 and 2 answered.
  fake_station(c.endpoint(), who("P02", {{1, "answered"}, {2, "answered"}}), b2, mu, 3);
  sa.join();
  coordinator.join();
  ASSERT_TRUE(over);
  EXPECT_EQ(b2.prepared_settled, 0);
  const auto policy = events("away_policy");
  ASSERT_FALSE(policy.empty()) << "the group went on without P02";
  EXPECT_EQ(policy[0]["action"], "absent");
  EXPECT_EQ(policy[0]["station"], "P02");
  EXPECT_EQ(policy[0]["trial_index"], 2);
  EXPECT_TRUE(b1.commit_s.count(2));
  // Trial 2's answer, committed before the cut, upgraded the coordinator's "absent".
  const auto settled = events("station_settled");
  bool upgraded = false;
  for (const auto& e : settled) upgraded = upgraded || (e["trial_index"] == 2 && e["outcome"] == "answered");
  EXPECT_TRUE(upgraded);
  // No trial answered twice, and P01 answered every one.
  const int trials = static_cast<int>(plan_.session_trials("P01", 1).size());
  EXPECT_EQ(static_cast<int>(a.commit_s.size()), trials);
  for (int k = 1; k <= trials; ++k) {
    EXPECT_FALSE(b1.commit_s.count(k) && b2.commit_s.count(k)) << "trial " << k << " answered twice";
  }
}

TEST_F(GroupProtocol, ARestartedCoordinatorResumesTheGroupWithNothingLostOrDoubled) {
  const std::vector<std::string> names = {"P01", "P02", "P03"};
  std::string endpoint;
  std::mutex mu;
  std::map<std::string, Seen> seen;
  std::vector<std::thread> stations;
  {
    Coordinator first(options(names));
    endpoint = first.endpoint();
    std::atomic<bool> stop{false};
    std::thread run([&] { first.run(stop); });
    for (std::size_t i = 0; i < names.size(); ++i)
      stations.emplace_back(fake_station, endpoint, who(names[i]), std::ref(seen[names[i]]), std::ref(mu), i + 7, 1000,
                            std::set<int>{});
    // Stop it in the middle of the session, whatever it was doing.
    while (true) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      std::lock_guard lock(mu);
      if (seen["P01"].commit_s.size() >= 2) break;
    }
    stop = true;
    run.join();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  CoordinatorOptions again = options(names);   // the same state file, the same port
  again.endpoint = endpoint;
  Coordinator second(again);
  ASSERT_EQ(second.endpoint(), endpoint);
  std::atomic<bool> stop{false};
  bool over = false;
  std::thread run([&] { over = second.run(stop); });
  for (auto& t : stations) t.join();
  run.join();
  ASSERT_TRUE(over);
  const int trials = static_cast<int>(plan_.session_trials("P01", 1).size());
  for (const auto& p : names) {
    EXPECT_EQ(static_cast<int>(seen[p].commit_s.size()), trials) << p;
    EXPECT_EQ(seen[p].prepared_settled, 0) << p;
    EXPECT_EQ(seen[p].feedbacks_twice, 0) << p;
  }
  const auto starts = events("coordinator_start");
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_FALSE(starts[0]["resumed"].get<bool>());
  EXPECT_TRUE(starts[1]["resumed"].get<bool>());
}

}  // namespace
}  // namespace vl::stations
