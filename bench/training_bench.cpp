// Training benchmark (bench/README.md). A generated corpus of 100 utterances (~2.5 s each,
// 30 fps, the 12 face parameters, random strings over the 39 phonemes, 1% noise) from the
// bundled baseline set, fitted from a perturbed copy:
//   - Baseline: the synthesis engine evaluates the pinned model once over the whole corpus.
//   - Stage2Fit: `train` (target, alpha, theta, peak_offset; 20% held out; 2 threads); counters:
//     Ceres iterations, held-out normalised RMS before/after, and the fit as a multiple of the
//     baseline.
//   - Stage2FitFullAutoDiff vs Stage2Fit on one parameter: the per-term Jacobian's gain.
//   - Stage1: fit-markers frames per second on a 30-frame take (17 markers, 12 parameters), the
//     fit's path (head::VertexSubset) against the whole-mesh path (Head::deform per evaluation)
//     in the same run, with the largest difference of their tracks; then a 12,000-frame corpus
//     (100 takes of 120 frames) on the fit's path.
// Run: build-*/bench/training_bench  (figures recorded in bench/README.md)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>

#include "visemelab/common/clock.hpp"
#include "visemelab/synthesis/coarticulation.hpp"
#include "visemelab/training/fit_report.hpp"
#include "visemelab/training/synthetic_corpus.hpp"
#include "visemelab/training/trainer.hpp"
#ifdef VISEMELAB_TRAINING_HAS_HEAD
#include "visemelab/synthesis/sides.hpp"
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
    const vl::Stopwatch watch;
    samples = 0;
    for (const auto& u : corpus().utterances) {
      Tracks t = model->evaluate(truth(), u.segments, u.tracks.time_s);
      benchmark::DoNotOptimize(t.values.data());
      samples += u.tracks.frames() * 12;
    }
    model_seconds = watch.elapsed_s();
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

const SyntheticMarkerTake& marker_take() {
  static const SyntheticMarkerTake t = synthetic_marker_take(the_head(), truth(), kMarkerFrames, 0.02, 5);
  return t;
}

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

// Stage 1 over the same take: the whole-mesh path (baseline: Head::deform per cost evaluation,
// the fit before head::VertexSubset), then the fit's path; their tracks must agree.
double whole_mesh_frames_per_s = 0.0, symmetric_frames_per_s = 0.0;
MarkerFitResult whole_mesh_result;

void fit_take(benchmark::State& state, bool whole_mesh) {
  MarkerFitOptions o;
  o.deform_whole_mesh = whole_mesh;
  MarkerFitResult r;
  std::size_t fits = 0;
  const std::clock_t cpu0 = std::clock();
  const vl::Stopwatch wall;
  for (auto _ : state) {
    r = fit_markers(the_head(), truth(), marker_take().recording, marker_take().points, o);
    ++fits;
  }
  const double wall_s = wall.elapsed_s();
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double frames = static_cast<double>(kMarkerFrames * fits);
  state.counters["frames_per_s"] = frames / wall_s;
  state.counters["frames_per_cpu_s"] = frames / cpu_s;
  state.counters["ceres_iterations"] = r.iterations;
  if (!whole_mesh) symmetric_frames_per_s = frames / wall_s;
  if (whole_mesh) {
    whole_mesh_frames_per_s = frames / wall_s;
    whole_mesh_result = r;
  } else if (whole_mesh_frames_per_s > 0) {
    state.counters["x_whole_mesh"] = frames / wall_s / whole_mesh_frames_per_s;
    double worst = 0.0;  // the same tracks (the test asserts it; shown here for the record)
    for (std::size_t i = 0; i < r.tracks.values.size(); ++i)
      worst = std::max(worst, std::abs(r.tracks.values[i] - whole_mesh_result.tracks.values[i]));
    state.counters["max_track_diff"] = worst;
  }
}

void Stage1_FitMarkers_WholeMesh(benchmark::State& state) { fit_take(state, true); }
void Stage1_FitMarkers(benchmark::State& state) { fit_take(state, false); }

// The two-sided fit (fit-markers --sides): the same layout and frames, the set given per side
// (one jaw, the lips and cheeks per side: 21 parameters), a take of an asymmetric talker (each
// side walks on its own); frames/s beside Stage1_FitMarkers' in the same run.
void Stage1_FitMarkers_Sides(benchmark::State& state) {
  static const ParameterSet sided = with_sides(truth());
  static const head::Head head(sided);
  static const SyntheticMarkerTake take = synthetic_marker_take(head, sided, kMarkerFrames, 0.02, 5, MarkerLayout::BothSides);
  MarkerFitResult r;
  std::size_t fits = 0;
  const vl::Stopwatch wall;
  for (auto _ : state) {
    r = fit_markers(head, sided, take.recording, take.points, {});
    ++fits;
  }
  const double fps = static_cast<double>(kMarkerFrames * fits) / wall.elapsed_s();
  state.counters["frames_per_s"] = fps;
  state.counters["parameters"] = static_cast<double>(r.tracks.columns());
  state.counters["ceres_iterations"] = r.iterations;
  if (symmetric_frames_per_s > 0) state.counters["x_symmetric"] = fps / symmetric_frames_per_s;
}

// A corpus the size of the seed's 100 sentences: 100 takes of 120 frames (~2 s at 60 fps),
// 12,000 frames, each take fitted on its own (its own alignment), the fit's path only (the
// whole-mesh path's time for it follows from its frames/s above).
void Stage1_FitCorpus_100Takes(benchmark::State& state) {
  constexpr std::size_t kTakes = 100, kFrames = 120;
  std::vector<SyntheticMarkerTake> takes;
  for (std::size_t t = 0; t < kTakes; ++t) takes.push_back(synthetic_marker_take(the_head(), truth(), kFrames, 0.02, 100 + t));
  double residual = 0.0;
  const std::clock_t cpu0 = std::clock();
  const vl::Stopwatch wall;
  for (auto _ : state) {
    residual = 0.0;
    for (const auto& take : takes) {
      const MarkerFitResult r = fit_markers(the_head(), truth(), take.recording, take.points, {});
      for (double x : r.residual_rms_mm) residual += x;
    }
  }
  const double wall_s = wall.elapsed_s();
  const double frames = static_cast<double>(kTakes * kFrames * state.iterations());
  state.counters["frames"] = frames;
  state.counters["wall_s"] = wall_s;
  state.counters["process_cpu_s"] = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  state.counters["frames_per_s"] = frames / wall_s;
  state.counters["mean_residual_mm"] = residual / frames;
  if (whole_mesh_frames_per_s > 0) state.counters["whole_mesh_estimate_s"] = frames / whole_mesh_frames_per_s;
}

BENCHMARK(Baseline_HeadDeformPerFrame)->UseRealTime();
BENCHMARK(Stage1_FitMarkers_WholeMesh)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(Stage1_FitMarkers)->MinTime(2.0)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(Stage1_FitMarkers_Sides)->MinTime(2.0)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(Stage1_FitCorpus_100Takes)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
#endif

}  // namespace

BENCHMARK(Baseline_EvaluateModelOverCorpus)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(Stage2Fit_12Parameters)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(Stage2Fit_1Parameter_PerTerm)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(Stage2Fit_1Parameter_FullAutoDiff)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
