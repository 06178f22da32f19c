// Export: the pinned trials CSV, row by row (`visemelab export` itself: tests/src/experiment_cli_test.cpp).
#include "visemelab/experiment/trials_csv.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "test_fixtures.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"

namespace vl {
namespace {

const char* kHeader =
    "participant,group,session,trial_index,practice,word,talker,response,refused_entries,rt_first_key_s,rt_enter_s,"
    "presented_at_utc,stimulus_sha256,parameter_set_sha256,frames_shown,frames_dropped,software_version,simulated,"
    "ready_cue_s,inter_trial_s,fullscreen,monitor,window_width_px,window_height_px,lexicon_sha256";

void fill_store(const std::filesystem::path& path, const std::string& participant, const std::string& group) {
  TrialStore store = TrialStore::open(path);
  SessionSpec spec;
  spec.plan_path = "PLAN";
  spec.plan_sha256 = std::string(64, '1');
  spec.participant = participant;
  spec.group = group;
  spec.session = 1;
  spec.software_version = "0.1.0+gtest";
  spec.presentation = PresentationSettings{0.3, 0.25, false, 0, 1280, 720};
  spec.extra = {{"lexicon", {{"path", "lex.tsv"}, {"sha256", std::string(64, 'e')}}}};  // as the runner records it
  std::vector<PlanTrial> trials = {{participant, group, 1, 1, true, "sing", "natural"},
                                   {participant, group, 1, 2, false, "bin", "synthetic"},
                                   {participant, group, 1, 3, false, "dung", "natural"}};
  SessionId id = store.begin_session(spec, trials).id;
  TrialResponse r;
  r.response = "sing";
  r.rt_first_key_s = 0.75;
  r.rt_enter_s = 2.5;
  r.presented_at_utc = "2024-05-01T10:00:00.125Z";
  r.stimulus_sha256 = std::string(64, 'a');
  r.parameter_set_sha256 = "";
  r.frames_shown = 21;
  r.frames_dropped = 1;
  ASSERT_EQ(store.record_response(id, 1, r).outcome, RecordOutcome::Recorded);
  r.response = "pin";
  r.refused_entries = {"bni", "pni"};
  r.rt_first_key_s = 1.0 / 3.0;
  r.rt_enter_s = 4.0;
  r.stimulus_sha256 = std::string(64, 'b');
  r.parameter_set_sha256 = std::string(64, 'c');
  r.frames_shown = 24;
  r.frames_dropped = 0;
  ASSERT_EQ(store.record_response(id, 2, r).outcome, RecordOutcome::Recorded);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(TrialsCsv, ExportWritesThePinnedColumnsAndEveryValue) {
  test::ScratchDir dir("export");
  fill_store(dir / "p02.sqlite", "P02", "B");
  fill_store(dir / "p01.sqlite", "P01", "A");
  write_trials_csv(dir / "trials.csv", export_rows({dir / "p02.sqlite", dir / "p01.sqlite"}));
  const auto lines = lines_of(read_file(dir / "trials.csv"));
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[0], kHeader);
  const std::string a(64, 'a'), b(64, 'b'), c(64, 'c'), e(64, 'e');
  // Sorted by participant, then trial: P01 first although its store came second.
  EXPECT_EQ(lines[1], "P01,A,1,1,1,sing,natural,sing,,0.75,2.5,2024-05-01T10:00:00.125Z," + a +
                          ",,21,1,0.1.0+gtest,0,0.3,0.25,0,0,1280,720," + e);
  EXPECT_EQ(lines[2], "P01,A,1,2,0,bin,synthetic,pin,bni|pni,0.3333333333333333,4,2024-05-01T10:00:00.125Z," + b +
                          "," + c + ",24,0,0.1.0+gtest,0,0.3,0.25,0,0,1280,720," + e);
  EXPECT_EQ(lines[3], "P01,A,1,3,0,dung,natural,,,,,,,,,,0.1.0+gtest,0,,,,,,," + e);  // unanswered: empty fields
  EXPECT_EQ(lines[4].substr(0, 8), "P02,B,1,");
  // The rt written reads back as the same double.
  const auto rows = read_trials_csv(dir / "trials.csv");
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(*rows[1].response->rt_first_key_s, 1.0 / 3.0);
  EXPECT_EQ(rows[1].response->refused_entries, (std::vector<std::string>{"bni", "pni"}));
  EXPECT_FALSE(rows[2].response);
  ASSERT_TRUE(rows[1].response->presentation);
  EXPECT_EQ(*rows[1].response->presentation, (PresentationSettings{0.3, 0.25, false, 0, 1280, 720}));
  EXPECT_EQ(rows[2].lexicon_sha256, e);
  EXPECT_EQ(trials_csv_text(rows), read_file(dir / "trials.csv"));  // lossless round trip
}

// A file written before the presentation columns existed (18 columns) still reads.
TEST(TrialsCsv, EighteenColumnFilesStillRead) {
  test::ScratchDir dir("export_v1");
  std::string header;
  for (const auto& c : trials_csv_columns_v1()) header += (header.empty() ? "" : ",") + c;
  test::write_text(dir / "old.csv", header + "\nP01,A,1,1,1,sing,natural,sing,,0.75,2.5,2024-05-01T10:00:00.125Z," +
                                        std::string(64, 'a') + ",,21,1,0.1.0+gtest,0\n");
  const auto rows = read_trials_csv(dir / "old.csv");
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_TRUE(rows[0].response);
  EXPECT_EQ(rows[0].response->response, "sing");
  EXPECT_FALSE(rows[0].response->presentation);
  test::write_text(dir / "bad.csv", header + ",extra\n");
  EXPECT_THROW(read_trials_csv(dir / "bad.csv"), InputError);
}

TEST(TrialsCsv, TheSameSessionInTwoStoresIsRefused) {
  test::ScratchDir dir("export_dup");
  fill_store(dir / "one.sqlite", "P01", "A");
  std::filesystem::copy_file(dir / "one.sqlite", dir / "two.sqlite");
  try {
    export_rows({dir / "one.sqlite", dir / "two.sqlite"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two.sqlite: holds P01 session 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(export_rows({dir / "missing.sqlite"}), InputError);
}

}  // namespace
}  // namespace vl
