// visemelab-requires: vl_online
// `visemelab import-jatos`: a JATOS results archive -> the tidy trials CSV that `analyze` reads.
// Glue over vl_online (jatos_results.hpp).
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "visemelab/experiment/trials_csv.hpp"
#include "visemelab/online/jatos_results.hpp"

namespace {

struct Options {
  std::filesystem::path results, study, browser_times;
  std::string output;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("results", o->results, "JATOS results archive (.zip) or its unpacked folder")->required();
  cmd.add_option("--study", o->study, "The study archive it came from (its UUID must match)");
  cmd.add_option("-o,--output", o->output, "Trials CSV to write")->required();
  cmd.add_option("--browser-times", o->browser_times,
                 "Also write what only the browser measured (clip end, acceptance, user agent) to this CSV");
  cmd.footer(
      "Example:\n"
      "  visemelab import-jatos jatos_results.zip --study study.jzip -o trials.csv --browser-times browser.csv\n"
      "Refuses (exit 2, nothing written) results of another study and trials missing or recorded twice.");
  return [o] {
    const std::string uuid = o->study.empty() ? "" : vl::online::study_uuid_of(o->study);
    const auto r = vl::online::import_jatos_results(o->results, uuid);
    for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
    vl::write_trials_csv(o->output, r.rows);
    if (!o->browser_times.empty()) vl::online::write_browser_timing_csv(o->browser_times, r.browser);
    std::cerr << "wrote " << o->output << ": " << r.rows.size() << " trials of study " << r.study_uuid << " from "
              << r.data_files << " component result(s)\n";
    return 0;
  };
}

const vl::cli::Registration reg{"import-jatos", "JATOS results archive -> tidy trials CSV", setup};

}  // namespace
