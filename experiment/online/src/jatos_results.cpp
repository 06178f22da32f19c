#include "visemelab/online/jatos_results.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/online/jatos_study.hpp"
#include "visemelab/online/zip_archive.hpp"

namespace vl::online {
namespace {

using nlohmann::json;

std::map<std::string, std::string> read_source(const std::filesystem::path& source) {
  if (!std::filesystem::exists(source)) throw InputError(source.string(), "no such file or folder");
  if (!std::filesystem::is_directory(source)) return read_zip(source);
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(source))
    if (e.is_regular_file()) out.emplace(std::filesystem::relative(e.path(), source).generic_string(), read_file(e.path()));
  return out;
}

std::optional<double> optional_number(const json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<double>();
}

struct Record {
  StoredTrial trial;
  BrowserTiming browser;
  int session_trials = 0;
  std::string where;
};

Record parse_record(const json& j, const std::string& where) {
  Record r;
  r.where = where;
  auto& t = r.trial.plan;
  t.participant = j.at("participant").get<std::string>();
  t.group = j.at("group").get<std::string>();
  t.session = j.at("session").get<int>();
  t.trial_index = j.at("trial_index").get<int>();
  t.practice = j.at("practice").get<bool>();
  t.word = j.at("word").get<std::string>();
  t.talker = j.at("talker").get<std::string>();
  TrialResponse resp;
  resp.response = j.at("response").get<std::string>();
  resp.refused_entries = j.at("refused_entries").get<std::vector<std::string>>();
  resp.rt_first_key_s = optional_number(j, "rt_first_key_s");
  resp.rt_enter_s = optional_number(j, "rt_enter_s");
  resp.presented_at_utc = j.at("presented_at_utc").get<std::string>();
  resp.stimulus_sha256 = j.at("stimulus_sha256").get<std::string>();
  resp.parameter_set_sha256 = j.at("parameter_set_sha256").get<std::string>();
  r.trial.response = std::move(resp);
  r.trial.software_version = j.at("software_version").get<std::string>();
  r.trial.lexicon_sha256 = j.at("lexicon_sha256").get<std::string>();
  r.session_trials = j.at("session_trials").get<int>();
  r.browser = {t.participant, t.session, t.trial_index, j.at("browser_clip_end_ms").get<double>(),
               j.at("browser_accepted_ms").get<double>(), j.at("browser_user_agent").get<std::string>()};
  return r;
}

}  // namespace

std::string study_uuid_of(const std::filesystem::path& study_jzip) {
  for (const auto& [name, bytes] : read_zip(study_jzip)) {
    if (name.find('/') != std::string::npos || !name.ends_with(".jas")) continue;
    try {
      return json::parse(bytes).at("data").at("uuid").get<std::string>();
    } catch (const json::exception& e) {
      throw InputError(study_jzip.string() + ":" + name, std::string("not a JATOS study description: ") + e.what());
    }
  }
  throw InputError(study_jzip.string(), "no .jas study description at the top of the archive");
}

