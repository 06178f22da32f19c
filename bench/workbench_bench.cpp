// Workbench benchmark: the cost of one slider step in `visemelab workbench` before the picture is
// new, measured offscreen (EGL) as the window draws it: EditSession::set_value as a drag's step,
// then tutor::Scene::draw_tiled of the four views at the phoneme's targets and the EPG contacts.
// Baseline, same run: one view drawn (the tutor's picture of a sound). And saving: the edited set
// written by EditSession::save (patch the loaded document, read it back, write atomically)
// against ParameterSet::save of the same set.
#include <filesystem>
#include <string>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "visemelab/render/gl_context.hpp"
#include "visemelab/tutor/scene.hpp"
#include "visemelab/workbench/edit_session.hpp"

namespace {

namespace wb = vl::workbench;
using vl::tutor::TutorView;

const std::vector<vl::tutor::ViewChoice> kFour = {{TutorView::SideCut, true}, {TutorView::Front, true}, {TutorView::Top, false}, {TutorView::Side, true}};

struct Fixture {
  vl::render::OffscreenContext gl;
  wb::EditSession session = wb::EditSession::open(vl::ParameterSet::bundled_path("baseline"));
  vl::tutor::Scene scene{session.set(), [] {
                           vl::tutor::SceneOptions o;
                           o.view_width_px = 480;
                           o.view_height_px = 320;
                           return o;
                         }()};
};
Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_BaselineOneView(benchmark::State& state) {
  Fixture& f = fixture();
  const std::vector<double> values = f.session.set().targets(vl::Phoneme::T);
  for (auto _ : state) benchmark::DoNotOptimize(f.scene.draw(values, {TutorView::SideCut, true}).rgb.data());
}
BENCHMARK(BM_BaselineOneView)->Unit(benchmark::kMillisecond);

void BM_SliderStepFourViews(benchmark::State& state) {
  Fixture& f = fixture();
  const std::size_t k = f.session.set().index_of("tongue_tip_height").value();
  double v = 10.0;
  for (auto _ : state) {
    v = v >= 17.0 ? 10.0 : v + 0.25;
    f.session.set_value(vl::Phoneme::T, k, wb::Field::Target, v, /*continuing=*/true);
    const std::vector<double> values = f.session.set().targets(vl::Phoneme::T);
    benchmark::DoNotOptimize(f.scene.draw_tiled(values, kFour, 2).rgb.data());
    benchmark::DoNotOptimize(f.scene.contacts(values).size());
  }
}
BENCHMARK(BM_SliderStepFourViews)->Unit(benchmark::kMillisecond);

std::filesystem::path out_path(const char* what) {
  return std::filesystem::temp_directory_path() / ("workbench-bench-" + std::string(what) + "-" + std::to_string(::getpid()) + ".json");
}

void BM_BaselineParameterSetSave(benchmark::State& state) {
  Fixture& f = fixture();
  const std::filesystem::path p = out_path("set");
  for (auto _ : state) f.session.set().save(p);
  std::filesystem::remove(p);
}
BENCHMARK(BM_BaselineParameterSetSave)->Unit(benchmark::kMillisecond);

void BM_EditSessionSave(benchmark::State& state) {
  wb::EditSession s = wb::EditSession::open(vl::ParameterSet::bundled_path("baseline"));
  const std::size_t k = s.set().index_of("jaw_rotation").value();
  const std::filesystem::path p = out_path("session");
  double v = 5.0;
  for (auto _ : state) {
    v = v >= 20.0 ? 5.0 : v + 1.0;
    s.set_value(vl::Phoneme::AA, k, wb::Field::Target, v);  // one edit, so that each save writes a change
    s.save(p);
  }
  std::filesystem::remove(p);
}
BENCHMARK(BM_EditSessionSave)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
