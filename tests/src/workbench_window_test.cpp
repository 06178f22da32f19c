// `visemelab workbench` under Xvfb, driven as a modeller would (xdotool clicks and keys), judged
// on the files it saves, the events it prints and screenshots of its window:
//   - on the baseline set, one slider clicked and Ctrl+S: the saved JSON differs from the baseline
//     in exactly that value (every other line byte for byte) and loads; the head is live (the top
//     view's yellow tongue-palate contact at /t/ goes when its tongue tip is lowered);
//   - undo takes the edit back; Escape with unsaved edits is refused once, and nothing is written;
//   - traced contours of a hidden /k/ shown over the head (cyan points in the side cut) and fitted
//     with F: the RMS falls, the fit is one undoable step, the saved set differs only in /k/'s
//     tongue targets;
//   - a word played with Space (through a JACK dummy server) runs from its first frame to its last,
//     its speech sounding for the word's duration;
//   - bad input (a broken set, a contour file with a bad phoneme, no display) is refused before the
//     window opens, naming the file and line, and nothing is written.
// Each screenshot is written to the test's folder to be looked at.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <sstream>
#include <thread>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/head/tongue_model.hpp"
#include "visemelab/render/image.hpp"
#include "visemelab/synthesis/parameter_set.hpp"
#include "visemelab/test/desktop.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/training/synthetic_tongue.hpp"

namespace vl::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kCli = VISEMELAB_CLI;
const fs::path kBaseline = fs::path(VISEMELAB_SOURCE_DIR) / "data/parameter_sets/baseline.json";
// The test display is 1280x1024: a window that fits it, four views of 370x270.
constexpr int kViewW = 370, kViewH = 270, kPanel = 480;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// Every leaf of a JSON document by its path ("segments/t/tongue_tip_height/target").
void flatten(const json& j, const std::string& path, std::map<std::string, json>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten(it.value(), path + "/" + it.key(), out);
  } else {
    out[path] = j;
  }
}
std::map<std::string, std::pair<json, json>> differences(const fs::path& a, const fs::path& b) {
  std::map<std::string, json> fa, fb;
  flatten(json::parse(read_file(a)), "", fa);
  flatten(json::parse(read_file(b)), "", fb);
  std::map<std::string, std::pair<json, json>> out;
  for (const auto& [k, v] : fa)
    if (!fb.count(k) || fb[k] != v) out[k] = {v, fb.count(k) ? fb[k] : json()};
  for (const auto& [k, v] : fb)
    if (!fa.count(k)) out[k] = {json(), v};
  return out;
}

class WorkbenchWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fresh_dir(std::string("workbench_window_") + info->name());
    display_ = std::make_unique<VirtualDisplay>();
  }

  std::unique_ptr<Process> start(std::vector<std::string> args, const std::string& name) {
    std::vector<std::string> argv = {kCli, "workbench", "--no-audio", "--events", "-", "--window", "1240x900", "--size",
                                     std::to_string(kViewW) + "x" + std::to_string(kViewH)};
    argv.insert(argv.end(), args.begin(), args.end());
    return std::make_unique<Process>(argv, Env{{"DISPLAY", display_->name()}}, /*capture_stdout=*/true, dir_ / (name + ".stderr"));
  }

  /// The slider frame of `parameter` in the latest layout: x, y, width, height.
  static std::array<int, 4> slider(const json& layout, const std::string& parameter) {
    for (const json& s : layout["sliders"])
      if (s["parameter"] == parameter) return {int(s["frame"][0]), int(s["frame"][1]), int(s["frame"][2]), int(s["frame"][3])};
    ADD_FAILURE() << "no slider for " << parameter << " in " << layout.dump();
    return {0, 0, 1, 1};
  }

  render::Image shot(Typist& kb, const std::string& name) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the picture presented
    const fs::path png = dir_ / (name + ".png");
    screenshot(display_->name(), kb.window_id(), png);
    return render::read_png(png);
  }

  /// Pixels matching `is` in view `index` (0 side cut, 1 front, 2 top, 3 side: two a row, right
  /// of the sliders, 8 px in), in its rows from y0 to y1 (fractions of its height).
  template <typename F>
  static int count_in_view(const render::Image& s, int index, F is, double y0 = 0, double y1 = 1) {
    const int left = kPanel + 8 + (index % 2) * (kViewW + 8), top = 8 + (index / 2) * (kViewH + 8);
    int n = 0;
    for (int y = top + int(y0 * kViewH); y < top + int(y1 * kViewH) && y < s.height_px; ++y)
      for (int x = left; x < left + kViewW && x < s.width_px; ++x) n += is(s.pixel(x, y));
    return n;
  }
  static bool yellow(const std::uint8_t* p) { return p[0] > 200 && p[1] > 170 && p[2] < 60; }
  static bool cyan(const std::uint8_t* p) { return p[0] < 110 && p[1] > 170 && p[2] > 200; }

  fs::path dir_;
  std::unique_ptr<VirtualDisplay> display_;
};

