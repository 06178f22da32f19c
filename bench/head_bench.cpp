// Head benchmarks: build (start-up cost), deform and the tongue volume (per-frame costs), with
// a baseline measured in the same run: copying the mesh's positions and normals, which any
// per-frame update must at least write.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "visemelab/head/head.hpp"

namespace {

const vl::ParameterSet& set() {
  static const vl::ParameterSet s = vl::ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return s;
}
const vl::head::Head& head() {
  static const vl::head::Head h(set());
  return h;
}

void BM_HeadBuild(benchmark::State& state) {
  for (auto _ : state) {
    vl::head::Head h(set());
    benchmark::DoNotOptimize(h.neutral().positions_mm.data());
  }
}
BENCHMARK(BM_HeadBuild)->Unit(benchmark::kMillisecond);

// Every parameter between its min and max, changing each frame (as a track does).
void BM_Deform(benchmark::State& state) {
  vl::head::HeadMesh mesh = head().neutral();
  std::vector<double> values(set().parameter_count());
  int frame = 0;
  for (auto _ : state) {
    const double phase = 0.5 + 0.5 * std::sin(0.1 * frame++);
    for (std::size_t k = 0; k < values.size(); ++k) {
      const auto& p = set().parameters()[k];
      values[k] = p.min + phase * (p.max - p.min);
    }
    head().deform(values, mesh);
    benchmark::DoNotOptimize(mesh.positions_mm.data());
  }
  state.counters["vertices"] = static_cast<double>(mesh.positions_mm.size());
  state.counters["triangles"] = static_cast<double>(mesh.triangle_count());
}
BENCHMARK(BM_Deform)->Unit(benchmark::kMicrosecond);

// The tongue's volume of a deformed mesh (divergence theorem over its ~4,200 triangles), as a
// per-frame check or fitting term would compute it.
void BM_TongueVolume(benchmark::State& state) {
  const vl::head::HeadMesh& mesh = head().neutral();
  for (auto _ : state) benchmark::DoNotOptimize(vl::head::tongue_volume_mm3(head(), mesh));
}
BENCHMARK(BM_TongueVolume)->Unit(benchmark::kMicrosecond);

void BM_BaselineCopyPositionsAndNormals(benchmark::State& state) {
  const vl::head::HeadMesh& src = head().neutral();
  vl::head::HeadMesh mesh = src;
  for (auto _ : state) {
    std::copy(src.positions_mm.begin(), src.positions_mm.end(), mesh.positions_mm.begin());
    std::copy(src.normals.begin(), src.normals.end(), mesh.normals.begin());
    benchmark::DoNotOptimize(mesh.positions_mm.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BaselineCopyPositionsAndNormals)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
