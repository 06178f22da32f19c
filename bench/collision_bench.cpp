// Tongue collision benchmark (seed section 4.3): the liner correcting a tongue-like cloud of
// 2,500 points whose front third is pushed 3-5 mm through the alveolar ridge and the vault,
// against the brute-force reference in the same run (every point's nearest roof triangle,
// points beyond it projected onto it: the seed's "about 40 ms" method). Also the liner's
// build (rays + voxel screen, once per head). Each timed iteration corrects a fresh copy of the
// cloud; the copy is outside the timing. Prints the medians and their ratio at the end.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include <benchmark/benchmark.h>

#include "roof_testing.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/head/liner.hpp"

namespace {

using vl::head::Liner;
using vl::head::LinerOptions;
namespace testing = vl::head::testing;

const vl::head::TriangleSet& roof() { return testing::shared_roof(); }
const Liner& liner(bool screen) { return testing::shared_liner(screen); }
/// The tongue raised and its front tipped up about a pivot at the back of the dorsum, so the
/// blade and tip press through the ridge and the front of the vault.
const std::vector<glm::vec3>& cloud() {
  static const std::vector<glm::vec3> c =
      testing::transformed(testing::tongue_cloud(50, 50), {0.0f, -4.0f, -62.0f}, {-14.0f, 0.0f, 0.0f}, {0.0f, 2.0f, 0.0f});
  return c;
}

std::vector<double> g_liner_s, g_noscreen_s, g_brute_s, g_build_s, g_head_s, g_head_brute_s;

// The real head: the baseline set's /t/ with the tip pushed past the alveolar ridge (tip height
// and advance at the ends of their ranges, the sides raised), its whole tongue before collision.
const vl::ParameterSet& baseline() {
  static const vl::ParameterSet set = vl::ParameterSet::load(vl::ParameterSet::bundled_path("baseline"));
  return set;
}
const vl::head::Head& head() {
  static const vl::head::Head h(baseline());
  return h;
}
const std::vector<glm::vec3>& head_tongue() {
  static const std::vector<glm::vec3> t = [] {
    const vl::ParameterSet& set = baseline();
    std::vector<double> v;
    for (std::size_t k = 0; k < set.parameter_count(); ++k) v.push_back(set.definition(vl::Phoneme::T, k).target);
    v[set.index_of("tongue_tip_height").value()] = 18.0;
    v[set.index_of("tongue_tip_advance").value()] = 6.0;
    v[set.index_of("tongue_body_height").value()] = 10.0;
    return testing::tongue_before_collision(head(), v);
  }();
  return t;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

template <class Correct>
void run(benchmark::State& state, std::vector<double>& times, Correct correct,
         const std::vector<glm::vec3>& (*input)() = cloud) {
  std::vector<glm::vec3> points;
  std::size_t moved = 0;
  for (auto _ : state) {
    points = input();
    const auto t0 = std::chrono::steady_clock::now();
    moved = correct(points);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(points.data());
    state.SetIterationTime(s);
    times.push_back(s);
  }
  state.counters["points"] = static_cast<double>(points.size());
  state.counters["moved"] = static_cast<double>(moved);
}

void BM_LinerBuild(benchmark::State& state) {
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    Liner l(roof(), LinerOptions{});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(&l);
    state.SetIterationTime(s);
    g_build_s.push_back(s);
  }
}
BENCHMARK(BM_LinerBuild)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_LinerCorrect(benchmark::State& state) {
  run(state, g_liner_s, [](std::vector<glm::vec3>& p) { return liner(true).correct(p); });
}
BENCHMARK(BM_LinerCorrect)->UseManualTime()->Unit(benchmark::kMicrosecond);

void BM_LinerCorrectWithoutScreen(benchmark::State& state) {
  run(state, g_noscreen_s, [](std::vector<glm::vec3>& p) { return liner(false).correct(p); });
}
BENCHMARK(BM_LinerCorrectWithoutScreen)->UseManualTime()->Unit(benchmark::kMicrosecond);

void BM_Baseline_BruteForceProjection(benchmark::State& state) {
  run(state, g_brute_s, [](std::vector<glm::vec3>& p) { return testing::project_onto_nearest(roof(), p); });
}
BENCHMARK(BM_Baseline_BruteForceProjection)->UseManualTime()->Iterations(5)->Unit(benchmark::kMillisecond);

void BM_HeadTongueAtT(benchmark::State& state) {
  run(state, g_head_s, [](std::vector<glm::vec3>& p) { return testing::correct_like_the_head(head(), p); }, head_tongue);
}
BENCHMARK(BM_HeadTongueAtT)->UseManualTime()->Unit(benchmark::kMicrosecond);

void BM_Baseline_HeadBruteForceAtT(benchmark::State& state) {
  run(state, g_head_brute_s, [](std::vector<glm::vec3>& p) { return testing::project_onto_nearest(head().roof_surface(), p); },
      head_tongue);
}
BENCHMARK(BM_Baseline_HeadBruteForceAtT)->UseManualTime()->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // Outside the timings: the roof, both liners, and how hard the cloud collides (brute force).
  liner(true);
  liner(false);
  std::size_t colliding = 0;
  double deepest = 0.0;
  for (const glm::vec3& p : cloud()) {
    const double sd = testing::signed_distance_mm(roof(), p);
    if (sd < 0.0) ++colliding;
    deepest = std::max(deepest, -sd);
  }
  const vl::head::LinerStats& s = liner(true).stats();
  std::printf("collision_bench: roof %zu triangles; liner %zu rays (%zu hit); %zu cells with candidates (%zu entries, "
              "%zu cells with one triangle); voxels %zu inside, %zu borderline, %zu outside\n"
              "cloud: %zu points, %zu beyond the roof (brute force), deepest %.2f mm\n",
              roof().triangle_count(), s.rays, s.rays_hit, s.cells_with_candidates, s.candidates, s.single_triangle_cells,
              s.voxels_inside, s.voxels_borderline, s.voxels_outside, cloud().size(), colliding, deepest);
  benchmark::RunSpecifiedBenchmarks();
  const double liner_s = median(g_liner_s), noscreen_s = median(g_noscreen_s), brute_s = median(g_brute_s);
  if (liner_s > 0.0 && brute_s > 0.0) {
    std::printf("\nmedian per cloud: liner %.1f us, liner without screen %.1f us, brute force %.2f ms; liner build %.1f ms\n"
                "ratio brute force / liner: %.0fx (target >= 100x); liner %s 0.1 ms\n",
                1e6 * liner_s, 1e6 * noscreen_s, 1e3 * brute_s, 1e3 * median(g_build_s), brute_s / liner_s,
                liner_s <= 1e-4 ? "within" : "OVER");
  }
  const double head_s = median(g_head_s), head_brute_s = median(g_head_brute_s);
  if (head_s > 0.0 && head_brute_s > 0.0) {
    std::size_t beyond = 0;
    for (const glm::vec3& p : head_tongue()) beyond += testing::signed_distance_mm(head().roof_surface(), p) < 0.0;
    std::printf("head's tongue at /t/ pushed past the ridge: %zu vertices, %zu beyond the roof; head liner %.1f us, "
                "brute force %.2f ms; ratio %.0fx (target >= 100x); liner %s 0.1 ms\n",
                head_tongue().size(), beyond, 1e6 * head_s, 1e3 * head_brute_s, head_brute_s / head_s,
                head_s <= 1e-4 ? "within" : "OVER");
  }
  benchmark::Shutdown();
  return 0;
}
