// visemelab-requires: vl_training vl_head
// `visemelab fit-markers`: marker positions -> control-parameter tracks (stage 1, seed
// section 7). Glue over vl_training (marker_fit.hpp); formats in docs/formats.md.
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <sstream>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "parameter_set_option.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/synthesis/sides.hpp"
#include "visemelab/training/marker_fit.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_sigint(int) { g_stop = true; }  // only sets a lock-free flag: signal-safe

struct Options {
  std::string markers, points, params, output, reference, parameters;
  int max_iterations = 50;
  bool sides = false;
  bool quiet = false;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("--markers", o->markers, "MARKERS.csv: time_s,marker,x_mm,y_mm,z_mm (one row per marker per frame)")->required();
  cmd.add_option("--points", o->points, "POINTS.json: each marker's head vertex or triangle point, normal offset, reference flag")->required();
  cmd.add_option("--reference-markers", o->reference, "Markers that remove head motion, comma-separated (default: POINTS.json's \"reference\")");
  vl::cli::add_parameter_set_option(cmd, o->params, "Parameter set JSON (its parameters, ranges and neutral)");
  cmd.add_option("--parameters", o->parameters, "Parameters to fit (default: every parameter that moves a fitted marker)");
  cmd.add_option("--max-iterations", o->max_iterations, "Ceres iterations per frame");
  cmd.add_option("-o,--output", o->output, "Tracks CSV to write; per-frame residuals go to <name>.residuals.csv")->required();
  cmd.add_flag("--sides", o->sides,
               "Fit the two sides apart (seed section 7): the set's lip and cheek parameters become <name>_left and "
               "<name>_right (one jaw), so the tracks have a column per side; train such tracks with `train --sides`");
  cmd.add_flag("--quiet", o->quiet, "No progress on stderr");
  cmd.footer(
      "The first frame is taken as rest (aligned to the neutral head). Ctrl-C keeps the frames done.\n"
      "Example:\n"
      "  visemelab fit-markers --markers take1.csv --points points.json --reference-markers h1,h2,h3,h4 -o take1.tracks.csv\n"
      "  visemelab fit-markers --sides --markers take1.csv --points points.json -o take1.sides.tracks.csv");
  return [o] {
    namespace tr = vl::training;
    const vl::ParameterSet loaded = vl::cli::load_parameter_set_option(o->params);
    const vl::ParameterSet set = o->sides ? vl::cli::with_flags({{"sides", "--sides"}}, [&] { return vl::with_sides(loaded); }) : loaded;
    const tr::MarkerRecording rec = tr::read_markers_csv(o->markers);
    const tr::MarkerPoints points = tr::read_marker_points(o->points);
    const vl::head::Head head(set);
    tr::MarkerFitOptions opts;
    opts.reference_markers = vl::cli::split_list(o->reference);
    opts.parameters = vl::cli::split_list(o->parameters);
    opts.max_iterations = o->max_iterations;
    opts.stop = &g_stop;
    vl::StderrProgress progress("fit-markers", 0, o->quiet);  // notes only: "fit-markers: frame 30/300 ..."
    opts.progress = &progress;
    auto previous = std::signal(SIGINT, on_sigint);
    const tr::MarkerFitResult r =
        vl::cli::with_flags({{"reference_markers", "--reference-markers"},
                             {"parameters", "--parameters"},
                             {"max_iterations", "--max-iterations"}},
                            [&] { return tr::fit_markers(head, set, rec, points, opts); });
    std::signal(SIGINT, previous);
    const auto residuals = tr::residuals_path_for(o->output);
    vl::write_tracks_csv(o->output, r.tracks);
    tr::write_marker_residuals_csv(residuals, r);
    double mean = 0.0;
    for (double x : r.residual_rms_mm) mean += x;
    std::cerr << "wrote " << o->output << " (" << r.tracks.frames() << " frames, " << r.tracks.columns() << " parameters) and "
              << residuals.string() << "; mean residual " << mean / std::max<std::size_t>(1, r.residual_rms_mm.size()) << " mm, "
              << r.iterations << " Ceres iterations, alignment scale " << r.alignment.scale
              << (r.interrupted ? " (interrupted)" : "") << "\n";
    return r.interrupted ? 130 : 0;
  };
}

const vl::cli::Registration reg{"fit-markers", "Fit control-parameter tracks to 3-D marker positions (stage 1 of training)", setup};

}  // namespace
