// run_analysis on generated CSVs, checked through summary.json, the CSVs and the pixels of the
// bubble plot. The `visemelab analyze` command itself is tested in tests/src/analysis_cli_test.cpp.
#include "visemelab/analysis/analysis_report.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

class analysis_Report : public ::testing::Test {
 protected:
  test::TempDir dir;
  fs::path lexicon = dir.write("lexicon.tsv", test::lexicon_text());
  fs::path map = dir.write("map.json", test::viseme_map_text());
  fs::path trials = dir.write("trials.csv", test::trials_csv(test::hand_case_rows()));

  AnalysisOptions options(const fs::path& input, const fs::path& out) const {
    AnalysisOptions o;
    o.trials = {input};
    o.lexicon = lexicon;
    o.visemes = map;
    o.bootstrap = {.replicates = 200, .seed = 5};
    o.output = out;
    return o;
  }
};

TEST_F(analysis_Report, SummaryHoldsTheHandComputedValues) {
  const fs::path out = dir.path() / "REPORT";
  const AnalysisResult r = run_analysis(options(trials, out));
  EXPECT_EQ(r.report_html, out / "report.html");
  EXPECT_EQ(r.n_scored, 13u);
  EXPECT_EQ(r.n_unscorable, 3u);
  const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(s["reference"], "natural");
  EXPECT_EQ(s["candidate"], "synthetic");
  EXPECT_NEAR(s["r"].get<double>(), 0.4402355499610877, 1e-12);
  EXPECT_NEAR(s["ratio"].get<double>(), 7.0 / 6.0, 1e-12);
  EXPECT_NEAR(s["difference"].get<double>(), 4.0 / 7.0 - 4.0 / 6.0, 1e-12);
  EXPECT_EQ(s["talkers"]["natural"]["n_trials"].get<double>(), 7);
  EXPECT_NEAR(s["talkers"]["natural"]["p_viseme_correct"].get<double>(), 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(s["talkers"]["natural"]["p_phoneme_correct"].get<double>(), 1.0 / 7.0, 1e-12);
  EXPECT_NEAR(s["talkers"]["synthetic"]["p_word_correct"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(s["talkers"]["natural"]["n_unscorable"], 3);
  EXPECT_EQ(s["visemes"]["p b m"], nlohmann::json::array({"P", "B", "M"}));
  EXPECT_EQ(s["simulated"], false);
  EXPECT_EQ(s["n_unscorable"], 3);
  EXPECT_EQ(s["unscorable"][0]["line"], 10);
  EXPECT_EQ(s["inputs"][0]["sha256"].get<std::string>().size(), 64u);
  EXPECT_FALSE(s["software_version"].get<std::string>().empty());
  // One participant: resampling participants reproduces the data, so the interval is a point.
  EXPECT_NEAR(s["talkers"]["natural"]["ci95"]["p_viseme_correct"][0].get<double>(), 4.0 / 7.0, 1e-12);

  const CsvTable confusion = read_csv(out / "confusion_natural.csv");
  ASSERT_EQ(confusion.rows.size(), 12u);  // 3 classes x (3 + none)
  EXPECT_EQ(confusion.text(confusion.rows[3], "response"), "none");
  EXPECT_EQ(confusion.number(confusion.rows[3], "count"), 1);
  EXPECT_NEAR(confusion.number(confusion.rows[3], "proportion"), 1.0 / 3.0, 1e-12);
  const CsvTable unscorable = read_csv(out / "unscorable.csv");
  EXPECT_EQ(unscorable.rows.size(), 3u);
  const CsvTable per_viseme = read_csv(out / "per_viseme.csv");
  EXPECT_EQ(per_viseme.rows.size(), 6u);
  EXPECT_TRUE(fs::exists(out / "report.html"));
  const std::string html = read_file(out / "report.html");
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(html.find("no response"), std::string::npos);
  for (const char* f : {"bubbles.svg", "bubbles.pdf", "per_viseme_accuracy.png", "per_participant.csv", "per_word.csv",
                        "visemes_from_natural.json", "information_transfer.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}

TEST_F(analysis_Report, BubblePlotIsNotBlank) {
  const fs::path out = dir.path() / "REPORT";
  run_analysis(options(trials, out));
  cairo_surface_t* png = cairo_image_surface_create_from_png((out / "bubbles.png").c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(png), h = cairo_image_surface_get_height(png);
  const int stride = cairo_image_surface_get_stride(png);
  const unsigned char* data = cairo_image_surface_get_data(png);
  // Count strongly blue pixels (the diagonal circles) in each half: both panels have bubbles.
  long blue[2] = {0, 0};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* px = data + y * stride + 4 * x;  // BGRA
      if (px[0] > 150 && px[2] < 80 && px[1] > 80 && px[1] < 160) ++blue[x < w / 2 ? 0 : 1];
    }
  cairo_surface_destroy(png);
  EXPECT_GT(blue[0], 2000);
  EXPECT_GT(blue[1], 2000);
}

TEST_F(analysis_Report, RefusedMixNamesTheOptionAndWritesNothing) {
  auto rows = test::hand_case_rows();
  rows.push_back({"P2", "pat", "synthetic", "pat", false, "bbbb"});
  const fs::path mixed = dir.write("mixed.csv", test::trials_csv(rows));
  const fs::path out = dir.path() / "MIXED";
  AnalysisOptions o = options(mixed, out);
  try {
    run_analysis(o);
    FAIL() << "mix accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "allow_mixed");
    EXPECT_NE(std::string(e.what()).find("talker 'synthetic'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bbbb"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
  o.allow_mixed = true;
  run_analysis(o);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST_F(analysis_Report, MissingColumnIsNamedAndWritesNothing) {
  const fs::path bad = dir.write("bad.csv", "participant,session,practice,word,response,parameter_set_sha256,simulated\n"
                                            "P1,1,0,pat,pat,,0\n");
  try {
    run_analysis(options(bad, dir.path() / "B"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing column(s): talker"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "B"));
}

TEST_F(analysis_Report, ReferenceOptionChoosesTheReference) {
  const fs::path out = dir.path() / "R";
  AnalysisOptions o = options(trials, out);
  o.reference = "synthetic";
  EXPECT_EQ(run_analysis(o).reference, "synthetic");
  const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(s["reference"], "synthetic");
  EXPECT_NEAR(s["ratio"].get<double>(), 6.0 / 7.0, 1e-12);
  o.reference = "nobody";
  try {
    run_analysis(o);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "reference");
  }
}

TEST(analysis_ReportOptions, ValidateNamesTheField) {
  AnalysisOptions o;
  try {
    o.validate();
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "trials");
  }
  o.trials = {"t.csv"};
  o.output = "R";
  EXPECT_NO_THROW(o.validate());
  o.cluster_criterion = 0;
  EXPECT_THROW(o.validate(), OptionError);
}

}  // namespace
}  // namespace vl
