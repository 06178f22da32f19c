#include "visemelab/experiment/trials_csv.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"

namespace vl {
namespace {

std::string opt_number(const std::optional<double>& v) { return v ? format_number(*v) : std::string(); }
std::string opt_int(const std::optional<int>& v) { return v ? std::to_string(*v) : std::string(); }

std::vector<std::string> split_entries(const std::string& s) {
  std::vector<std::string> out;
  if (s.empty()) return out;
  std::size_t start = 0;
  for (std::size_t bar; (bar = s.find('|', start)) != std::string::npos; start = bar + 1)
    out.push_back(s.substr(start, bar - start));
  out.push_back(s.substr(start));
  return out;
}

}  // namespace

const std::vector<std::string>& trials_csv_columns() {
  static const std::vector<std::string> kColumns = [] {
    std::vector<std::string> c = trials_csv_columns_v1();
    c.insert(c.end(), {"ready_cue_s", "inter_trial_s", "fullscreen", "monitor", "window_width_px", "window_height_px",
                       "lexicon_sha256"});
    return c;
  }();
  return kColumns;
}

const std::vector<std::string>& trials_csv_columns_v1() {
  static const std::vector<std::string> kColumns = {
      "participant",     "group",          "session",          "trial_index",     "practice",
      "word",            "talker",         "response",         "refused_entries", "rt_first_key_s",
      "rt_enter_s",      "presented_at_utc", "stimulus_sha256", "parameter_set_sha256",
      "frames_shown",    "frames_dropped", "software_version", "simulated"};
  return kColumns;
}

std::string trials_csv_text(const std::vector<StoredTrial>& rows) {
  std::ostringstream out;
  CsvWriter w(out);
  w.row(trials_csv_columns());
  for (const auto& t : rows) {
    std::vector<std::string> f = {t.plan.participant, t.plan.group, std::to_string(t.plan.session),
                                  std::to_string(t.plan.trial_index), t.plan.practice ? "1" : "0",
                                  t.plan.word, t.plan.talker};
    if (t.response) {
      const TrialResponse& r = *t.response;
      std::string refused;
      for (const auto& e : r.refused_entries) refused += (refused.empty() ? "" : "|") + e;
      f.insert(f.end(), {r.response, refused, opt_number(r.rt_first_key_s), opt_number(r.rt_enter_s),
                         r.presented_at_utc, r.stimulus_sha256, r.parameter_set_sha256, opt_int(r.frames_shown),
                         opt_int(r.frames_dropped)});
    } else {
      f.insert(f.end(), 9, std::string());
    }
    f.push_back(t.software_version);
    f.push_back(t.response && t.response->simulated ? "1" : "0");
    if (t.response && t.response->presentation) {
      const PresentationSettings& p = *t.response->presentation;
      f.insert(f.end(), {format_number(p.ready_cue_s), format_number(p.inter_trial_s), p.fullscreen ? "1" : "0",
                         std::to_string(p.monitor), std::to_string(p.window_width_px),
                         std::to_string(p.window_height_px)});
    } else {
      f.insert(f.end(), 6, std::string());
    }
    f.push_back(t.lexicon_sha256);
    w.row(f);
  }
  return out.str();
}

void write_trials_csv(const std::filesystem::path& path, const std::vector<StoredTrial>& rows) {
  write_file_atomically(path, trials_csv_text(rows));
}

std::vector<StoredTrial> read_trials_csv(const std::filesystem::path& path) {
  CsvTable t = read_csv(path);
  // Files written before the presentation and lexicon columns existed are still read (they have none).
  const bool v1 = t.header == trials_csv_columns_v1();
  if (!v1) t.require_exact_header(trials_csv_columns());
  std::vector<StoredTrial> out;
  for (const auto& row : t.rows) {
    StoredTrial st;
    auto flag = [&](const char* col) {
      const std::string& v = t.text(row, col);
      if (v != "0" && v != "1")
        throw InputError(SourceLocation{path.string(), row.line}, std::string("column '") + col + "': must be 0 or 1");
      return v == "1";
    };
    auto opt_num = [&](const char* col) {
      return t.text(row, col).empty() ? std::nullopt : std::optional<double>(t.number(row, col));
    };
    auto opt_i = [&](const char* col) {
      return t.text(row, col).empty() ? std::nullopt : std::optional<int>(static_cast<int>(t.integer(row, col)));
    };
    st.plan = {t.text(row, "participant"), t.text(row, "group"), static_cast<int>(t.integer(row, "session")),
               static_cast<int>(t.integer(row, "trial_index")), flag("practice"), t.text(row, "word"),
               t.text(row, "talker")};
    st.software_version = t.text(row, "software_version");
    if (!v1) st.lexicon_sha256 = t.text(row, "lexicon_sha256");
    const bool simulated = flag("simulated");
    if (!t.text(row, "response").empty()) {
      TrialResponse r;
      r.response = t.text(row, "response");
      r.refused_entries = split_entries(t.text(row, "refused_entries"));
      r.rt_first_key_s = opt_num("rt_first_key_s");
      r.rt_enter_s = opt_num("rt_enter_s");
      r.presented_at_utc = t.text(row, "presented_at_utc");
      r.stimulus_sha256 = t.text(row, "stimulus_sha256");
      r.parameter_set_sha256 = t.text(row, "parameter_set_sha256");
      r.frames_shown = opt_i("frames_shown");
      r.frames_dropped = opt_i("frames_dropped");
      r.simulated = simulated;
      if (!v1 && !t.text(row, "ready_cue_s").empty()) {
        r.presentation = PresentationSettings{t.number(row, "ready_cue_s"), t.number(row, "inter_trial_s"),
                                              flag("fullscreen"),
                                              static_cast<int>(t.integer(row, "monitor")),
                                              static_cast<int>(t.integer(row, "window_width_px")),
                                              static_cast<int>(t.integer(row, "window_height_px"))};
      }
      st.response = std::move(r);
    }
    out.push_back(std::move(st));
  }
  return out;
}

std::vector<StoredTrial> export_rows(const std::vector<std::filesystem::path>& stores) {
  std::vector<StoredTrial> rows;
  std::map<std::pair<std::string, int>, std::string> seen;  // (participant, session) -> store
  for (const auto& path : stores) {
    TrialStore store = TrialStore::open_read_only(path);
    for (const SessionInfo& s : store.latest_sessions()) {
      auto [it, fresh] = seen.emplace(std::make_pair(s.participant, s.session), path.string());
      if (!fresh)
        throw InputError(path.string(), "holds " + s.participant + " session " + std::to_string(s.session) +
                                            ", which " + it->second + " holds too; export each session once");
      for (auto& t : store.trials(s.id)) rows.push_back(std::move(t));
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const StoredTrial& a, const StoredTrial& b) {
    return std::tie(a.plan.participant, a.plan.session, a.plan.trial_index) <
           std::tie(b.plan.participant, b.plan.session, b.plan.trial_index);
  });
  return rows;
}

}  // namespace vl
