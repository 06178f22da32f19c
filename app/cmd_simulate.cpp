// visemelab-requires: vl_experiment
// `visemelab simulate`: a plan + an observer -> the trials CSV a participant would have produced
// (rows marked simulated=1) and beside it TRIALS.observer.json, the record of the observer.
// The observer is a table (observer.hpp, a JSON file) or the visible observer
// (visible_observer.hpp, `visible:FEATURES[,FEATURES2…]`, folders written by `observe`).
// Glue over vl_experiment (simulate.hpp, simulation_record.hpp).
#include <iostream>
#include <memory>
#include <sstream>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/experiment/simulate.hpp"
#include "visemelab/experiment/simulation_record.hpp"
#include "visemelab/experiment/trials_csv.hpp"

namespace {

struct Options {
  std::string plan, participant, observer, lexicon, visemes, stimuli, output, reference;
  double target = vl::VisibleObserverOptions{}.target_accuracy;
  bool all = false;
  std::uint64_t seed = 1;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("--plan", o->plan, "Plan folder written by `visemelab plan`")->required();
  auto* one = cmd.add_option("--participant", o->participant, "One participant (P03)");
  auto* all = cmd.add_flag("--all", o->all, "Every participant of the plan");
  one->excludes(all);
  cmd.add_option("--observer", o->observer,
                 "Observer: a table model JSON (docs/formats.md §6.5), or visible:FEATURES[,FEATURES2...] (folders "
                 "written by `visemelab observe`): answers from the stimulus clips themselves")
      ->required();
  cmd.add_option("--reference-talker", o->reference,
                 "visible: the talker the noise is calibrated on (default: the plan's first talker)");
  cmd.add_option("--target-accuracy", o->target,
                 "visible: the reference talker's initial-viseme proportion correct (default .652, the seed's "
                 "synthetic talker)");
  cmd.add_option("--seed", o->seed, "Random seed of the simulated responses")->capture_default_str();
  cmd.add_option("--lexicon", o->lexicon,
                 "Lexicon TSV of stimulus and response words (default: bundled wordlists/lexicon.tsv); its SHA-256 "
                 "is written in the trials CSV column lexicon_sha256");
  cmd.add_option("--visemes", o->visemes, "Viseme map JSON (default: bundled wordlists/visemes/default.json)");
  cmd.add_option("--stimuli", o->stimuli, "Stimulus set folder(s), comma-separated: fill stimulus/parameter-set hashes");
  cmd.add_option("-o,--output", o->output, "Trials CSV to write")->required();
  cmd.footer(
      "Example:\n"
      "  visemelab simulate --plan PLAN --all --observer data/observers/example.json -o trials.csv\n"
      "  visemelab observe --stimuli stim/baseline,stim/revised -o features\n"
      "  visemelab simulate --plan PLAN --all --observer visible:features --reference-talker baseline -o trials.csv\n"
      "Writes TRIALS.csv and TRIALS.observer.json (what the observer was, and its predictions).");
  return [o] {
    if (!o->all && o->participant.empty()) throw vl::InputError("simulate", "give --participant P or --all");
    const vl::Plan plan = vl::Plan::load(o->plan);
    const vl::Lexicon lexicon = o->lexicon.empty() ? vl::Lexicon::bundled() : vl::Lexicon::load(o->lexicon);
    const vl::VisemeMap map = vl::VisemeMap::load(o->visemes.empty() ? vl::VisemeMap::default_path()
                                                                     : std::filesystem::path(o->visemes));
    std::vector<vl::StimulusManifest> sets;
    std::stringstream dirs(o->stimuli);
    for (std::string d; std::getline(dirs, d, ',');)
      if (!d.empty()) sets.push_back(vl::StimulusManifest::load(d));
    const std::vector<std::string> who = o->all ? plan.participants() : std::vector<std::string>{o->participant};
    for (const auto& p : who) vl::cli::with_flags({{"participant", "--participant"}}, [&] { (void)plan.trials(p); });
    const vl::SimulateOptions sim{.seed = o->seed, .stimuli = sets};
    const vl::cli::FieldFlags flags = {{"stimuli", "--stimuli"}, {"participant", "--participant"},
                                       {"reference_talker", "--reference-talker"}, {"target_accuracy", "--target-accuracy"}};
    std::vector<vl::StoredTrial> rows;
    std::string record;
    const std::string visible_prefix = "visible:";
    if (o->observer.rfind(visible_prefix, 0) == 0) {
      std::vector<vl::features::VisibleFeatures> parts;
      std::vector<std::filesystem::path> folders;
      std::vector<std::pair<std::string, std::string>> hashes;
      std::stringstream list(o->observer.substr(visible_prefix.size()));
      for (std::string d; std::getline(list, d, ',');) {
        if (d.empty()) continue;
        parts.push_back(vl::features::VisibleFeatures::load(d));
        folders.push_back(d);
        hashes.emplace_back(d, vl::sha256_file(std::filesystem::path(d) / "features.csv"));
      }
      if (parts.empty()) throw vl::InputError("--observer", "visible: name at least one features folder");
      const vl::features::VisibleFeatures features = vl::features::merge(parts, folders);
      const vl::PlanWords words = vl::plan_words(plan);
      vl::VisibleObserverOptions vo{.reference_talker = o->reference.empty() ? plan.talkers().front() : o->reference,
                                    .target_accuracy = o->target};
      const vl::VisibleObserver observer = vl::cli::with_flags(flags, [&] {
        return vl::VisibleObserver::calibrate(features, plan.talkers(), words.words, words.test_count, lexicon, map, vo);
      });
      rows = vl::cli::with_flags(flags, [&] { return vl::simulate_trials(plan, who, observer, lexicon, sim); });
      record = vl::visible_observer_record(observer, hashes);
      std::cerr << "visible observer: noise tau " << observer.noise() << " calibrated on '" << vo.reference_talker
                << "' to " << vo.target_accuracy << "; predicted accuracy";
      for (const auto& t : plan.talkers()) std::cerr << " " << t << " " << observer.expected_accuracy(t);
      std::cerr << " (chance " << observer.chance_accuracy() << ")\n";
    } else {
      const vl::ObserverModel observer = vl::ObserverModel::load(o->observer, map);
      rows = vl::cli::with_flags(flags, [&] { return vl::simulate_trials(plan, who, observer, lexicon, sim); });
      record = vl::table_observer_record(observer);
    }
    vl::write_trials_csv(o->output, rows);
    vl::write_file_atomically(vl::simulation_record_path(o->output), record);
    std::cerr << "wrote " << o->output << ": " << vl::summarize_simulation(rows, lexicon, map).text() << "\n";
    return 0;
  };
}

const vl::cli::Registration reg{"simulate", "Simulated participants: plan + observer (a table, or visible features) -> trials CSV", setup};

}  // namespace
