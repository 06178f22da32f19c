#include "visemelab/stations/coordinator_state.hpp"

#include <sqlite3.h>

#include <utility>

#include "sqlite_util.hpp"
#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"

namespace vl::stations {
namespace {

using detail::Stmt;
using detail::Transaction;

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS group_session (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  format TEXT NOT NULL, spec TEXT NOT NULL, opens INTEGER NOT NULL, finished INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS settled (
  station TEXT NOT NULL, trial_index INTEGER NOT NULL, outcome TEXT NOT NULL, utc TEXT NOT NULL,
  PRIMARY KEY (station, trial_index));
CREATE TABLE IF NOT EXISTS released (trial_index INTEGER PRIMARY KEY, utc TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS events (
  seq INTEGER PRIMARY KEY AUTOINCREMENT, type TEXT NOT NULL, monotonic_s REAL NOT NULL, utc TEXT NOT NULL,
  payload TEXT NOT NULL);
)sql";

constexpr const char* kFormat = "visemelab.coordinator-state.v1";

/// The identity compared on reopening (the policy and timeout may change between sittings).
nlohmann::json identity(const GroupSpec& s) {
  return {{"plan_sha256", s.plan_sha256}, {"session", s.session}, {"stations", s.stations}, {"trials", s.trials}};
}

}  // namespace

CoordinatorState CoordinatorState::open(const std::filesystem::path& path, const GroupSpec& spec) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw InputError(path.string(), "cannot open the coordinator state: " + msg);
  }
  CoordinatorState state(db);
  bool foreign = false;
  try {
    // Another kind of SQLite file (a trial store, say) is refused before anything is written to it.
    Stmt tables(db, "SELECT name FROM sqlite_master WHERE type = 'table'");
    bool any = false, ours = false;
    while (tables.step()) {
      any = true;
      ours = ours || tables.text(0) == "group_session";
    }
    foreign = any && !ours;
  } catch (const std::exception& e) {
    throw InputError(path.string(), std::string("not a coordinator state file: ") + e.what());
  }
  if (foreign) throw InputError(path.string(), "not a coordinator state file (it has no group_session table)");
  try {
    detail::exec(db, "PRAGMA journal_mode=DELETE");
    detail::exec(db, "PRAGMA synchronous=FULL");
    detail::exec(db, kSchema);
  } catch (const std::exception& e) {
    throw InputError(path.string(), std::string("not a coordinator state file: ") + e.what());
  }
  Transaction tx(db);
  Stmt q(db, "SELECT format, spec, opens, finished FROM group_session WHERE id = 1");
  if (q.step()) {
    if (q.text(0) != kFormat) throw InputError(path.string(), "format '" + q.text(0) + "' is not " + kFormat);
    const nlohmann::json stored = nlohmann::json::parse(q.text(1));
    if (stored != identity(spec)) {
      throw InputError(path.string(), "holds another group session (" + stored.dump() + "), not " + identity(spec).dump());
    }
    state.previous_opens_ = q.integer(2);
    state.finished_ = q.integer(3) != 0;
    Stmt(db, "UPDATE group_session SET opens = opens + 1 WHERE id = 1").step();
  } else {
    Stmt ins(db, "INSERT INTO group_session (id, format, spec, opens, finished) VALUES (1, ?, ?, 1, 0)");
    ins.bind(1, kFormat).bind(2, identity(spec).dump()).step();
  }
  Stmt s(db, "SELECT station, trial_index, outcome FROM settled");
  while (s.step()) state.settled_[s.text(0)][s.integer(1)] = s.text(2);
  Stmt r(db, "SELECT trial_index FROM released");
  while (r.step()) state.released_.insert(r.integer(0));
  tx.commit();
  return state;
}

CoordinatorState::~CoordinatorState() { sqlite3_close(db_); }
CoordinatorState::CoordinatorState(CoordinatorState&& o) noexcept
    : db_(std::exchange(o.db_, nullptr)),
      settled_(std::move(o.settled_)),
      released_(std::move(o.released_)),
      finished_(o.finished_),
      previous_opens_(o.previous_opens_) {}

bool CoordinatorState::settle(const std::string& station, int trial_index, const std::string& outcome) {
  auto& mine = settled_[station];
  const auto it = mine.find(trial_index);
  if (it != mine.end() && (it->second == outcome || outcome != "answered")) return false;
  Transaction tx(db_);
  Stmt up(db_, "INSERT OR REPLACE INTO settled (station, trial_index, outcome, utc) VALUES (?, ?, ?, ?)");
  up.bind(1, station).bind(2, trial_index).bind(3, outcome).bind(4, utc_now_iso8601()).step();
  tx.commit();
  mine[trial_index] = outcome;
  return true;
}

void CoordinatorState::release(int trial_index) {
  if (released_.count(trial_index)) return;
  Transaction tx(db_);
  Stmt(db_, "INSERT INTO released (trial_index, utc) VALUES (?, ?)").bind(1, trial_index).bind(2, utc_now_iso8601()).step();
  tx.commit();
  released_.insert(trial_index);
}

void CoordinatorState::finish() {
  if (finished_) return;
  Transaction tx(db_);
  Stmt(db_, "UPDATE group_session SET finished = 1 WHERE id = 1").step();
  tx.commit();
  finished_ = true;
}

nlohmann::json CoordinatorState::log_event(std::string_view type, const nlohmann::json& payload) {
  const double t = monotonic_now_s();
  const std::string utc = utc_now_iso8601();
  Transaction tx(db_);
  Stmt ins(db_, "INSERT INTO events (type, monotonic_s, utc, payload) VALUES (?, ?, ?, ?)");
  ins.bind(1, type).bind(2, t).bind(3, utc).bind(4, payload.dump()).step();
  const std::int64_t seq = sqlite3_last_insert_rowid(db_);
  tx.commit();
  nlohmann::json line = {{"seq", seq}, {"type", type}, {"monotonic_s", t}, {"utc", utc}};
  for (const auto& [k, v] : payload.items()) line[k] = v;
  return line;
}

}  // namespace vl::stations
