// `visemelab export-jspsych` and `visemelab import-jatos` refusing bad input as a user meets it:
// exit 2, every problem named, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "visemelab/common/sha256.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kCli = VISEMELAB_CLI;

TEST(OnlineCli, ExportRefusesMissingAndChangedClipsNamingEachAndWritesNothing) {
  const vl::test::TempDir dir("online_cli");
  const auto words = dir.write("test.txt", "bat\nfin\n");
  const auto practice = dir.write("practice.txt", "cat\n");
  auto r = vl::test::run_command(kCli + " plan --words " + words.string() + " --practice " + practice.string() +
                                 " --talkers natural,synthetic --participants 2 --sessions 2 --practice-per-session 1 -o " +
                                 (dir / "plan").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string manifest = "word,talker,clip,audio,sha256,duration_s,frames,fps,parameter_set,parameter_set_sha256,software_version\n";
  for (const char* talker : {"natural", "synthetic"})
    for (const char* w : {"bat", "fin", "cat"}) {
      const auto clip = dir.write(std::string("stim/") + w + "_" + talker + ".mp4", std::string("clip ") + w + talker);
      manifest += std::string(w) + "," + talker + "," + clip.filename().string() + ",," + vl::sha256_file(clip) + ",0.8,20,25,,,test\n";
    }
  dir.write("stim/manifest.csv", manifest);
  fs::remove(dir / "stim/fin_natural.mp4");
  std::ofstream(dir / "stim/bat_synthetic.mp4", std::ios::app) << "x";
  const fs::path out = dir / "study.jzip";
  r = vl::test::run_command(kCli + " export-jspsych --plan " + (dir / "plan").string() + " --stimuli " + (dir / "stim").string() +
                            " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("2 problem(s)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fin_natural.mp4: missing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bat_synthetic.mp4: sha256 is"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  // Repaired, it exports; results of another study are then refused against it.
  std::ofstream(dir / "stim/fin_natural.mp4") << "clip finnatural";
  dir.write("stim/bat_synthetic.mp4", "clip batsynthetic");
  r = vl::test::run_command(kCli + " export-jspsych --plan " + (dir / "plan").string() + " --stimuli " + (dir / "stim").string() +
                            " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  dir.write("results/metadata.json", R"({"apiVersion":"1.0.1","data":[{"studyUuid":"00000000-0000-4000-8000-000000000000"}]})");
  dir.write("results/study_result_1/comp_result_1/data.txt", "\n");
  r = vl::test::run_command(kCli + " import-jatos " + (dir / "results").string() + " --study " + out.string() + " -o " +
                            (dir / "trials.csv").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("metadata.json: results of another study: studyUuid 00000000-0000-4000-8000-000000000000"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "trials.csv"));
}

}  // namespace
