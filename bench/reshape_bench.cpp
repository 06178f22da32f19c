// Reshape benchmarks (seed section 6): reshaping the canonical head to a scan-sized target
// (555,264 triangles: the canonical outer surface subdivided twice and reproportioned,
// reshape_testing.hpp), the binary PLY and the OBJ read through OpenMesh, and the reshape itself; with a
// baseline measured in the same run: one pass over the target's triangles computing each one's
// normal (what any method that looks at every triangle once must at least do). And the
// per-frame cost of speaking with a talker's shape: deform() of a reshaped head against the
// canonical head's, same run.
#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include "reshape_testing.hpp"
#include "visemelab/reshape/reshape.hpp"

namespace {

namespace rs = vl::reshape;

const vl::ParameterSet& set() {
  static const vl::ParameterSet s = vl::ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return s;
}
const vl::head::Head& canonical() {
  static const vl::head::Head h(set());
  return h;
}
const rs::testing::Target& target() {
  static const rs::testing::Target t = rs::testing::deformed_target(canonical(), rs::testing::proportioned_deformation(), 2);
  return t;
}
bool ply_written = false;
const std::filesystem::path& target_ply() {
  static const std::filesystem::path p = [] {
    ply_written = true;
    const auto path = std::filesystem::temp_directory_path() / ("vl_reshape_bench_" + std::to_string(::getpid()) + ".ply");
    rs::write_target_mesh(path, target().mesh);
    return path;
  }();
  return p;
}

void BM_BaselineOnePassOverTheTriangles(benchmark::State& state) {
  const rs::TargetMesh& m = target().mesh;
  for (auto _ : state) {
    glm::dvec3 sum(0.0);
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const glm::dvec3 &a = m.positions[m.indices[t]], &b = m.positions[m.indices[t + 1]], &c = m.positions[m.indices[t + 2]];
      sum += glm::normalize(glm::cross(b - a, c - a));
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["triangles"] = static_cast<double>(m.triangle_count());
}
BENCHMARK(BM_BaselineOnePassOverTheTriangles)->Unit(benchmark::kMillisecond);

void BM_ReadTargetPly(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(rs::read_target_mesh(target_ply()).positions.data());
}
BENCHMARK(BM_ReadTargetPly)->Unit(benchmark::kMillisecond);

bool obj_written = false;
const std::filesystem::path& target_obj() {
  static const std::filesystem::path p = [] {
    obj_written = true;
    const auto path = std::filesystem::temp_directory_path() / ("vl_reshape_bench_" + std::to_string(::getpid()) + ".obj");
    rs::write_target_mesh(path, target().mesh);
    return path;
  }();
  return p;
}
void BM_ReadTargetObj(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(rs::read_target_mesh(target_obj()).positions.data());
}
BENCHMARK(BM_ReadTargetObj)->Unit(benchmark::kMillisecond);

void BM_Reshape(benchmark::State& state) {
  for (auto _ : state) {
    const rs::ReshapeResult r = rs::reshape(canonical(), target().mesh, target().landmarks, {"bench.ply", "bench.json"});
    benchmark::DoNotOptimize(r.positions_mm.data());
  }
  state.counters["triangles"] = static_cast<double>(target().mesh.triangle_count());
}
BENCHMARK(BM_Reshape)->Unit(benchmark::kMillisecond);

// Every parameter between its min and max, changing each frame (as head_bench's BM_Deform).
void deform_frames(benchmark::State& state, const vl::head::Head& h) {
  vl::head::HeadMesh mesh = h.neutral();
  std::vector<double> values(set().parameter_count());
  int frame = 0;
  for (auto _ : state) {
    const double phase = 0.5 + 0.5 * std::sin(0.1 * frame++);
    for (std::size_t k = 0; k < values.size(); ++k) values[k] = set().parameters()[k].min + phase * (set().parameters()[k].max - set().parameters()[k].min);
    h.deform(values, mesh);
    benchmark::DoNotOptimize(mesh.positions_mm.data());
  }
}
void BM_DeformCanonical(benchmark::State& state) { deform_frames(state, canonical()); }
BENCHMARK(BM_DeformCanonical)->Unit(benchmark::kMicrosecond);
void BM_DeformTalker(benchmark::State& state) {
  static const vl::head::Head talker = [] {
    const rs::ReshapeResult r = rs::reshape(canonical(), target().mesh, target().landmarks, {"bench.ply", "bench.json"});
    auto shape = std::make_shared<vl::head::HeadShape>();
    shape->positions_mm = r.positions_mm;
    shape->topology_sha256 = canonical().topology_sha256();
    vl::head::HeadOptions o;
    o.shape = shape;
    return vl::head::Head(set(), o);
  }();
  deform_frames(state, talker);
}
BENCHMARK(BM_DeformTalker)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  // --write-target DIR: write the target (target.obj, target.ply, landmarks.json) for
  // bench/reshape_bench.sh to time `visemelab reshape` on, and stop.
  if (argc == 3 && std::string(argv[1]) == "--write-target") {
    const std::filesystem::path dir(argv[2]);
    std::filesystem::create_directories(dir);
    rs::write_target_mesh(dir / "target.obj", target().mesh);
    rs::write_target_mesh(dir / "target.ply", target().mesh);
    rs::write_landmarks(dir / "landmarks.json", target().landmarks);
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  if (ply_written) std::filesystem::remove(target_ply(), ec);
  if (obj_written) std::filesystem::remove(target_obj(), ec);
  return 0;
}
