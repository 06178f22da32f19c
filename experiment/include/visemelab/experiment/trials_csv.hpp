// The tidy trials CSV (docs/formats.md §6.4): one row per trial, what `visemelab export` and
// `visemelab simulate` write and the analysis reads. Columns exactly, in this order:
//   participant,group,session,trial_index,practice,word,talker,response,refused_entries,
//   rt_first_key_s,rt_enter_s,presented_at_utc,stimulus_sha256,parameter_set_sha256,
//   frames_shown,frames_dropped,software_version,simulated,
//   ready_cue_s,inter_trial_s,fullscreen,monitor,window_width_px,window_height_px,lexicon_sha256
// practice, simulated and fullscreen are 1/0; refused_entries are joined by '|'; a trial
// without an accepted response has empty response..frames_dropped fields. ready_cue_s ..
// window_height_px are the runner's presentation settings for the run that recorded the trial
// (empty when there was none: unanswered, simulated, or recorded by a store of schema 1).
// lexicon_sha256 is the SHA-256 of the lexicon that judged the typed response (run --lexicon,
// recorded with the session) or drew it (simulate --lexicon).
//
//   std::vector<vl::StoredTrial> rows = vl::export_rows({"P01.sqlite", "P02.sqlite"});
//   vl::write_trials_csv("trials.csv", rows);      // atomic
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/experiment/trial_store.hpp"

namespace vl {

/// The pinned column order.
const std::vector<std::string>& trials_csv_columns();
/// The first 18 columns: the whole header of files written before the presentation columns.
const std::vector<std::string>& trials_csv_columns_v1();

/// The CSV text for these rows (header first), rows in the given order.
std::string trials_csv_text(const std::vector<StoredTrial>& rows);
/// Writes the CSV atomically.
void write_trials_csv(const std::filesystem::path& path, const std::vector<StoredTrial>& rows);
/// Reads a trials CSV back (exact header required: the current one or the 18-column one).
/// Throws InputError naming file and line.
std::vector<StoredTrial> read_trials_csv(const std::filesystem::path& path);

/// All trials of the latest attempt of every session in these stores, sorted by participant,
/// session, trial_index. Throws InputError if two stores hold the same participant/session.
std::vector<StoredTrial> export_rows(const std::vector<std::filesystem::path>& stores);

}  // namespace vl
