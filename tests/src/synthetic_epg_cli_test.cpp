// `visemelab epg` as a user runs it: a word or a segments file to the EPG CSV (pinned columns in
// layout order, one row per frame), palatograms at segment midpoints, a round trip through
// `visemelab epg-indices`, and bad input (exit 2, the message names the file or field, nothing
// written).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "visemelab/common/csv.hpp"
#include "visemelab/epg/epg_csv.hpp"
#include "visemelab/epg/layout.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::epg {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

test::CommandResult run(const std::string& args) { return test::run_command(std::string(VISEMELAB_CLI) + " " + args); }

std::size_t row_contacts(const EpgRecording& rec, std::size_t frame, int row) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < rec.electrodes.size(); ++i) n += rec.electrodes[i].row == row && rec.frames[frame].contact[i];
  return n;
}

class SyntheticEpgCli : public ::testing::Test {
 protected:
  test::TempDir dir{"synthetic_epg_cli"};
  // /t/ then /k/, each held 0.3 s, between pauses.
  fs::path segments = dir.write("tk.csv", "phoneme,start_s,end_s\nsil,0,0.2\nt,0.2,0.5\naa,0.5,0.7\nk,0.7,1.0\nsil,1.0,1.2\n");
};

TEST_F(SyntheticEpgCli, SegmentsGiveAlveolarThenVelarContactAndPalatograms) {
  const fs::path out = dir / "tk.epg.csv", pal = dir / "pal";
  const auto r = run("epg --segments " + segments.string() + " -o " + out.string() + " --palatograms " + pal.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("121 frames, 62 electrodes of reading62"));
  const EpgRecording rec = read_epg_csv(out);
  EXPECT_EQ(rec.electrodes, ElectrodeLayout::load(ElectrodeLayout::bundled_path("reading62")).ids());
  ASSERT_EQ(rec.frames.size(), 121u);
  EXPECT_DOUBLE_EQ(rec.frames[35].time_s, 0.35);
  EXPECT_EQ(row_contacts(rec, 35, 1), 6u) << "/t/: row 1 closed";
  EXPECT_EQ(row_contacts(rec, 35, 8), 0u);
  EXPECT_GE(row_contacts(rec, 85, 7) + row_contacts(rec, 85, 8), 6u) << "/k/: the back rows";
  EXPECT_EQ(row_contacts(rec, 85, 1), 0u);
  EXPECT_EQ(row_contacts(rec, 60, 1) + row_contacts(rec, 60, 8), 0u) << "/aa/: no contact";
  // One palatogram per segment, at its midpoint, each a PNG.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(pal)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"01_sil_0.1.png", "02_t_0.35.png", "03_aa_0.6.png", "04_k_0.85.png",
                                             "05_sil_1.1.png"}));
  std::ifstream png(pal / "02_t_0.35.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");

  // The indices command reads what this one writes: /t/ is anterior, /k/ posterior.
  const fs::path idx = dir / "tk.indices.csv";
  const auto r2 = run("epg-indices " + out.string() + " -o " + idx.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const CsvTable t = read_csv(idx);
  EXPECT_GT(t.number(t.rows[35], "ca"), t.number(t.rows[35], "cp"));
  EXPECT_GT(t.number(t.rows[85], "cp"), t.number(t.rows[85], "ca"));
}

TEST_F(SyntheticEpgCli, TextAndOtherLayouts) {
  const fs::path out = dir / "tee.epg.csv";
  auto r = run("epg --text tee -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EpgRecording rec = read_epg_csv(out);
  std::size_t most_front = 0;
  for (std::size_t f = 0; f < rec.frames.size(); ++f) most_front = std::max(most_front, row_contacts(rec, f, 1));
  EXPECT_GE(most_front, 4u) << "the /t/ of 'tee' reaches the alveolar ridge";

  r = run("epg --segments " + segments.string() + " --layout palatometer96 --fps 50 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  rec = read_epg_csv(out);
  EXPECT_EQ(rec.electrodes.size(), 96u);
  EXPECT_EQ(rec.frames.size(), 61u);
}

TEST_F(SyntheticEpgCli, BadInputExitsTwoNamingTheProblemAndWritesNothing) {
  const fs::path out = dir / "never.csv", pal = dir / "never_pal";
  const std::string tail = " -o " + out.string() + " --palatograms " + pal.string();
  // A layout with a repeated electrode.
  const fs::path layout = dir.write("twice.json", R"({"format": "visemelab.epg-layout.v1", "name": "twice", "description": "",
    "rows": 1, "columns": 2, "electrodes": [
      {"row": 1, "column": 1, "front_back_fraction": 0, "across_fraction": 0},
      {"row": 1, "column": 1, "front_back_fraction": 0, "across_fraction": 0.5}]})");
  auto r = run("epg --segments " + segments.string() + " --layout " + layout.string() + tail);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(layout.string()));
  EXPECT_THAT(r.err, HasSubstr("r1c1"));
  r = run("epg --segments " + segments.string() + " --layout nowhere" + tail);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--layout: 'nowhere' is neither a layout file nor a bundled layout"));
  r = run("epg --segments " + segments.string() + " --contact-distance 0" + tail);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--contact-distance: must be > 0"));
  r = run("epg --segments " + segments.string() + " --fps -5" + tail);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--fps"));
  const fs::path bad_segments = dir.write("bad.csv", "phoneme,start_s,end_s\nsil,0,0.2\nt,0.2,0.1x\n");
  r = run("epg --segments " + bad_segments.string() + tail);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(bad_segments.string() + ":3"));
  // A parameter set with a new tongue parameter's target outside its range.
  std::ifstream in(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "\"tongue_groove\": {\n        \"target\": 5.0";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "\"tongue_groove\": {\n        \"target\": 9.0");
  const fs::path set = dir.write("deep_groove.json", text);
  r = run("epg --segments " + segments.string() + " --params " + set.string() + tail);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(set.string()));
  EXPECT_THAT(r.err, HasSubstr("tongue_groove"));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(pal));
}

}  // namespace
}  // namespace vl::epg
