// `visemelab fit-tongue` as a lab runs it: traced contours and a natural talker's EPG in, a
// parameter set with provenance, FIT.json and the figures out; bad input exits 2 and writes
// nothing.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "visemelab/common/sha256.hpp"
#include "visemelab/epg/epg_csv.hpp"
#include "visemelab/epg/synthetic_epg.hpp"
#include "visemelab/head/tongue_model.hpp"
#include "visemelab/synthesis/coarticulation.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"
#include "visemelab/training/synthetic_tongue.hpp"

namespace vl::training {
namespace {

namespace fs = std::filesystem;
const std::string kCli = VISEMELAB_CLI;

const ParameterSet& baseline() {
  static const ParameterSet s = ParameterSet::load(ParameterSet::bundled_path("baseline"));
  return s;
}
Phoneme ph(const char* s) { return phoneme_from_arpabet(s).value(); }
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

/// VISEMELAB_KEEP_FIGURES=DIR copies a test's figures there, to look at them.
void keep_figures(const fs::path& figs, const std::string& name) {
  if (const char* keep = std::getenv("VISEMELAB_KEEP_FIGURES"))
    fs::copy(figs, fs::path(keep) / name, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

/// Pixels of a PNG close to an RGB colour (0..255).
int pixels_like(const fs::path& png, int r, int g, int b) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) return -1;
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s), stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  int n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* px = data + y * stride + 4 * x;  // BGRA in memory on little-endian
      n += std::abs(px[2] - r) < 40 && std::abs(px[1] - g) < 40 && std::abs(px[0] - b) < 40;
    }
  cairo_surface_destroy(s);
  return n;
}

