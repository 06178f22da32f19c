// `visemelab stimuli --timing-from` refusals end to end: what the user reads (the flags), exit
// code 2 and nothing written. The timing itself is tested on Festival recordings in the library
// (stimuli/generator/src/timed_set_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "visemelab/alignment/testing/festival.hpp"
#include "visemelab/test/clip_maker.hpp"
#include "visemelab/test/process.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kCli = VISEMELAB_CLI;
const std::string kParams = std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json";

struct StimuliTimingCli : ::testing::Test {
  fs::path dir = vl::test::fresh_dir("stimuli_timing_cli");
  std::string words(const std::string& list) {
    const fs::path f = dir / "words.txt";
    std::ofstream(f) << list;
    return f.string();
  }
  std::string timed(const std::string& list, const std::string& extra) {
    return kCli + " stimuli --words " + words(list) + " --talker syn=synthetic:" + kParams + " --size 160x120 " +
           extra + " -o " + (dir / "syn").string();
  }
};

TEST_F(StimuliTimingCli, HelpShowsTheOptionsWithAnExample) {
  const auto r = vl::test::run_command(kCli + " stimuli --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"--timing-from", "--audio-from", "--timing-min-confidence", "--timing-from stim/natural"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST_F(StimuliTimingCli, AMissingSetOrWordExitsTwoNamingItAndWritesNothing) {
  EXPECT_EQ(vl::test::exit_and_stderr(timed("bin\n", "--timing-from " + (dir / "natural").string())),
            "exit 2: visemelab stimuli: " + (dir / "natural").string() +
                ": natural stimulus set (timing source) does not exist\n");
  fs::create_directories(dir / "rec");
  vl::test::make_test_clip(dir / "rec" / "bin.mov", {.seconds = 0.9});
  const auto natural = vl::test::run_command(kCli + " stimuli --words " + words("bin\n") +
                                             " --talker natural=video:" + (dir / "rec").string() + " -o " +
                                             (dir / "natural").string());
  ASSERT_EQ(natural.exit_code, 0) << natural.err;
  EXPECT_EQ(vl::test::exit_and_stderr(timed("bin\nmoon\n", "--timing-from " + (dir / "natural").string())),
            "exit 2: visemelab stimuli: " + (dir / "natural").string() +
                ": timing refused, nothing written:\n  no recording of 'moon' in the natural set " +
                (dir / "natural").string() + " (talker 'natural')\n");
  EXPECT_FALSE(fs::exists(dir / "syn"));
}

TEST_F(StimuliTimingCli, AudioFromNeedsTimingFromAndTimingIsForSyntheticTalkers) {
  EXPECT_EQ(vl::test::exit_and_stderr(timed("bin\n", "--audio-from")),
            "exit 2: visemelab stimuli: --audio-from: needs a natural set to time the clips to (the sound is that "
            "of the recording a clip is timed to)\n");
  EXPECT_EQ(vl::test::exit_and_stderr(kCli + " stimuli --words " + words("bin\n") + " --talker natural=video:" +
                                      dir.string() + " --timing-from " + dir.string() + " -o " +
                                      (dir / "out").string()),
            "exit 2: visemelab stimuli: --timing-from: is for a synthetic talker; 'natural' is a video talker\n");
  EXPECT_FALSE(fs::exists(dir / "syn"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(StimuliTimingCli, ALowConfidenceNamesTheWordAndTheOptionThatAcceptsIt) {
  if (!vl::align::testing::festival_available()) GTEST_SKIP() << "festival or festvox-kallpc16k not installed";
  const auto said = vl::align::testing::speak_with_festival({"bad"}, 1.0, dir / "festival");
  fs::create_directories(dir / "rec");
  vl::test::make_test_clip(dir / "rec" / "shoe.mov", {.seconds = 0.9, .audio_wav = said.front().wav});  // the wrong word
  const auto natural = vl::test::run_command(kCli + " stimuli --words " + words("shoe\n") +
                                             " --talker natural=video:" + (dir / "rec").string() + " -o " +
                                             (dir / "natural").string());
  ASSERT_EQ(natural.exit_code, 0) << natural.err;
  const std::string refused = vl::test::exit_and_stderr(timed("shoe\n", "--timing-from " + (dir / "natural").string()));
  EXPECT_EQ(refused.rfind("exit 2: visemelab stimuli: " + (dir / "natural").string() +
                              ": timing refused, nothing written:\n  'shoe': alignment of " +
                              (dir / "rec" / "shoe.mov").string() + " refused (low_confidence, confidence 0.",
                          0),
            0u) << refused;
  EXPECT_NE(refused.find("--timing-min-confidence C accepts alignments down to confidence C"), std::string::npos)
      << refused;
  EXPECT_FALSE(fs::exists(dir / "syn"));
}

}  // namespace
