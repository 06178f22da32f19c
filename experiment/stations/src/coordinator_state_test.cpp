#include "visemelab/stations/coordinator_state.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "visemelab/common/error.hpp"
#include "visemelab/experiment/trial_store.hpp"
#include "visemelab/test/process.hpp"

namespace vl::stations {
namespace {

namespace fs = std::filesystem;

GroupSpec spec() { return {"abc", 1, {"P01", "P02"}, 5, "wait", 30}; }

std::string refusal(const fs::path& p, const GroupSpec& s) {
  try {
    CoordinatorState::open(p, s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "opened";
}

TEST(CoordinatorState, KeepsWhatWasSettledAndReleasedAcrossReopening) {
  const fs::path dir = test::fresh_dir("coordinator_state_keeps");
  const fs::path file = dir / "group.sqlite";
  {
    auto state = CoordinatorState::open(file, spec());
    EXPECT_EQ(state.previous_opens(), 0);
    EXPECT_TRUE(state.settle("P01", 1, "answered"));
    EXPECT_TRUE(state.settle("P02", 1, "absent"));
    EXPECT_FALSE(state.settle("P02", 1, "timeout")) << "only an answer replaces an outcome";
    state.release(1);
    const auto line = state.log_event("feedback_release", {{"trial_index", 1}});
    EXPECT_EQ(line["type"], "feedback_release");
    EXPECT_EQ(line["trial_index"], 1);
  }
  auto again = CoordinatorState::open(file, spec());
  EXPECT_EQ(again.previous_opens(), 1);
  EXPECT_EQ(again.settled().at("P01").at(1), "answered");
  EXPECT_EQ(again.settled().at("P02").at(1), "absent");
  EXPECT_TRUE(again.settle("P02", 1, "answered")) << "a station's store upgrades absent to answered";
  EXPECT_EQ(again.settled().at("P02").at(1), "answered");
  EXPECT_EQ(again.released(), std::set<int>{1});
  EXPECT_FALSE(again.finished());
  again.finish();
  EXPECT_TRUE(CoordinatorState::open(file, spec()).finished());
}

TEST(CoordinatorState, RefusesAnotherGroupsFileATrialStoreAndATextFile) {
  const fs::path dir = test::fresh_dir("coordinator_state_refuses");
  CoordinatorState::open(dir / "group.sqlite", spec());
  GroupSpec other = spec();
  other.stations = {"P01", "P03"};
  EXPECT_NE(refusal(dir / "group.sqlite", other).find("holds another group session"), std::string::npos);

  { TrialStore store = TrialStore::open(dir / "P01.sqlite"); }
  const auto size_before = fs::file_size(dir / "P01.sqlite");
  EXPECT_NE(refusal(dir / "P01.sqlite", spec()).find("not a coordinator state file"), std::string::npos);
  EXPECT_EQ(fs::file_size(dir / "P01.sqlite"), size_before) << "nothing written into the trial store";

  std::ofstream(dir / "notes.txt") << "not a database, but long enough to have a header of sorts\n";
  EXPECT_NE(refusal(dir / "notes.txt", spec()).find("not a coordinator state file"), std::string::npos);
}

}  // namespace
}  // namespace vl::stations
