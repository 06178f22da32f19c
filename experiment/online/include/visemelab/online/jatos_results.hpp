// Reads a JATOS results archive (docs/formats.md §11.3) back into trial rows for the pinned
// trials CSV, so `visemelab analyze` reads an online study like a lab one.
//
// JATOS exports results as a zip (or the unpacked folder) holding
//   metadata.json                                  study, study results, component results
//   study_result_<N>/comp_result_<M>/data.txt      what the component appended (JATOS spells the
//                                                  folder comp_result_; comp-result_ is accepted)
// The experiment appends one JSON line per answered trial (format kTrialFormat). The import
// refuses (InputError naming the file and the trial): records of another study than the
// expected one (or than metadata.json's), a trial recorded twice, a trial missing before a
// later one of the same session. A session that stops early (the tab closed for good) is not an
// error: its answered trials are kept and a warning names it.
//
//   auto r = vl::online::import_jatos_results("results.zip", /*expected_study_uuid=*/"");
//   vl::write_trials_csv("trials.csv", r.rows);
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/experiment/trial_store.hpp"

namespace vl::online {

/// What only the browser measured, per trial (docs/formats.md §11.3): kept out of the pinned
/// trials CSV (whose exact header `analyze` checks) in a CSV of its own, keyed like it.
struct BrowserTiming {
  std::string participant;
  int session = 0;
  int trial_index = 0;
  double clip_end_ms = 0.0;       ///< performance.now() when the silent clip ended
  double accepted_ms = 0.0;       ///< performance.now() when the answer was accepted
  std::string user_agent;
};

/// Columns: participant,session,trial_index,browser_clip_end_ms,browser_accepted_ms,browser_user_agent
void write_browser_timing_csv(const std::filesystem::path& path, const std::vector<BrowserTiming>& rows);

struct JatosImport {
  std::vector<StoredTrial> rows;        ///< by participant, session, trial_index
  std::vector<BrowserTiming> browser;   ///< the same trials, same order
  std::vector<std::string> warnings;    ///< incomplete sessions
  std::string study_uuid;
  int data_files = 0;
};

/// `source` is the results zip or its unpacked folder. `expected_study_uuid` (from the study
/// archive, see study_uuid_of) may be empty: then every record must share one study UUID.
JatosImport import_jatos_results(const std::filesystem::path& source, const std::string& expected_study_uuid);

/// The study UUID inside a study archive written by write_jatos_study (its .jas).
std::string study_uuid_of(const std::filesystem::path& study_jzip);

}  // namespace vl::online