TEST_F(WorkbenchWindow, OneSliderMovedAndSavedChangesExactlyThatValue) {
  const fs::path out = dir_ / "edited.json";
  auto wb = start({"-o", out.string()}, "slider");
  EventFollower ev(*wb);
  const json ready = ev.wait_for("workbench_ready", 60);
  EXPECT_EQ(ready["phoneme"], "t");
  EXPECT_EQ(ready["save_path"], out.string());
  EXPECT_EQ(ready["sliders"].size(), ParameterSet::load(kBaseline).parameter_count());
  Typist kb(display_->name(), "visemelab workbench");
  const render::Image before = shot(kb, "before");
  // A fifth of the way along tongue_tip_height: the tip well below the ridge.
  const auto [x, y, w, h] = slider(ready, "tongue_tip_height");
  kb.click(x + w / 5, y + h / 2);
  const json edited = ev.wait_for("edited", 30);
  EXPECT_EQ(edited["parameter"], "tongue_tip_height");
  EXPECT_EQ(edited["field"], "target");
  EXPECT_EQ(edited["before"], 15.0);
  const double after = edited["after"];
  EXPECT_LT(after, 5.0);
  ev.wait_for("shown", 30, [](const json& j) { return j["modified"] == true; });
  const render::Image lowered = shot(kb, "after");
  // The front third of the top view: the tip's contact on the ridge (the sides' stays behind it).
  const int contact_before = count_in_view(before, 2, yellow, 0, 0.35), contact_after = count_in_view(lowered, 2, yellow, 0, 0.35);
  std::printf("tongue_tip_height of /t/ 15 -> %.2f mm: contact pixels in the top view's front third %d -> %d\n", after,
              contact_before, contact_after);
  EXPECT_GT(contact_before, 800);
  EXPECT_LT(contact_after, contact_before / 10);

  kb.key("ctrl+s");
  const json saved = ev.wait_for("saved", 30);
  EXPECT_EQ(saved["changes"], 1);
  kb.key("Escape");
  EXPECT_EQ(wb->wait(15), 0);

  // Exactly that value differs, and every other line of the file is the baseline's.
  const auto diff = differences(kBaseline, out);
  ASSERT_EQ(diff.size(), 1u);
  EXPECT_EQ(diff.begin()->first, "/segments/t/tongue_tip_height/target");
  EXPECT_EQ(diff.begin()->second.first, 15.0);
  EXPECT_EQ(diff.begin()->second.second, after);
  const auto a = lines_of(read_file(kBaseline)), b = lines_of(read_file(out));
  ASSERT_EQ(a.size(), b.size());
  int differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += a[i] != b[i];
  EXPECT_EQ(differing, 1);
  const ParameterSet loaded = ParameterSet::load(out);
  EXPECT_EQ(loaded.definition(Phoneme::T, loaded.index_of("tongue_tip_height").value()).target, after);
}

