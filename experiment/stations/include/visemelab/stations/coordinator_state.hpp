// The coordinator's durable session state: one SQLite file (docs/formats.md §12, "Coordinator
// state"), written like the trial store (rollback journal, synchronous=FULL, one committed
// transaction per change), so a coordinator killed at any moment and started again with the
// same file resumes the group where it was.
//
// It keeps which trials each station has settled and how ("answered", "timeout", "absent"),
// which trials' feedback the group has released, and the coordinator's events. The stations'
// own stores stay the authority for answers: a station's hello can upgrade a trial the
// coordinator recorded as "absent" to "answered" (an answer committed just before the station
// was cut off is never lost), never the other way.
//   auto state = vl::stations::CoordinatorState::open("group.sqlite", spec);  // InputError if another group's
//   state.settle("P02", 4, "answered");   state.release(4);
//   state.log_event("feedback_release", {{"trial_index", 4}});
#pragma once
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

struct sqlite3;

namespace vl::stations {

/// What identifies a group session; a state file refuses another.
struct GroupSpec {
  std::string plan_sha256;
  int session = 0;
  std::vector<std::string> stations;   ///< participants, in the order given
  int trials = 0;
  std::string away_policy;             ///< "wait" or "go-on"
  double answer_timeout_s = 0;
};

class CoordinatorState {
 public:
  /// Opens or creates the file. Throws InputError naming the file if it holds another group
  /// session (plan, session, stations or trial count differ) or is not a coordinator state.
  static CoordinatorState open(const std::filesystem::path& path, const GroupSpec& spec);
  ~CoordinatorState();
  CoordinatorState(CoordinatorState&&) noexcept;
  CoordinatorState& operator=(CoordinatorState&&) = delete;
  CoordinatorState(const CoordinatorState&) = delete;

  /// station -> trial_index -> outcome.
  const std::map<std::string, std::map<int, std::string>>& settled() const { return settled_; }
  /// Records the outcome unless one is there; "answered" replaces "absent" or "timeout".
  /// Returns true if something changed (committed before returning).
  bool settle(const std::string& station, int trial_index, const std::string& outcome);
  const std::set<int>& released() const { return released_; }
  void release(int trial_index);
  bool finished() const { return finished_; }
  void finish();
  /// How many times a coordinator opened this file before this one (0 for a new file).
  int previous_opens() const { return previous_opens_; }
  /// Appends an event and commits it; returns the line printed for it
  /// {"seq","type","monotonic_s","utc", ...payload}.
  nlohmann::json log_event(std::string_view type, const nlohmann::json& payload);

 private:
  explicit CoordinatorState(sqlite3* db) : db_(db) {}
  sqlite3* db_ = nullptr;
  std::map<std::string, std::map<int, std::string>> settled_;
  std::set<int> released_;
  bool finished_ = false;
  int previous_opens_ = 0;
};

}  // namespace vl::stations
