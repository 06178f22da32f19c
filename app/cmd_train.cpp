// visemelab-requires: vl_training
// `visemelab train`: fit phoneme definitions to measured tracks (stage 2, seed section 7).
// Glue over vl_training (trainer.hpp, fit_report.hpp); formats in docs/formats.md.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <sstream>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/synthesis/sides.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/training/fit_report.hpp"
#include "visemelab/training/trainer.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_sigint(int) { g_stop = true; }  // only sets a lock-free flag: signal-safe

struct Options {
  std::string corpus, init, output, report;
  std::string fit = "target,alpha,theta,peak_offset";
  std::string parameters;
  double holdout = 0.0;
  std::uint64_t seed = 1;
  std::string context = "none";
  int min_count = 5;
  std::string robust = "none";
  double robust_scale = 0.05;
  int max_iterations = 100;
  int threads = 2;
  bool sides = false;
  bool quiet = false;
};

namespace tr = vl::training;

/// The TrainOptions field each flag sets.
const vl::cli::FieldFlags kFlags = {{"fit", "--fit"},
                                        {"parameters", "--parameters"},
                                        {"holdout_fraction", "--holdout"},
                                        {"min_count", "--min-count"},
                                        {"robust_scale", "--robust-scale"},
                                        {"max_iterations", "--max-iterations"}};

/// --fit "target,alpha,theta,peak_offset[,c]" -> the fields turned on.
tr::FitFields parse_fit_fields(const std::string& list) {
  tr::FitFields f{false, false, false, false, false};
  using Field = bool tr::FitFields::*;
  constexpr std::pair<std::string_view, Field> kNames[] = {{"target", &tr::FitFields::target},
                                                           {"alpha", &tr::FitFields::alpha},
                                                           {"theta", &tr::FitFields::theta},
                                                           {"peak_offset", &tr::FitFields::peak_offset},
                                                           {"c", &tr::FitFields::c}};
  for (const std::string& item : vl::cli::split_list(list)) {
    const auto* name = std::find_if(std::begin(kNames), std::end(kNames), [&](const auto& n) { return n.first == item; });
    if (name == std::end(kNames))
      throw vl::InputError("--fit", "unknown field '" + item + "' (choose from target, alpha, theta, peak_offset, c)");
    f.*(name->second) = true;
  }
  if (!f.any()) throw vl::InputError("--fit", "name at least one field");
  return f;
}

/// --robust none | huber | cauchy (CLI11 has already refused any other name).
tr::RobustLoss parse_robust_loss(const std::string& name) {
  for (tr::RobustLoss loss : {tr::RobustLoss::None, tr::RobustLoss::Huber, tr::RobustLoss::Cauchy})
    if (tr::to_string(loss) == name) return loss;
  throw vl::InputError("--robust", "unknown loss '" + name + "' (choose none, huber or cauchy)");
}

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("--corpus", o->corpus, "CORPUS.csv: utterance,segments,tracks (paths relative to it)")->required();
  cmd.add_option("--init", o->init, "Initial parameter set JSON")->required();
  cmd.add_option("-o,--output", o->output, "Trained parameter set JSON to write")->required();
  cmd.add_option("--fit", o->fit, "Fields to fit: any of target,alpha,theta,peak_offset,c (theta = both thetas; c fixed unless listed)");
  cmd.add_option("--parameters", o->parameters, "Parameters to fit, comma-separated (default: every parameter with tracks)");
  cmd.add_option("--holdout", o->holdout, "Fraction of utterances held out of the fit and reported separately");
  cmd.add_option("--seed", o->seed, "Seed of the held-out draw");
  cmd.add_option("--context", o->context, "'following': also fit definitions conditional on the following phoneme")
      ->check(CLI::IsMember({"none", "following"}));
  cmd.add_option("--min-count", o->min_count, "Fit a context pair only if seen at least this often in training");
  cmd.add_option("--robust", o->robust, "Robust loss on each frame residual: none, huber or cauchy")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}));
  cmd.add_option("--robust-scale", o->robust_scale, "Scale of the robust loss, as a fraction of the parameter range");
  cmd.add_option("--max-iterations", o->max_iterations, "Ceres iterations per parameter (and stage)");
  cmd.add_option("--threads", o->threads, "Parameters fitted at once");
  cmd.add_option("--report", o->report, "Fit report JSON to write (normalised RMS before/after, training/held-out)");
  cmd.add_flag("--sides", o->sides,
               "Give the initial set's lip and cheek parameters per side (<name>_left/_right, both as in --init) before "
               "fitting: for tracks from `fit-markers --sides`");
  cmd.add_flag("--quiet", o->quiet, "No per-iteration progress on stderr");
  cmd.footer(
      "Ctrl-C stops the solvers after their current iteration, writes the best set so far and exits 130.\n"
      "Examples:\n"
      "  visemelab train --corpus data/CORPUS.csv --init data/parameter_sets/baseline.json -o trained.json\n"
      "  visemelab train --corpus c/CORPUS.csv --init baseline.json -o t.json --holdout 0.2 --seed 1 \\\n"
      "      --fit target,alpha --parameters jaw_rotation,lip_protrusion --context following --min-count 5 --report fit.json");
  return [o] {
    tr::TrainOptions opts;
    opts.fit = parse_fit_fields(o->fit);
    opts.parameters = vl::cli::split_list(o->parameters);
    opts.holdout_fraction = o->holdout;
    opts.seed = o->seed;
    opts.context_following = o->context == "following";
    opts.min_count = o->min_count;
    opts.robust = parse_robust_loss(o->robust);
    opts.robust_scale = o->robust_scale;
    opts.max_iterations = o->max_iterations;
    opts.threads = o->threads;
    opts.stop = &g_stop;
    vl::StderrProgress progress("train", 0, o->quiet);  // iteration notes only: "train: jaw_rotation ..."
    opts.progress = &progress;
    vl::cli::validated(opts, kFlags);  // before reading any file
    const vl::ParameterSet loaded = vl::ParameterSet::load(o->init);
    const vl::ParameterSet init = o->sides ? vl::cli::with_flags({{"sides", "--sides"}}, [&] { return vl::with_sides(loaded); }) : loaded;
    const tr::Corpus corpus = tr::read_corpus(o->corpus, init);

    g_stop = false;
    auto previous = std::signal(SIGINT, on_sigint);
    tr::TrainResult result = vl::cli::with_flags(kFlags, [&] { return tr::train(init, corpus, opts); });
    std::signal(SIGINT, previous);

    const tr::FitReport report = tr::evaluate_fit(init, corpus, result);
    result.trained.save(o->output);
    if (!o->report.empty()) vl::write_file_atomically(o->report, tr::report_json(report, result, corpus, init, opts).dump(2) + "\n");
    std::cout << tr::report_text(report, result);
    std::cerr << "wrote " << o->output << (o->report.empty() ? "" : " and " + o->report)
              << (result.interrupted ? " (interrupted: best definitions so far)" : "") << "\n";
    return result.interrupted ? 130 : 0;  // 128 + SIGINT: the set is valid but not converged
  };
}

const vl::cli::Registration reg{"train", "Fit phoneme definitions to measured parameter tracks (Ceres)", setup};

}  // namespace
