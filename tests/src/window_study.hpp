// The small study the window tests run: two stimulus sets of test clips (one per talker) for a
// few test and practice words, and a counterbalanced plan; `run_args` gives the command line
// of `visemelab run` for one participant (tests/src/runner_window_test.cpp,
// stations_window_test.cpp).
//   vl::test::Study study(dir, /*sessions=*/2, /*participants=*/4);
//   vl::test::Process runner(study.run_args("P01", 1), env, true);
#pragma once
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/experiment/plan.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/test/clip_maker.hpp"

namespace vl::test {

namespace fs = std::filesystem;

constexpr double kClip_s = 1.0;
constexpr int kClipFps = 30;
constexpr int kClipFrames = 30;
inline const std::vector<std::string> kTestWords = {"bin", "fan", "sue", "tie"};
inline const std::vector<std::string> kPracticeWords = {"pea", "go"};
inline const std::vector<std::string> kTalkers = {"natural", "synthetic"};

inline void write_list(const fs::path& p, const std::vector<std::string>& words) {
  std::ofstream out(p);
  out << "# test list\n";
  for (const auto& w : words) out << w << "\n";
}

/// Two stimulus sets (one per talker) for every test and practice word, and a plan for
/// `participants` (2 by default): with 2 sessions each has 1 practice + 4 test trials, with 4
/// sessions 1 + 2.
struct Study {
  fs::path dir, plan, store;
  std::vector<fs::path> sets;
  Plan loaded;
  std::map<std::pair<std::string, std::string>, fs::path> clip_of;

  explicit Study(const fs::path& d, int sessions = 2, int participants = 2) : dir(d) {
    write_list(dir / "test.txt", kTestWords);
    write_list(dir / "practice.txt", kPracticeWords);
    PlanOptions o;
    o.words = dir / "test.txt";
    o.practice = dir / "practice.txt";
    o.talkers = kTalkers;
    o.participants = participants;
    o.seed = 7;
    o.sessions = sessions;
    o.practice_per_session = 1;
    plan = dir / "PLAN";
    make_plan(o).write(plan);
    loaded = Plan::load(plan);
    store = dir / "P01.sqlite";
    int tone = 300;
    for (const auto& talker : kTalkers) {
      const fs::path set_dir = dir / ("set_" + talker);
      fs::create_directories(set_dir);
      const fs::path master = dir / (talker + ".mp4");
      tone += 140;
      make_test_clip(master, {.seconds = kClip_s, .fps = kClipFps, .width_px = 320, .height_px = 240, .tone_hz = tone});
      StimulusManifest m(set_dir);
      std::vector<std::string> all = kTestWords;
      all.insert(all.end(), kPracticeWords.begin(), kPracticeWords.end());
      for (const auto& w : all) {
        fs::create_directories(set_dir / w);
        const fs::path clip = set_dir / w / (talker + ".mp4");
        fs::copy_file(master, clip, fs::copy_options::overwrite_existing);
        ManifestEntry e;
        e.word = w;
        e.talker = talker;
        e.clip = fs::path(w) / (talker + ".mp4");
        e.sha256 = sha256_file(clip);
        e.duration_s = kClip_s;
        e.frames = kClipFrames;
        e.fps = kClipFps;
        if (talker == "synthetic") {
          e.parameter_set = "baseline.json";
          e.parameter_set_sha256 = sha256_hex("test parameter set");
        }
        e.software_version = software_version();
        m.add(e);
        clip_of[{w, talker}] = clip;
      }
      m.save();
      sets.push_back(set_dir);
    }
  }

  /// `audio`: a device name, or "" for --no-audio.
  std::vector<std::string> run_args(const std::string& participant, int session,
                                    const std::string& audio = "jack") const {
    std::vector<std::string> a = {VISEMELAB_CLI, "run", "--plan", plan.string(), "--participant", participant,
                                  "--session", std::to_string(session), "--stimuli",
                                  sets[0].string() + "," + sets[1].string(), "--store", store.string(), "--window",
                                  "1280x720", "--events", "-", "--ready-cue-s", "0.3", "--inter-trial-s", "0.2",
                                  "--closing-timeout-s", "20"};
    if (audio.empty()) a.push_back("--no-audio");
    else a.insert(a.end(), {"--audio-device", audio});
    return a;
  }
};

}  // namespace vl::test
