// visemelab-requires: vl_training vl_head vl_epg_synthetic
// `visemelab fit-tongue`: measured tongues (traced contours, 3-D surfaces, EPG) -> a parameter set
// whose tongue targets fit them (seed sections 4.4-4.5). Glue over vl_training
// (tongue_data.hpp, tongue_fit.hpp, tongue_fit_figures.hpp); formats in docs/formats.md §9.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "layout_option.hpp"
#include "option_flags.hpp"
#include "parameter_set_option.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/epg/epg_csv.hpp"
#include "visemelab/training/tongue_data.hpp"
#include "visemelab/training/tongue_epg_fit.hpp"
#include "visemelab/training/tongue_fit.hpp"
#include "visemelab/training/tongue_fit_figures.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_sigint(int) { g_stop = true; }  // only sets a lock-free flag: signal-safe

struct Options {
  std::string contours, surfaces, epg, segments, layout = vl::epg::kDefaultLayout, landmarks, params, parameters, output, report,
      report_dir;
  double volume_weight = 0.0, robust_scale_mm = 0.0;
  int max_iterations = 100;
  bool fit_jaw = false;
};

namespace tr = vl::training;

const vl::cli::FieldFlags kFlags = {{"parameters", "--parameters"},
                                    {"fit_jaw", "--fit-jaw"},
                                    {"volume_weight", "--volume-weight"},
                                    {"max_iterations", "--max-iterations"}};

tr::TongueFitInputs inputs_of(const std::string& kind, const std::vector<std::filesystem::path>& files) {
  tr::TongueFitInputs inputs;
  inputs.kind = kind;
  for (const auto& f : files) {
    inputs.files.push_back(f.string());
    inputs.sha256.push_back(vl::sha256_file(f));
  }
  return inputs;
}

void done(const Options& o, bool interrupted) {
  std::cerr << "wrote " << o.output << (o.report.empty() ? "" : " and " + o.report)
            << (o.report_dir.empty() ? "" : " and figures in " + o.report_dir) << (interrupted ? " (interrupted: best so far)" : "") << "\n";
}

/// Contours or surfaces: the ray measure (tongue_fit.hpp).
int run_points(const Options& o) {
  tr::TongueFitOptions opts;
  opts.parameters = vl::cli::split_list(o.parameters);
  opts.fit_jaw = o.fit_jaw;
  opts.volume_weight = o.volume_weight;
  opts.robust_scale_mm = o.robust_scale_mm;
  opts.max_iterations = o.max_iterations;
  opts.stop = &g_stop;
  vl::cli::validated(opts, kFlags);  // before reading any file
  const vl::ParameterSet set = vl::cli::load_parameter_set_option(o.params);
  const vl::head::Head head(set);
  std::optional<std::filesystem::path> landmarks;
  if (!o.landmarks.empty()) landmarks = o.landmarks;
  const tr::TongueData data = o.contours.empty() ? tr::read_surfaces(o.surfaces, head, landmarks) : tr::read_contours(o.contours, head, landmarks);
  for (const std::string& w : data.registration.warnings) std::cerr << "warning: " << w << "\n";
  tr::TongueFitInputs inputs = inputs_of(o.contours.empty() ? "surfaces" : "contours", data.files);
  inputs.registration = data.registration.to_json();

  g_stop = false;
  auto previous = std::signal(SIGINT, on_sigint);
  const tr::TongueFitResult result = vl::cli::with_flags(kFlags, [&] { return tr::fit_tongue(head, set, data.observations, opts); });
  std::signal(SIGINT, previous);

  tr::with_fitted_tongue(set, result, inputs).save(o.output);
  if (!o.report.empty()) vl::write_file_atomically(o.report, tr::tongue_fit_json(result, inputs).dump(2) + "\n");
  if (!o.report_dir.empty()) tr::write_tongue_fit_figures(o.report_dir, head, set, data.observations, result);
  for (const tr::PhonemeTongueFit& f : result.phonemes)
    std::printf("/%s/: %zu points, RMS %.3f -> %.3f mm in %d iterations, %zu points off the model\n",
                std::string(vl::arpabet(f.phoneme)).c_str(), f.points, f.rms_before_mm, f.rms_after_mm, f.iterations, f.points_unmatched);
  done(o, result.interrupted);
  return result.interrupted ? 130 : 0;  // 128 + SIGINT: the set is valid but not converged
}

