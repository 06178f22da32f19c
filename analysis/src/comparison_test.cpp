#include "visemelab/analysis/comparison.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "visemelab/analysis/analysis_report.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

TEST(analysis_Comparison, TableAndPerVisemeChangeFollowTheReports) {
  test::TempDir dir;
  const fs::path lexicon = dir.write("lexicon.tsv", test::lexicon_text());
  const fs::path map = dir.write("map.json", test::viseme_map_text());
  // Experiment 2: the synthetic talker now gets pat right (p b m class 0.5 -> 1.0).
  auto rows2 = test::hand_case_rows();
  rows2[11].response = "pat";
  std::vector<fs::path> reports;
  int i = 0;
  for (const auto& rows : {test::hand_case_rows(), rows2}) {
    AnalysisOptions o;
    o.trials = {dir.write("t" + std::to_string(i) + ".csv", test::trials_csv(rows))};
    o.lexicon = lexicon;
    o.visemes = map;
    o.bootstrap.replicates = 50;
    o.output = dir.path() / ("exp" + std::to_string(++i)) / "REPORT";
    run_analysis(o);
    reports.push_back(o.output);
  }
  const fs::path out = dir.path() / "COMPARISON";
  run_comparison({reports, out});

  const CsvTable table = read_csv(out / "comparison.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.text(table.rows[0], "experiment"), "exp1/REPORT");
  EXPECT_NEAR(table.number(table.rows[0], "difference"), 4.0 / 7.0 - 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(table.number(table.rows[1], "difference"), 4.0 / 7.0 - 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(table.number(table.rows[1], "ratio"), (5.0 / 6.0) / (4.0 / 7.0), 1e-12);

  const CsvTable change = read_csv(out / "per_viseme_change.csv");
  bool seen = false;
  for (const auto& row : change.rows) {
    if (change.text(row, "role") != "candidate" || change.text(row, "viseme_class") != "p b m") continue;
    seen = true;
    EXPECT_NEAR(change.number(row, "p_before"), 0.5, 1e-12);
    EXPECT_NEAR(change.number(row, "p_after"), 1.0, 1e-12);
    EXPECT_EQ(change.text(row, "direction"), "improved");
  }
  EXPECT_TRUE(seen);
  for (const char* f : {"comparison.png", "comparison.svg", "comparison.pdf", "per_viseme_change.png", "comparison.html",
                        "comparison.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(read_file(out / "comparison.html").find("data:image/png;base64,"), std::string::npos);
}

TEST(analysis_Comparison, MissingSummaryIsNamed) {
  test::TempDir dir;
  fs::create_directories(dir.path() / "empty");
  try {
    run_comparison({{dir.path() / "empty"}, dir.path() / "C"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos);
  }
}

TEST(analysis_Comparison, LabelsStayDistinct) {
  EXPECT_EQ(experiment_labels({"a/REPORT", "b/REPORT/"}), (std::vector<std::string>{"a/REPORT", "b/REPORT"}));
  EXPECT_EQ(experiment_labels({"baseline", "revised"}), (std::vector<std::string>{"baseline", "revised"}));
}

}  // namespace
}  // namespace vl
