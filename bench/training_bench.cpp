// Training benchmark (bench/README.md). A generated corpus of 100 utterances (~2.5 s each,
// 30 fps, the 12 face parameters, random strings over the 39 phonemes, 1% noise) from the
// bundled baseline set, fitted from a perturbed copy:
//   - Baseline: the synthesis engine evaluates the pinned model once over the whole corpus.
//   - Stage2Fit: `train` (target, alpha, theta, peak_offset; 20% held out; 2 threads); counters:
//     Ceres iterations, held-out normalised RMS before/after, and the fit as a multiple of the
//     baseline.
//   - Stage2FitFullAutoDiff vs Stage2Fit on one parameter: the per-term Jacobian's gain.
//   - Stage1: fit-markers frames per second, against one Head::deform per frame.
// Run: build-*/bench/training_bench  (figures recorded in bench/README.md)
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "visemelab/synthesis/coarticulation.hpp"
#include "visemelab/training/fit_report.hpp"
#include "visemelab/training/synthetic_corpus.hpp"
#include "visemelab/training/trainer.hpp"
#ifdef VISEMELAB_TRAINING_HAS_HEAD
#include "visemelab/training/marker_fit.hpp"
#include "visemelab/training/synthetic_markers.hpp"
#endif

namespace {

using namespace vl;
using namespace vl::training;

const ParameterSet& truth() {
  static const ParameterSet s = ParameterSet::load(ParameterSet::bundled_path("baseline"));
  return s;
}

const Corpus& corpus() {
  static const Corpus c = [] {
    SyntheticCorpusOptions o;
    o.utterances = 100;
    for (std::size_t k = 0; k < 12; ++k) o.parameters.push_back(truth().parameters()[k].name);
    Corpus c;
    c.utterances = synthetic_utterances(truth(), o);
    c.sha256 = "generated";
    return c;
  }();
  return c;
}

double model_seconds = 0.0;  // the baseline, for the ratio

void Baseline_EvaluateModelOverCorpus(benchmark::State& state) {
  const auto model = make_coarticulation_model("cohen-massaro");
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    samples = 0;
    for (const auto& u : corpus().utterances) {
      Tracks t = model->evaluate(truth(), u.segments, u.tracks.time_s);
      benchmark::DoNotOptimize(t.values.data());
      samples += u.tracks.frames() * 12;
    }
    model_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["frames_x_params"] = static_cast<double>(samples);
}

void fit(benchmark::State& state, std::vector<std::string> parameters, JacobianMode mode) {
  const ParameterSet init = perturbed_set(truth(), 11);
  TrainOptions o;
  o.holdout_fraction = 0.2;
  o.threads = 2;
  o.jacobian = mode;
  o.parameters = std::move(parameters);
  TrainResult r{init, {}, {}, {}, 0, false, 0.0};
  const std::clock_t cpu0 = std::clock();  // process CPU time: all solver threads
  for (auto _ : state) r = train(init, corpus(), o);
  state.counters["process_cpu_s"] = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const FitReport rep = evaluate_fit(init, corpus(), r);
  state.counters["ceres_iterations"] = r.total_iterations();
  state.counters["wall_s"] = r.wall_time_s;
  state.counters["heldout_rms_before_pct"] = 100 * rep.initial_held_out.overall;
  state.counters["heldout_rms_after_pct"] = 100 * rep.trained_held_out.overall;
  state.counters["train_rms_after_pct"] = 100 * rep.trained_training.overall;
  if (model_seconds > 0) state.counters["x_model_evaluation"] = r.wall_time_s / model_seconds;
}

void Stage2Fit_12Parameters(benchmark::State& state) { fit(state, {}, JacobianMode::PerTermAutoDiff); }
void Stage2Fit_1Parameter_PerTerm(benchmark::State& state) { fit(state, {"lip_protrusion"}, JacobianMode::PerTermAutoDiff); }
void Stage2Fit_1Parameter_FullAutoDiff(benchmark::State& state) { fit(state, {"lip_protrusion"}, JacobianMode::FullAutoDiff); }

#ifdef VISEMELAB_TRAINING_HAS_HEAD
const head::Head& the_head() {
  static const head::Head h(truth());
  return h;
}

constexpr std::size_t kMarkerFrames = 30;

void Baseline_HeadDeformPerFrame(benchmark::State& state) {
  head::HeadMesh mesh = the_head().neutral();
  std::vector<double> values;
  for (const auto& p : truth().parameters()) values.push_back(p.neutral);
  for (auto _ : state) {
    values[0] += 1e-6;
    the_head().deform(values, mesh);
    benchmark::DoNotOptimize(mesh.positions_mm.data());
  }
  state.counters["deforms_per_s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

void Stage1_FitMarkers(benchmark::State& state) {
  const auto take = synthetic_marker_take(the_head(), truth(), kMarkerFrames, 0.02, 5);
  MarkerFitResult r;
  const std::clock_t cpu0 = std::clock();
  for (auto _ : state) r = fit_markers(the_head(), truth(), take.recording, take.points, {});
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  state.counters["process_cpu_s"] = cpu_s;
  state.counters["frames_per_cpu_s"] = static_cast<double>(kMarkerFrames) / cpu_s;
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(kMarkerFrames), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ceres_iterations"] = r.iterations;
}
BENCHMARK(Baseline_HeadDeformPerFrame)->UseRealTime();
BENCHMARK(Stage1_FitMarkers)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
#endif

}  // namespace

BENCHMARK(Baseline_EvaluateModelOverCorpus)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(Stage2Fit_12Parameters)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(Stage2Fit_1Parameter_PerTerm)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(Stage2Fit_1Parameter_FullAutoDiff)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
