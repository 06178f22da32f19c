// EventLog (event_log.hpp): events deferred to the background writer while the main thread emits
// others are all stored once, in the order they were given, with increasing seq, and printed as
// the same lines; drain() leaves nothing queued. ThreadSanitizer runs this case (the writer
// against the main thread) without building the whole command line (scripts/sanitize.sh).
#include "visemelab/runner/event_log.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "visemelab/common/clock.hpp"
#include "visemelab/experiment/trial_store.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::runner {
namespace {

TEST(RunnerEventLog, DeferredAndDirectEventsAreStoredOnceInOrder) {
  const test::TempDir dir("event_log");
  TrialStore store = TrialStore::open(dir / "s.sqlite");
  SessionSpec spec;
  spec.plan_path = "PLAN";
  spec.plan_sha256 = std::string(64, 'a');
  spec.participant = "P01";
  spec.group = "A";
  spec.session = 1;
  spec.software_version = "test-1";
  const SessionId id = store.begin_session(spec, {{"P01", "A", 1, 1, false, "bat", "natural"}}).id;
  std::ostringstream out;
  {
    EventLog log(&out);
    log.attach(store, id);
    // Keystrokes go to the writer thread; every tenth event is written directly, which first
    // drains the queue (so the store is never used from two threads at once).
    for (int i = 0; i < 300; ++i) {
      if (i % 10 == 9) log.emit("direct", {{"i", i}});
      else log.emit_deferred("keystroke", {{"i", i}}, monotonic_now());
    }
    log.drain();
  }
  const std::vector<StoredEvent> events = store.events(id);
  std::vector<int> order;
  std::int64_t last_seq = -1;
  for (const StoredEvent& e : events) {
    if (e.type != "keystroke" && e.type != "direct") continue;
    order.push_back(e.payload["i"].get<int>());
    EXPECT_GT(e.seq, last_seq);
    last_seq = e.seq;
  }
  ASSERT_EQ(order.size(), 300u);
  for (int i = 0; i < 300; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
  // The printed lines are the stored events, in the same order.
  std::istringstream lines(out.str());
  int printed = 0;
  for (std::string l; std::getline(lines, l);) {
    const nlohmann::json j = nlohmann::json::parse(l);
    if (j["type"] == "keystroke" || j["type"] == "direct") {
      EXPECT_EQ(j["i"].get<int>(), printed++);
    }
  }
  EXPECT_EQ(printed, 300);
}

}  // namespace
}  // namespace vl::runner
