// visemelab-requires: vl_experiment
// `visemelab export`: trial stores (SQLite) -> the tidy trials CSV, one row per trial.
// Glue over vl_experiment (trials_csv.hpp).
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "visemelab/experiment/trials_csv.hpp"

namespace {

struct Options {
  std::vector<std::filesystem::path> stores;
  std::string output;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("--store", o->stores, "Trial store written by `visemelab run` (repeat for several)")->required();
  cmd.add_option("-o,--output", o->output, "Trials CSV to write")->required();
  cmd.footer(
      "Example:\n"
      "  visemelab export --store P01.sqlite --store P02.sqlite -o trials.csv\n"
      "Writes the latest attempt of every session; earlier (forced-rerun) attempts stay in the store.");
  return [o] {
    const auto rows = vl::export_rows(o->stores);
    vl::write_trials_csv(o->output, rows);
    std::size_t answered = 0;
    for (const auto& r : rows) answered += r.response ? 1 : 0;
    std::cerr << "wrote " << o->output << ": " << rows.size() << " trials (" << answered << " answered) from "
              << o->stores.size() << " store(s)\n";
    return 0;
  };
}

const vl::cli::Registration reg{"export", "Trial stores -> tidy trials CSV (one row per trial)", setup};

}  // namespace
