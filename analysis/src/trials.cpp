#include "visemelab/analysis/trials.hpp"

#include <map>
#include <set>

#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl {

const std::vector<std::string>& required_trial_columns() {
  static const std::vector<std::string> columns{"participant", "session", "practice", "word",
                                                "talker", "response", "parameter_set_sha256",
                                                "simulated"};
  return columns;
}

namespace {

bool parse_flag(const CsvTable& table, const CsvRow& row, const std::string& column) {
  const std::string& v = table.text(row, column);
  if (v == "1") return true;
  if (v == "0") return false;
  throw InputError(SourceLocation{table.source, row.line},
                   "column '" + column + "': '" + v + "' must be 1 or 0");
}

}  // namespace

TrialLog load_trials(const std::vector<std::filesystem::path>& paths) {
  TrialLog log;
  for (const auto& path : paths) {
    CsvTable table = read_csv(path);
    table.require_columns(required_trial_columns());
    const bool has_group = table.column("group").has_value();
    log.inputs.push_back({path, sha256_file(path)});
    for (const auto& row : table.rows) {
      Trial t;
      t.source = table.source;
      t.line = row.line;
      t.participant = table.text(row, "participant");
      t.group = has_group ? table.text(row, "group") : std::string{};
      t.session = table.text(row, "session");
      t.practice = parse_flag(table, row, "practice");
      t.word = table.text(row, "word");
      t.talker = table.text(row, "talker");
      t.response = table.text(row, "response");
      t.parameter_set_sha256 = table.text(row, "parameter_set_sha256");
      t.simulated = parse_flag(table, row, "simulated");
      if (t.talker.empty())
        throw InputError(SourceLocation{t.source, t.line}, "column 'talker': empty");
      if (t.participant.empty())
        throw InputError(SourceLocation{t.source, t.line}, "column 'participant': empty");
      log.trials.push_back(std::move(t));
    }
  }
  return log;
}

void check_poolable(const TrialLog& log, bool allow_mixed) {
  if (allow_mixed) return;
  std::map<std::string, std::map<std::string, const Trial*>> sets_by_talker;  // first row per hash
  const Trial* first_simulated = nullptr;
  const Trial* first_real = nullptr;
  std::size_t n_simulated = 0, n_real = 0;
  for (const Trial& t : log.trials) {
    if (t.practice) continue;
    sets_by_talker[t.talker].emplace(t.parameter_set_sha256, &t);
    if (t.simulated) {
      ++n_simulated;
      if (!first_simulated) first_simulated = &t;
    } else {
      ++n_real;
      if (!first_real) first_real = &t;
    }
  }
  for (const auto& [talker, sets] : sets_by_talker) {
    if (sets.size() < 2) continue;
    std::string list;
    for (const auto& [hash, first] : sets)
      list += std::string(list.empty() ? "" : ", ") + (hash.empty() ? "(none: natural video)" : hash) +
              " (first at " + first->source + ":" + std::to_string(first->line) + ")";
    throw OptionError("allow_mixed", "is off and talker '" + talker + "' has test trials from " +
                                         std::to_string(sets.size()) + " parameter sets: " + list +
                                         "; analyse them separately, or turn it on to pool them");
  }
  if (first_simulated && first_real)
    throw OptionError("allow_mixed", "is off and simulated and real trials are mixed (" +
                                         std::to_string(n_simulated) +
                         " simulated, first at " + first_simulated->source + ":" +
                         std::to_string(first_simulated->line) + "; " + std::to_string(n_real) +
                         " real, first at " + first_real->source + ":" +
                         std::to_string(first_real->line) + "); turn it on to pool them");
}

}  // namespace vl
