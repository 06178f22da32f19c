// Tongue-fit benchmark (bench/README.md, "Tongue fit"; seed section 4.4: about 800 ms per cycle
// of error and gradient, after a 30 s first search, in 2002).
//   - Baseline_ModelWithDerivatives: the tongue's vertices and their derivatives with respect
//     to the 9 tongue parameters (head::TongueModel::evaluate): work every cycle must do.
//   - Cycle: one evaluation of the fit's cost (errors along the rays and their exact Jacobian)
//     for a surface of about 1,000 points; counter `x_baseline` = its time over
//     the baseline's.
//   - Fit18/0, Fit18/1: fit_tongue (with its first search) over 18 phonemes' whole surfaces
//     (~1,000 points each) and upper surfaces (~500 points each; 0.2 mm noise,
//     hidden shapes up to a quarter of each range from the targets); counters: mean iterations,
//     worst RMS after over its noise floor, and the fit's time in baseline evaluations.
// Run: bash scripts/bench.sh tongue_fit
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "visemelab/common/clock.hpp"
#include "visemelab/head/tongue_model.hpp"
#include "visemelab/training/synthetic_tongue.hpp"
#include "visemelab/training/tongue_fit.hpp"

namespace {

using namespace vl;
using namespace vl::training;

const ParameterSet& set() {
  static const ParameterSet s = ParameterSet::load(ParameterSet::bundled_path("baseline"));
  return s;
}
const head::Head& head() {
  static const head::Head h(set());
  return h;
}
const head::TongueModel& model() {
  static const head::TongueModel m(head());
  return m;
}
std::vector<std::size_t> tongue_indices() {
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < set().parameter_count(); ++k)
    if (set().parameters()[k].name.rfind("tongue_", 0) == 0) idx.push_back(k);
  return idx;
}
/// About 1,000 points: the whole surface (2,090 vertices) with half of them missing; or the
/// upper surface (ultrasound) with 30 % missing.
std::vector<glm::dvec3> cloud(const std::vector<double>& values, std::mt19937_64& rng, TongueDataKind kind = TongueDataKind::Surface) {
  SyntheticTongueOptions o;
  o.missing_fraction = kind == TongueDataKind::Surface ? 0.52 : 0.3;
  return synthetic_tongue_points(model(), values, kind, o, rng);
}

double baseline_s = 0.0;

void Baseline_ModelWithDerivatives(benchmark::State& state) {
  const std::vector<std::size_t> idx = tongue_indices();
  std::vector<double> v;
  for (const ParameterSpec& p : set().parameters()) v.push_back(p.neutral);
  std::vector<glm::dvec3> p, dp;
  const Stopwatch watch;
  std::size_t n = 0;
  for (auto _ : state) {
    model().evaluate(v, idx, p, dp);
    benchmark::DoNotOptimize(dp.data());
    ++n;
  }
  baseline_s = watch.elapsed_s() / static_cast<double>(n);
  state.counters["vertices"] = static_cast<double>(model().vertex_count());
}
BENCHMARK(Baseline_ModelWithDerivatives)->Unit(benchmark::kMillisecond);

void Cycle(benchmark::State& state) {
  std::mt19937_64 rng(7);
  const Phoneme t = phoneme_from_arpabet("t").value();
  const std::vector<double> truth = hidden_tongue_values(set(), t, 0.25, rng);
  const std::vector<glm::dvec3> pts = cloud(truth, rng);
  const std::vector<double> start = set().targets(t);
  const std::vector<std::size_t> idx = tongue_indices();
  std::vector<double> r, j;
  const glm::dvec3 origin = default_tongue_fit_origin_mm(model(), set());
  const Stopwatch watch;
  std::size_t n = 0;
  for (auto _ : state) {
    tongue_fit_cycle(model(), start, idx, origin, pts, r, j);
    benchmark::DoNotOptimize(j.data());
    ++n;
  }
  const double cycle_s = watch.elapsed_s() / static_cast<double>(n);
  state.counters["points"] = static_cast<double>(pts.size());
  state.counters["x_baseline"] = baseline_s > 0 ? cycle_s / baseline_s : 0.0;
  state.counters["seed_800ms_over_this"] = 0.8 / cycle_s;
}
BENCHMARK(Cycle)->Unit(benchmark::kMillisecond);

void Fit18(benchmark::State& state) {
  // The seed's ultrasound set: 18 phonemes.
  const char* names[] = {"iy", "ih", "eh", "ae", "aa", "ao", "uw", "uh", "ah", "er", "t", "d", "k", "g", "s", "sh", "l", "r"};
  std::mt19937_64 rng(18);
  std::vector<TongueObservation> obs;
  std::vector<std::vector<double>> truth;
  for (const char* n : names) {
    const Phoneme ph = phoneme_from_arpabet(n).value();
    truth.push_back(hidden_tongue_values(set(), ph, 0.25, rng));
    obs.push_back({ph, cloud(truth.back(), rng, state.range(0) == 0 ? TongueDataKind::Surface : TongueDataKind::UpperSurface), n});
  }
  TongueFitResult r;
  const Stopwatch watch;
  std::size_t runs = 0;
  for (auto _ : state) {
    r = fit_tongue(head(), set(), obs, {});
    ++runs;
  }
  const double fit_s = watch.elapsed_s() / static_cast<double>(runs);
  double iterations = 0.0, worst = 0.0, points = 0.0;
  for (std::size_t k = 0; k < r.phonemes.size(); ++k) {
    iterations += r.phonemes[k].iterations;
    points += static_cast<double>(obs[k].points_mm.size());
    // The floor: the RMS at the truth over the rays that meet the tongue (as the fit's RMS is).
    std::size_t missed = 0;
    const std::vector<double> e = tongue_point_errors_mm(model(), truth[k], r.origin_mm, obs[k].points_mm, &missed);
    double s = 0.0;
    for (double x : e) s += x * x;
    const double ratio = r.phonemes[k].rms_after_mm / std::sqrt(s / static_cast<double>(e.size() - missed));
    if (ratio > 1.2) std::fprintf(stderr, "/%s/: RMS %.3f mm, %.2fx its floor\n", names[k], r.phonemes[k].rms_after_mm, ratio);
    worst = std::max(worst, ratio);
  }
  state.counters["fit_s"] = fit_s;
  state.counters["mean_iterations"] = iterations / static_cast<double>(r.phonemes.size());
  state.counters["mean_points"] = points / static_cast<double>(r.phonemes.size());
  state.counters["worst_rms_over_floor"] = worst;
  state.counters["x_baseline"] = baseline_s > 0 ? fit_s / baseline_s : 0.0;
}
// Arg 0: whole-surface clouds; 1: upper-surface (ultrasound) clouds.
BENCHMARK(Fit18)->Unit(benchmark::kSecond)->Iterations(1)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
