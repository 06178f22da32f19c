// visemelab-requires: vl_analysis
// `visemelab compare`: successive analyze reports side by side (docs/formats.md §8, COMPARISON/).
// Thin glue over vl::run_comparison (analysis/include/visemelab/analysis/comparison.hpp).
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "visemelab/analysis/comparison.hpp"

namespace {

struct Options {
  std::vector<std::string> reports;
  std::string output;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("reports", o->reports, "REPORT directories written by `visemelab analyze`, in experiment order")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd.add_option("-o,--output", o->output, "Comparison directory (created; files in it are replaced)")->required();
  cmd.footer(
      "Writes COMPARISON/comparison.csv, per_viseme_change.csv, comparison.json,\n"
      "comparison.png/.svg/.pdf, per_viseme_change.png/.svg/.pdf and comparison.html.\n\n"
      "Example (baseline parameter set, then two revisions):\n"
      "  visemelab compare exp1/REPORT exp2/REPORT exp3/REPORT -o COMPARISON");
  return [o] {
    vl::ComparisonOptions c;
    for (const auto& r : o->reports) c.reports.emplace_back(r);
    c.output = o->output;
    const vl::ComparisonResult r =
        vl::cli::with_flags({{"reports", "REPORT"}, {"output", "--output"}}, [&] { return vl::run_comparison(c); });
    std::cout << r.html.string() << "\n";
    return 0;
  };
}

const vl::cli::Registration reg{"compare", "Compare analyze reports of successive experiments (parameter sets)", setup};

}  // namespace