JatosImport import_jatos_results(const std::filesystem::path& source, const std::string& expected_study_uuid) {
  const auto entries = read_source(source);
  const std::string src = source.string();
  JatosImport out;
  out.study_uuid = expected_study_uuid;

  // metadata.json names the study the results belong to.
  std::string metadata_uuid;
  for (const auto& [name, bytes] : entries) {
    if (name != "metadata.json" && !name.ends_with("/metadata.json")) continue;
    try {
      const json m = json::parse(bytes);
      if (m.contains("data") && m["data"].is_array())
        for (const auto& s : m["data"])
          if (s.contains("studyUuid")) metadata_uuid = s["studyUuid"].get<std::string>();
    } catch (const json::exception& e) {
      throw InputError(src + ":" + name, std::string("metadata is not JATOS's JSON: ") + e.what());
    }
  }
  if (!metadata_uuid.empty()) {
    if (!out.study_uuid.empty() && metadata_uuid != out.study_uuid)
      throw InputError(src + ":metadata.json", "results of another study: studyUuid " + metadata_uuid + ", expected " + out.study_uuid);
    out.study_uuid = metadata_uuid;
  }

  static const std::regex data_path(R"((^|.*/)study_result_([0-9]+)/comp[-_]result_([0-9]+)/data\.txt$)");
  std::vector<Record> records;
  for (const auto& [name, bytes] : entries) {
    if (!std::regex_match(name, data_path)) continue;
    ++out.data_files;
    std::istringstream in(bytes);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      const SourceLocation where{src + ":" + name, number};
      json j;
      try {
        j = json::parse(line);
      } catch (const json::exception&) {
        throw InputError(where, "not a JSON line");
      }
      if (!j.is_object() || j.value("format", "") != kTrialFormat)
        throw InputError(where, std::string("not a visemelab trial record (\"format\" must be \"") + kTrialFormat + "\")");
      const std::string uuid = j.value("study_uuid", "");
      if (out.study_uuid.empty()) out.study_uuid = uuid;
      if (uuid != out.study_uuid)
        throw InputError(where, "a trial of another study: study_uuid " + uuid + ", expected " + out.study_uuid);
      try {
        records.push_back(parse_record(j, where.to_string()));
      } catch (const json::exception& e) {
        throw InputError(where, std::string("bad trial record: ") + e.what());
      }
    }
  }
  if (out.data_files == 0)
    throw InputError(src, "no study_result_N/comp_result_M/data.txt in it: not a JATOS results archive");

  std::stable_sort(records.begin(), records.end(), [](const Record& a, const Record& b) {
    const auto& x = a.trial.plan;
    const auto& y = b.trial.plan;
    return std::tie(x.participant, x.session, x.trial_index) < std::tie(y.participant, y.session, y.trial_index);
  });
  // Every session: trials 1..k, each exactly once; k < the session's size is only a warning.
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < records.size();) {
    std::size_t j = i;
    const auto& first = records[i].trial.plan;
    while (j < records.size() && records[j].trial.plan.participant == first.participant &&
           records[j].trial.plan.session == first.session)
      ++j;
    const std::string who = first.participant + " session " + std::to_string(first.session);
    int expected = 1;
    for (std::size_t k = i; k < j; ++k) {
      const int index = records[k].trial.plan.trial_index;
      if (index == expected - 1) {
        problems.push_back(who + " trial " + std::to_string(index) + " recorded twice (" + records[k - 1].where + " and " +
                           records[k].where + ")");
        continue;
      }
      for (; expected < index; ++expected) problems.push_back(who + " trial " + std::to_string(expected) + " missing");
      expected = index + 1;
    }
    const int total = records[i].session_trials;
    if (expected - 1 < total)
      out.warnings.push_back(who + " incomplete: " + std::to_string(expected - 1) + " of " + std::to_string(total) + " trials answered");
    if (expected - 1 > total) problems.push_back(who + ": trial " + std::to_string(expected - 1) + " beyond the session's " + std::to_string(total));
    i = j;
  }
  if (!problems.empty()) {
    std::ostringstream msg;
    msg << problems.size() << " problem(s):";
    for (const auto& p : problems) msg << "\n  " << p;
    throw InputError(src, msg.str());
  }
  for (auto& r : records) {
    out.rows.push_back(std::move(r.trial));
    out.browser.push_back(std::move(r.browser));
  }
  return out;
}

void write_browser_timing_csv(const std::filesystem::path& path, const std::vector<BrowserTiming>& rows) {
  std::vector<std::vector<std::string>> table;
  for (const auto& b : rows)
    table.push_back({b.participant, std::to_string(b.session), std::to_string(b.trial_index), format_number(b.clip_end_ms),
                     format_number(b.accepted_ms), b.user_agent});
  write_csv(path, {"participant", "session", "trial_index", "browser_clip_end_ms", "browser_accepted_ms", "browser_user_agent"},
            table);
}

}  // namespace vl::online
