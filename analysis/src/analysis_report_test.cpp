// End-to-end: the `visemelab analyze` CLI on generated CSVs, checked through summary.json,
// the CSVs and the pixels of the bubble plot.
#include "visemelab/analysis/analysis_report.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(VISEMELAB_CLI) + " " + args + " >" + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class analysis_Cli : public ::testing::Test {
 protected:
  test::TempDir dir;
  fs::path lexicon = dir.write("lexicon.tsv", test::lexicon_text());
  fs::path map = dir.write("map.json", test::viseme_map_text());
  fs::path trials = dir.write("trials.csv", test::trials_csv(test::hand_case_rows()));
  std::string common = "--lexicon " + lexicon.string() + " --visemes " + map.string() + " --bootstrap 200 --seed 5 ";
};

TEST_F(analysis_Cli, SummaryHoldsTheHandComputedValues) {
  const fs::path out = dir.path() / "REPORT";
  ASSERT_EQ(run("analyze " + trials.string() + " " + common + "-o " + out.string(), dir.path() / "log"), 0)
      << read_file(dir.path() / "log");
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
  EXPECT_NE(read_file(dir.path() / "log").find("report.html"), std::string::npos);
}

TEST_F(analysis_Cli, BubblePlotIsNotBlank) {
  const fs::path out = dir.path() / "REPORT";
  ASSERT_EQ(run("analyze " + trials.string() + " " + common + "-o " + out.string(), dir.path() / "log"), 0);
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

TEST_F(analysis_Cli, RefusedMixExitsTwoAndWritesNothing) {
  auto rows = test::hand_case_rows();
  rows.push_back({"P2", "pat", "synthetic", "pat", false, "bbbb"});
  const fs::path mixed = dir.write("mixed.csv", test::trials_csv(rows));
  const fs::path out = dir.path() / "MIXED";
  EXPECT_EQ(run("analyze " + mixed.string() + " " + common + "-o " + out.string(), dir.path() / "log"), 2);
  const std::string log = read_file(dir.path() / "log");
  EXPECT_NE(log.find("talker 'synthetic'"), std::string::npos) << log;
  EXPECT_NE(log.find("bbbb"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_EQ(run("analyze " + mixed.string() + " " + common + "--allow-mixed -o " + out.string(), dir.path() / "log"), 0);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST_F(analysis_Cli, MissingColumnExitsTwoNamingIt) {
  const fs::path bad = dir.write("bad.csv", "participant,session,practice,word,response,parameter_set_sha256,simulated\n"
                                            "P1,1,0,pat,pat,,0\n");
  EXPECT_EQ(run("analyze " + bad.string() + " " + common + "-o " + (dir.path() / "B").string(), dir.path() / "log"), 2);
  EXPECT_NE(read_file(dir.path() / "log").find("missing column(s): talker"), std::string::npos);
}

TEST_F(analysis_Cli, ReferenceOptionAndHelp) {
  const fs::path out = dir.path() / "R";
  ASSERT_EQ(run("analyze " + trials.string() + " " + common + "--reference synthetic -o " + out.string(), dir.path() / "log"), 0);
  const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(s["reference"], "synthetic");
  EXPECT_NEAR(s["ratio"].get<double>(), 6.0 / 7.0, 1e-12);
  EXPECT_EQ(run("analyze --help", dir.path() / "log"), 0);
  const std::string help = read_file(dir.path() / "log");
  for (const char* opt : {"--visemes", "--reference", "--bootstrap", "--seed", "--bootstrap-items", "--allow-mixed", "Example"})
    EXPECT_NE(help.find(opt), std::string::npos) << opt;
}

}  // namespace
}  // namespace vl
