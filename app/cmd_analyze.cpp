// visemelab-requires: vl_analysis
// `visemelab analyze`: score trials CSVs and write the viseme-confusion REPORT (docs/formats.md §8).
// Thin glue over vl::run_analysis (analysis/include/visemelab/analysis/analysis_report.hpp).
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "visemelab/analysis/analysis_report.hpp"
#include "visemelab/common/error.hpp"

namespace {

struct Options {
  std::vector<std::string> trials;
  std::string visemes, lexicon, reference, output;
  int bootstrap = 2000;
  std::uint64_t seed = 1;
  bool bootstrap_items = false, allow_mixed = false;
  double cluster_criterion = 0.75;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("trials", o->trials, "Tidy trials CSV(s) exported by the experiment (pooled in order)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd.add_option("--visemes", o->visemes, "Viseme map JSON (default: wordlists/visemes/default.json)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--lexicon", o->lexicon, "Lexicon TSV (default: the bundled wordlists/lexicon.tsv)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--reference", o->reference,
                 "Reference talker (default: 'natural' if present, else the first talker alphabetically)");
  cmd.add_option("--bootstrap", o->bootstrap, "Bootstrap replicates for the 95% intervals (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  cmd.add_option("--seed", o->seed, "Seed of the bootstrap's std::mt19937_64")->capture_default_str();
  cmd.add_flag("--bootstrap-items", o->bootstrap_items, "Resample stimulus words as well as participants");
  cmd.add_flag("--allow-mixed", o->allow_mixed,
               "Pool trials from several parameter sets for one talker, or simulated with real rows");
  cmd.add_option("--cluster-criterion", o->cluster_criterion,
                 "Within-class response proportion at which the data-derived viseme classes stop merging")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1.0));
  cmd.add_option("-o,--output", o->output, "Report directory (created; files in it are replaced)")->required();
  cmd.footer(
      "Writes REPORT/summary.json, confusion_<talker>.csv, per_viseme.csv, per_participant.csv,\n"
      "per_word.csv, unscorable.csv, information_transfer.csv, visemes_from_<talker>.json,\n"
      "bubbles.png/.svg/.pdf, per_viseme_accuracy.png/.svg/.pdf and report.html\n"
      "(docs/formats.md).\n\n"
      "Example:\n"
      "  visemelab analyze exp1/trials.csv --reference natural --bootstrap 2000 --seed 1 -o exp1/REPORT");
  return [o] {
    vl::AnalysisOptions a;
    for (const auto& t : o->trials) a.trials.emplace_back(t);
    if (!o->visemes.empty()) a.visemes = o->visemes;
    if (!o->lexicon.empty()) a.lexicon = o->lexicon;
    if (!o->reference.empty()) a.reference = o->reference;
    a.bootstrap = {o->bootstrap, o->seed, o->bootstrap_items};
    a.allow_mixed = o->allow_mixed;
    a.cluster_criterion = o->cluster_criterion;
    a.output = o->output;
    const vl::AnalysisResult r = vl::cli::with_flags(
        {{"trials", "TRIALS"}, {"reference", "--reference"}, {"bootstrap.replicates", "--bootstrap"},
         {"allow_mixed", "--allow-mixed"}, {"cluster_criterion", "--cluster-criterion"}, {"output", "--output"}},
        [&] { return vl::run_analysis(a); });
    std::cerr << "analyze: " << r.n_scored << " trials scored, " << r.n_unscorable << " unscorable; reference "
              << r.reference << (r.candidate ? ", candidate " + *r.candidate : std::string{}) << "\n";
    std::cout << r.report_html.string() << "\n";
    return 0;
  };
}

const vl::cli::Registration reg{"analyze", "Score trials and write viseme confusion matrices, statistics and plots",
                                setup};

}  // namespace
