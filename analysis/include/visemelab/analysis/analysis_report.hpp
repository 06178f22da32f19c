// `visemelab analyze`: trials CSVs -> the REPORT directory (docs/formats.md §8).
//
// Everything is computed before anything is written, and every file is written atomically, so
// bad input leaves no partial report. Files (docs/formats.md): summary.json,
// confusion_<talker>.csv, confusion_phonemes_<talker>.csv, per_viseme.csv, per_participant.csv,
// per_word.csv, unscorable.csv, information_transfer.csv, visemes_from_<talker>.json,
// bubbles.{png,svg,pdf}, per_viseme_accuracy.{png,svg,pdf}, report.html.
//
//   vl::AnalysisOptions o;
//   o.trials = {"exp1.csv"};
//   o.output = "REPORT";
//   vl::AnalysisResult r = vl::run_analysis(o);   // r.report_html
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "visemelab/analysis/bootstrap.hpp"

namespace vl {

struct AnalysisOptions {
  std::vector<std::filesystem::path> trials;
  std::optional<std::filesystem::path> visemes;  ///< default: VisemeMap::default_path()
  std::optional<std::filesystem::path> lexicon;  ///< default: Lexicon::bundled()
  std::optional<std::string> reference;
  BootstrapOptions bootstrap;
  bool allow_mixed = false;
  double cluster_criterion = 0.75;  ///< for visemes_from_<talker>.json
  std::filesystem::path output;

  /// Throws OptionError naming the field: at least one trials file, replicates >= 0,
  /// cluster_criterion in (0, 1], an output folder.
  void validate() const;
};

struct AnalysisResult {
  std::filesystem::path report_html, summary_json;
  std::string reference;
  std::optional<std::string> candidate;
  std::size_t n_scored = 0, n_unscorable = 0;
};

AnalysisResult run_analysis(const AnalysisOptions& options);

/// Talker name as it appears in file names: characters other than [A-Za-z0-9_-] become '_'.
std::string file_safe(const std::string& name);

}  // namespace vl
