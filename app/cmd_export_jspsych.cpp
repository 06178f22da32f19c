// visemelab-requires: vl_online
// `visemelab export-jspsych`: plan + stimulus sets -> a JATOS study archive with the jsPsych 8
// experiment. Glue over vl_online (jatos_study.hpp).
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "visemelab/online/jatos_study.hpp"

namespace {

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<vl::online::JatosStudyOptions>();
  auto output = std::make_shared<std::string>();
  cmd.add_option("--plan", o->plan, "Plan folder (visemelab plan)")->required();
  cmd.add_option("--stimuli", o->stimuli, "Stimulus-set folders, searched in order")->required()->delimiter(',');
  cmd.add_option("--lexicon", o->lexicon, "Lexicon judging typed responses (default: the bundled one)");
  cmd.add_option("--title", o->title, "Study title shown in JATOS");
  cmd.add_option("-o,--output", *output, "Study archive to write (.jzip)")->required();
  cmd.footer(
      "Example:\n"
      "  visemelab export-jspsych --plan plan --stimuli stim/natural,stim/synthetic -o study.jzip\n"
      "Import the archive in JATOS (Import study); give each participant the study link with\n"
      "?participant=P03 appended. Every clip is verified first; nothing is written if one is\n"
      "missing or changed. Results: visemelab import-jatos (docs/formats.md section 11).");
  return [o, output] {
    const auto s = vl::online::write_jatos_study(*o, *output);
    std::cerr << "wrote " << *output << ": study " << s.uuid << " (" << s.dir_name << "), " << s.components
              << " components (one per session), " << s.participants << " participants, " << s.clips << " clips\n";
    return 0;
  };
}

const vl::cli::Registration reg{"export-jspsych", "Plan + stimuli -> JATOS study archive (jsPsych 8, one component per session)", setup};

}  // namespace