TEST_F(WorkbenchWindow, UndoAndUnsavedEditsAreNotLostToOneEscape) {
  const fs::path out = dir_ / "never.json";
  auto wb = start({"-o", out.string(), "--phoneme", "aa"}, "undo");
  EventFollower ev(*wb);
  const json ready = ev.wait_for("workbench_ready", 60);
  EXPECT_EQ(ready["phoneme"], "aa");
  Typist kb(display_->name(), "visemelab workbench");
  const auto [x, y, w, h] = slider(ready, "jaw_rotation");
  kb.click(x + w / 2, y + h / 2);
  const json edited = ev.wait_for("edited", 30);
  EXPECT_EQ(edited["parameter"], "jaw_rotation");
  EXPECT_EQ(edited["steps"], 1);
  kb.key("ctrl+z");
  const json undone = ev.wait_for("undone", 30);
  EXPECT_EQ(undone["step"], "jaw_rotation of /aa/");
  EXPECT_EQ(undone["steps"], 0);
  ev.wait_for("shown", 30, [](const json& j) { return j["modified"] == false; });
  kb.key("ctrl+y");
  EXPECT_EQ(ev.wait_for("redone", 30)["steps"], 1);
  kb.key("Escape");
  EXPECT_EQ(ev.wait_for("quit_refused", 30)["changes"], 1);
  shot(kb, "quit-refused");
  EXPECT_TRUE(wb->running());
  kb.key("Escape");
  EXPECT_EQ(wb->wait(15), 0);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(WorkbenchWindow, ContoursShownOverTheHeadAndFittedFromThePanel) {
  // A traced contour of /k/ at a hidden shape (training's synthetic data: the answer is known).
  const ParameterSet set = ParameterSet::load(kBaseline);
  const head::Head head(set);
  const head::TongueModel model(head);
  std::mt19937_64 rng(11);
  const Phoneme k = phoneme_from_arpabet("k").value();
  const std::vector<glm::dvec3> pts = training::synthetic_tongue_points(model, training::hidden_tongue_values(set, k, 0.25, rng),
                                                                        training::TongueDataKind::Contour, {}, rng);
  std::string csv = "phoneme,point,x_mm,y_mm\n";
  for (std::size_t i = 0; i < pts.size(); ++i) csv += "k," + std::to_string(i) + "," + std::to_string(pts[i].z) + "," + std::to_string(pts[i].y) + "\n";
  const fs::path contours = dir_ / "mri.csv", out = dir_ / "fitted.json";
  write_file_atomically(contours, csv);

  auto wb = start({"--phoneme", "k", "--contours", contours.string(), "-o", out.string()}, "fit");
  EventFollower ev(*wb);
  ev.wait_for("workbench_ready", 60);
  const json shown = ev.wait_for("shown", 30);
  EXPECT_EQ(shown["overlay_points"], pts.size());
  Typist kb(display_->name(), "visemelab workbench");
  const render::Image s = shot(kb, "contours-k");
  const int cyan_cut = count_in_view(s, 0, cyan);
  std::printf("contour of /k/: %zu points, cyan pixels in the side cut %d\n", pts.size(), cyan_cut);
  EXPECT_GT(cyan_cut, 5 * static_cast<int>(pts.size()));
  kb.key("o");  // the overlay off: the cyan was the points'
  ev.wait_for("shown", 30, [](const json& j) { return j["overlay_points"] == 0; });
  const int cyan_off = count_in_view(shot(kb, "contours-k-hidden"), 0, cyan);
  std::printf("  with the overlay off: %d\n", cyan_off);
  EXPECT_LT(cyan_off, 20);
  kb.key("o");

  kb.key("f");
  ev.wait_for("fit_started", 30);
  const json fit = ev.wait_for("fit_done", 300);
  ASSERT_EQ(fit["phonemes"].size(), 1u);
  const double rms_before = fit["phonemes"][0]["before"], rms_after = fit["phonemes"][0]["after"];
  std::printf("fit from the panel: /k/ RMS %.3f -> %.3f mm, %d targets\n", rms_before, rms_after, int(fit["changes"]));
  EXPECT_EQ(fit["measure"], "RMS mm");
  EXPECT_LT(rms_after, rms_before);
  EXPECT_LT(rms_after, 0.5);
  EXPECT_EQ(fit["steps"], 1);
  ev.wait_for("shown", 30, [](const json& j) { return j["modified"] == true; });
  shot(kb, "contours-k-fitted");
  kb.key("ctrl+s");
  ev.wait_for("saved", 30);
  kb.key("Escape");
  EXPECT_EQ(wb->wait(15), 0);
  const auto diff = differences(kBaseline, out);
  EXPECT_EQ(diff.size(), std::size_t(fit["changes"]));
  for (const auto& [path, values] : diff) EXPECT_EQ(path.rfind("/segments/k/tongue_", 0), 0u) << path;
}

TEST_F(WorkbenchWindow, AWordPlaysWithItsSpeechFromItsFirstFrameToItsLast) {
  // Through a JACK dummy server (real-time paced, no sound card), as the tutor's window test.
  JackDummy jack(dir_);
  Env env = jack.env();
  env["DISPLAY"] = display_->name();
  Process wb({kCli, "workbench", "--audio-device", "jack", "--events", "-", "--window", "1240x900", "--size",
              std::to_string(kViewW) + "x" + std::to_string(kViewH), "--word", "sash"},
             env, /*capture_stdout=*/true, dir_ / "play.stderr");
  EventFollower ev(wb);
  ev.wait_for("workbench_ready", 60);
  Typist kb(display_->name(), "visemelab workbench");
  kb.key("space");
  const json started = ev.wait_for("playback_start", 60);
  EXPECT_EQ(started["word"], "sash");
  EXPECT_TRUE(started["audio"].get<bool>());
  const json ended = ev.wait_for("playback_end", 60);
  std::printf("sash: %d frames, the speech %.3f s of the word's %.3f s\n", int(ended["frames"]), ended.value("audio_duration_s", 0.0),
              ended["word_duration_s"].get<double>());
  EXPECT_EQ(ended["frames"], started["frames"]);
  EXPECT_GT(int(started["frames"]), 10);
  EXPECT_TRUE(ended["audio_complete"].get<bool>());
  // To within about a JACK period (1024 frames at 22,050 Hz, 46 ms).
  EXPECT_NEAR(ended["audio_duration_s"].get<double>(), ended["word_duration_s"].get<double>(), 0.046);
  kb.key("Escape");
  EXPECT_EQ(wb.wait(15), 0);
}

TEST(WorkbenchCli, BadInputIsRefusedBeforeTheWindowNamingTheFileAndLine) {
  const fs::path dir = fresh_dir("workbench_cli");
  const fs::path bad_set = dir / "bad.json";
  std::string text = read_file(kBaseline);
  text.replace(text.find("\"alpha\": 1.0"), 12, "\"alpha\": -1.0");
  write_file_atomically(bad_set, text);
  const RunResult r1 = run_program({kCli, "workbench", "--no-audio", "--params", bad_set.string()}, {{"DISPLAY", ""}});
  EXPECT_EQ(r1.exit_code, 2);
  EXPECT_NE(r1.output.find(bad_set.string() + ": defaults.alpha: must be > 0"), std::string::npos) << r1.output;

  const fs::path bad_csv = dir / "bad.csv";
  write_file_atomically(bad_csv, "phoneme,point,x_mm,y_mm\nk,0,-50,5\nq,1,-49,5\n");
  const RunResult r2 = run_program({kCli, "workbench", "--no-audio", "--contours", bad_csv.string()}, {{"DISPLAY", ""}});
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_NE(r2.output.find(bad_csv.string() + ":3: column 'phoneme': 'q' is not an ARPAbet phoneme"), std::string::npos) << r2.output;

  const RunResult r3 = run_program({kCli, "workbench", "--no-audio", "-o", (dir / "x.json").string()}, {{"DISPLAY", ""}});
  EXPECT_EQ(r3.exit_code, 2);
  EXPECT_NE(r3.output.find("DISPLAY: is not set"), std::string::npos) << r3.output;
  const RunResult r4 = run_program({kCli, "workbench", "--no-audio", "--size", "700x300"}, {{"DISPLAY", ""}});
  EXPECT_EQ(r4.exit_code, 2);
  EXPECT_NE(r4.output.find("--size"), std::string::npos) << r4.output;
  EXPECT_FALSE(fs::exists(dir / "x.json"));
}

}  // namespace
}  // namespace vl::test