TEST(TongueFitCli, ContoursToATrainedSetWithReportAndFigures) {
  const test::TempDir dir("fit_tongue_cli");
  const head::Head head(baseline());
  const head::TongueModel model(head);
  std::mt19937_64 rng(5);
  std::string csv = "phoneme,point,x_mm,y_mm\n";
  for (const char* p : {"t", "k"}) {
    const std::vector<glm::dvec3> pts =
        synthetic_tongue_points(model, hidden_tongue_values(baseline(), ph(p), 0.25, rng), TongueDataKind::Contour, {}, rng);
    for (std::size_t i = 0; i < pts.size(); ++i) csv += std::string(p) + "," + std::to_string(i) + "," + std::to_string(pts[i].z) + "," + std::to_string(pts[i].y) + "\n";
  }
  const fs::path contours = dir.write("mri.csv", csv);
  const fs::path out = dir / "tongue.json", report = dir / "fit.json", figs = dir / "figs";
  const test::CommandResult r = test::run_command(kCli + " fit-tongue --contours " + contours.string() + " -o " + out.string() +
                                                  " --report " + report.string() + " --report-dir " + figs.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ParameterSet trained = ParameterSet::load(out);
  EXPECT_EQ(trained.name(), baseline().name() + "-tongue");
  EXPECT_NE(trained.description().find(sha256_file(contours)), std::string::npos) << trained.description();
  EXPECT_NE(trained.description().find("fit-tongue"), std::string::npos);
  // Tongue targets of /t/ changed, everything else as it was.
  const std::size_t tip = baseline().index_of("tongue_tip_height").value(), lips = baseline().index_of("lip_rounding").value();
  EXPECT_NE(trained.definition(ph("t"), tip).target, baseline().definition(ph("t"), tip).target);
  EXPECT_EQ(trained.definition(ph("t"), lips).target, baseline().definition(ph("t"), lips).target);
  EXPECT_EQ(trained.definition(ph("iy"), tip).target, baseline().definition(ph("iy"), tip).target);
  const nlohmann::json j = read_json(report);
  EXPECT_EQ(j["format"], "visemelab.tongue-fit.v1");
  EXPECT_EQ(j["inputs"]["files"][0]["sha256"], sha256_file(contours));
  ASSERT_EQ(j["phonemes"].size(), 2u);
  for (const auto& p : j["phonemes"]) {
    EXPECT_LT(p["rms_after_mm"].get<double>(), p["rms_before_mm"].get<double>()) << p["phoneme"];
    EXPECT_LT(p["rms_after_mm"].get<double>(), 0.4) << p["phoneme"];
  }
  // The figure: the fitted midline in blue, the errors in red, the data in black.
  EXPECT_GT(pixels_like(figs / "t.png", 26, 77, 217), 200);
  EXPECT_GT(pixels_like(figs / "t.png", 0, 0, 0), 200);
  EXPECT_TRUE(fs::exists(figs / "k.svg"));
  keep_figures(figs, "contours");

  // Bad input: the line is named, exit 2, nothing written.
  const fs::path bad = dir.write("bad.csv", "phoneme,point,x_mm,y_mm\nt,0,-50,5\nq,1,-49,5\n");
  const fs::path out2 = dir / "tongue2.json";
  EXPECT_EQ(test::exit_and_stderr(kCli + " fit-tongue --contours " + bad.string() + " -o " + out2.string()),
            "exit 2: visemelab fit-tongue: " + bad.string() + ":3: column 'phoneme': 'q' is not an ARPAbet phoneme\n");
  EXPECT_FALSE(fs::exists(out2));
  EXPECT_EQ(test::exit_and_stderr(kCli + " fit-tongue --contours " + contours.string() + " --max-iterations 0 -o " + out2.string()),
            "exit 2: visemelab fit-tongue: --max-iterations: must be at least 1, got 0\n");
  EXPECT_EQ(test::exit_and_stderr(kCli + " fit-tongue --epg " + contours.string() + " -o " + out2.string()),
            "exit 2: visemelab fit-tongue: --segments: --epg needs --segments S (CSV or TextGrid) saying which frames are which phoneme\n");
  EXPECT_FALSE(fs::exists(out2));
}

// An ultrasound cloud of /k/ (the upper surface, as a PLY point cloud in head mm): fitted, and
// drawn as the seed's Figure 10 (the tongue before and after, with error vectors on one half).
TEST(TongueFitCli, SurfaceCloudFittedAndDrawn) {
  const test::TempDir dir("fit_tongue_surface_cli");
  const head::Head head(baseline());
  const head::TongueModel model(head);
  std::mt19937_64 rng(7);
  const std::vector<glm::dvec3> pts =
      synthetic_tongue_points(model, hidden_tongue_values(baseline(), ph("k"), 0.25, rng), TongueDataKind::UpperSurface, {}, rng);
  std::string ply = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(pts.size()) + "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const glm::dvec3& q : pts) ply += std::to_string(q.x) + " " + std::to_string(q.y) + " " + std::to_string(q.z) + "\n";
  fs::create_directories(dir / "clouds");
  dir.write("clouds/K.ply", ply);
  const fs::path out = dir / "tongue.json", report = dir / "fit.json", figs = dir / "figs";
  const test::CommandResult r = test::run_command(kCli + " fit-tongue --surfaces " + (dir / "clouds").string() + " -o " + out.string() +
                                                  " --report " + report.string() + " --report-dir " + figs.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = read_json(report);
  ASSERT_EQ(j["phonemes"].size(), 1u);
  EXPECT_LT(j["phonemes"][0]["rms_after_mm"].get<double>(), 0.3);
  // Both pictures; the surface one shows the shaded tongue and yellow error vectors.
  EXPECT_TRUE(fs::exists(figs / "k.png"));
  EXPECT_TRUE(fs::exists(figs / "k_surface.svg"));
  EXPECT_GT(pixels_like(figs / "k_surface.png", 242, 242, 51), 300);
  EXPECT_GT(pixels_like(figs / "k_surface.png", 170, 89, 93), 5000);
  keep_figures(figs, "surface");
}

// A natural talker's EPG of "tea" (made by the synthetic EPG from known segments), fitted from a
// set whose /t/ tongue is perturbed: the fitted /t/ shows the talker's pattern better.
TEST(TongueFitCli, EpgOfAWordFittedFromAPerturbedSet) {
  const test::TempDir dir("fit_tongue_epg_cli");
  const epg::SyntheticEpg synthetic(baseline(), epg::ElectrodeLayout::load(epg::ElectrodeLayout::bundled_path("reading62")), {});
  const Segments segs = {{Phoneme::SIL, 0.0, 0.10}, {ph("t"), 0.10, 0.24}, {ph("iy"), 0.24, 0.46}, {Phoneme::SIL, 0.46, 0.56}};
  const Tracks tracks = make_coarticulation_model("cohen-massaro")->evaluate(baseline(), segs, frame_times(0.56, 100));
  epg::write_epg_csv(dir / "tea.epg.csv", synthetic.record(tracks));
  write_segments_csv(dir / "tea.csv", segs);
  // Every phoneme's tongue lowered, so the first search finds no untouched /t/ (/d/, /n/).
  ParameterSet start = baseline();
  for (const Phoneme q : all_phonemes())
    for (const char* name : {"tongue_tip_height", "tongue_body_height"}) {
      const std::size_t k = start.index_of(name).value();
      Definition d = start.definition(q, k);
      d.target -= 0.3 * start.parameters()[k].range();
      d.target = std::max(d.target, start.parameters()[k].min);
      start.set_definition(q, k, d);
    }
  start.save(dir / "start.json");
  const fs::path out = dir / "tongue.json", report = dir / "fit.json", figs = dir / "figs";
  const test::CommandResult r =
      test::run_command(kCli + " fit-tongue --epg " + (dir / "tea.epg.csv").string() + " --segments " + (dir / "tea.csv").string() +
                        " --params " + (dir / "start.json").string() + " -o " + out.string() + " --report " + report.string() +
                        " --report-dir " + figs.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = read_json(report);
  EXPECT_EQ(j["data"], "epg");
  ASSERT_EQ(j["phonemes"].size(), 2u);
  EXPECT_EQ(j["phonemes"][0]["phoneme"], "t");
  const double before = j["phonemes"][0]["dice_before"], after = j["phonemes"][0]["dice_after"];
  std::printf("/t/ of 'tea': Dice %.3f -> %.3f\n", before, after);
  EXPECT_GT(after, before);
  EXPECT_GE(after, 0.8);
  EXPECT_EQ(j["phonemes"][0]["target"].get<std::string>().size(), 62u);
  EXPECT_GT(pixels_like(figs / "t.png", 0, 0, 0), 100);  // filled contact squares
  keep_figures(figs, "epg");
  EXPECT_NE(ParameterSet::load(out).description().find(sha256_file(dir / "tea.epg.csv")), std::string::npos);
}

}  // namespace
}  // namespace vl::training