/// EPG: the contact surrogate with the collision pass (tongue_epg_fit.hpp).
int run_epg(const Options& o) {
  if (o.segments.empty()) throw vl::InputError("--segments", "--epg needs --segments S (CSV or TextGrid) saying which frames are which phoneme");
  if (!o.landmarks.empty()) throw vl::InputError("--landmarks", "EPG needs no registration: its electrodes are placed on the head's palate");
  if (o.volume_weight != 0.0) throw vl::InputError("--volume-weight", "applies to contours and surfaces, not to EPG");
  tr::EpgFitOptions opts;
  opts.parameters = vl::cli::split_list(o.parameters);
  opts.fit_jaw = o.fit_jaw;
  opts.max_iterations = o.max_iterations;
  opts.stop = &g_stop;
  vl::cli::validated(opts, kFlags);
  const vl::ParameterSet set = vl::cli::load_parameter_set_option(o.params);
  const vl::epg::ElectrodeLayout layout = vl::cli::load_layout_option(o.layout);
  const vl::epg::EpgRecording recording = vl::epg::read_epg_csv(o.epg);
  const vl::Segments segments = vl::read_segments(o.segments);
  const vl::epg::SyntheticEpg epg(set, layout, {});
  if (recording.electrodes != epg.ids())
    throw vl::InputError(o.epg, "its electrode columns are not those of layout '" + layout.name + "' in layout order (give --layout)");
  const std::vector<tr::EpgTarget> targets = tr::epg_targets(recording, segments, o.epg);
  const tr::TongueFitInputs inputs = inputs_of("epg", {o.epg, o.segments});

  g_stop = false;
  auto previous = std::signal(SIGINT, on_sigint);
  const tr::EpgFitResult result = vl::cli::with_flags(kFlags, [&] { return tr::fit_tongue_to_epg(epg, set, targets, opts); });
  std::signal(SIGINT, previous);

  tr::with_epg_fitted_tongue(set, result, inputs).save(o.output);
  if (!o.report.empty()) vl::write_file_atomically(o.report, tr::epg_fit_json(result, inputs).dump(2) + "\n");
  if (!o.report_dir.empty()) tr::write_epg_fit_figures(o.report_dir, result);
  for (const tr::PhonemeEpgFit& f : result.phonemes)
    std::printf("/%s/: Dice %.3f -> %.3f in %d iterations\n", std::string(vl::arpabet(f.phoneme)).c_str(), f.dice_before, f.dice_after,
                f.iterations);
  done(o, result.interrupted);
  return result.interrupted ? 130 : 0;
}

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  auto* c = cmd.add_option("--contours", o->contours, "Traced mid-sagittal contours CSV: phoneme,point,x_mm,y_mm (or x_px,y_px with --landmarks)");
  auto* s = cmd.add_option("--surfaces", o->surfaces, "Folder of 3-D point clouds <phoneme>.ply|.obj (head mm, or with --landmarks)");
  auto* e = cmd.add_option("--epg", o->epg, "EPG CSV of a natural talker (docs/formats.md §10), with --segments");
  cmd.add_option("--segments", o->segments, "Segments CSV or TextGrid saying which EPG frames belong to which phoneme");
  cmd.add_option("--layout", o->layout, "Electrode layout of the EPG palate: reading62 (default), palatometer96 or a layout JSON file");
  c->excludes(s);
  c->excludes(e);
  s->excludes(e);
  cmd.add_option("--landmarks", o->landmarks, "Landmarks CSV name,x,y[,z]: named anatomical points in the data's coordinates");
  vl::cli::add_parameter_set_option(cmd, o->params, "Parameter set to start from and to write with the fitted tongue targets");
  cmd.add_option("--parameters", o->parameters, "Tongue parameters to fit, comma-separated (default: every tongue_* parameter)");
  cmd.add_flag("--fit-jaw", o->fit_jaw, "Also fit jaw_rotation per phoneme");
  cmd.add_option("--volume-weight", o->volume_weight, "Weight of the volume term (1: a 1 % volume change costs as much as 1 mm at one point)");
  cmd.add_option("--robust-scale", o->robust_scale_mm, "Cauchy loss on each point's error with this scale in mm (0: plain least squares)");
  cmd.add_option("--max-iterations", o->max_iterations, "Ceres iterations per phoneme");
  cmd.add_option("--report", o->report, "FIT.json to write: per phoneme RMS before/after (mm), iterations, parameters");
  cmd.add_option("--report-dir", o->report_dir, "Folder for the figures: per phoneme the mid-sagittal model, data and rays before/after (PNG, SVG)");
  cmd.add_option("-o,--output", o->output, "Trained parameter set JSON to write")->required();
  cmd.footer(
      "Landmark names: upper_incisor_edge, palate_front, palate_vault, palate_junction (midline: contours and clouds);\n"
      "upper_molar_left, upper_molar_right (clouds). Contours need two, clouds three (docs/formats.md §9).\n"
      "Ctrl-C stops the solver after its current iteration, writes the best set so far and exits 130.\n"
      "Examples:\n"
      "  visemelab fit-tongue --contours mri/contours.csv -o tongue.json --report fit.json --report-dir fit/\n"
      "  visemelab fit-tongue --contours xray_px.csv --landmarks xray_landmarks.csv -o tongue.json\n"
      "  visemelab fit-tongue --surfaces us/ --landmarks us/landmarks.csv --volume-weight 1 -o tongue.json\n"
      "  visemelab fit-tongue --epg talker.epg.csv --segments talker.TextGrid -o tongue.json --report-dir fit/");
  return [o] {
    if (o->contours.empty() && o->surfaces.empty() && o->epg.empty())
      throw vl::InputError("--contours", "give --contours C.csv, --surfaces DIR or --epg E.csv --segments S");
    if (!o->epg.empty()) return run_epg(*o);
    return run_points(*o);
  };
}

const vl::cli::Registration reg{"fit-tongue", "Fit the tongue's phoneme targets to measured tongues (contours, surfaces)", setup};

}  // namespace
