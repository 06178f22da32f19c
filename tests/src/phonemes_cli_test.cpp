// Runs the built `visemelab phonemes` and checks what it prints and writes.
#include <gtest/gtest.h>
#include <sndfile.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code;
  std::string output;  // stdout and stderr
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(VISEMELAB_CLI) + " phonemes " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(SpeechCli, PrintsPhonemesTimesAndLexiconFlag) {
  const CliRun r = run("stew zorbly");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stew: s t uw  [in lexicon]\n"), std::string::npos) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("\n  s    0\\.150 0\\.\\d{3}\n  t    0\\.\\d{3} 0\\.\\d{3}\n  uw   0\\.\\d{3} 0\\.\\d{3}\n")))
      << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("zorbly: z [a-z ]+  \\[not in lexicon: espeak-ng letter-to-sound\\]\n")))
      << r.output;
  EXPECT_NE(r.output.find("espeak-ng: s t u:\n"), std::string::npos) << r.output;
}

TEST(SpeechCli, WritesOneWavPerWordWithMatchingLength) {
  const fs::path dir = fs::path(::testing::TempDir()) / "speech_cli";
  fs::create_directories(dir);
  const CliRun r = run("stew bite --wav " + (dir / "out.wav").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string word : {"stew", "bite"}) {
    const fs::path path = dir / ("out-" + word + ".wav");
    SF_INFO info{};
    SNDFILE* f = sf_open(path.c_str(), SFM_READ, &info);
    ASSERT_NE(f, nullptr) << path;
    sf_close(f);
    // The printed last phoneme end + 0.15 s of silence is the file's length.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(word + ":[^\n]*\n(?:  [a-z]+ +[0-9.]+ [0-9.]+\n)+  audio ([0-9.]+) s, sil 0.000-[0-9.]+ and ([0-9.]+)-")))
        << r.output;
    const double file_s = static_cast<double>(info.frames) / info.samplerate;
    EXPECT_NEAR(file_s, std::stod(m[1]), 0.001);
    EXPECT_NEAR(file_s, std::stod(m[2]) + 0.15, 0.020);
  }
}

TEST(SpeechCli, BadWordExitsTwoAndWritesNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / "speech_cli_bad";
  fs::create_directories(dir);
  const CliRun r = run("stew b4 --wav " + (dir / "x.wav").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("word 'b4'"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(SpeechCli, HelpHasAnExample) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("visemelab phonemes stew --wav stew.wav"), std::string::npos) << r.output;
}

}  // namespace
