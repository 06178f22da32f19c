// `visemelab compare`: successive experiments (e.g. baseline parameter set, then revised sets)
// side by side (docs/formats.md §8): each one's reference and candidate accuracy, difference (the
// seed's .22 -> .18 -> .10), ratio and r with their intervals, and the per-viseme change of
// every talker role between consecutive experiments.
//
// Reads REPORT/summary.json and REPORT/per_viseme.csv of each analyze report, in the order
// given; writes COMPARISON/comparison.csv, per_viseme_change.csv, comparison.json,
// comparison.{png,svg,pdf}, per_viseme_change.{png,svg,pdf} and comparison.html.
//
//   vl::run_comparison({{"exp1/REPORT", "exp2/REPORT"}, "COMPARISON"});
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vl {

struct ComparisonOptions {
  std::vector<std::filesystem::path> reports;
  std::filesystem::path output;

  /// Throws OptionError naming the field: at least one report, an output folder.
  void validate() const;
};

struct ComparisonResult {
  std::filesystem::path html;
  std::vector<std::string> labels;  ///< experiment labels in order
};

ComparisonResult run_comparison(const ComparisonOptions& options);

/// Short distinct labels for report directories: their names, or the last two path parts when
/// names repeat ("exp1/REPORT", "exp2/REPORT").
std::vector<std::string> experiment_labels(const std::vector<std::filesystem::path>& reports);

}  // namespace vl
