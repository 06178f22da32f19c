// visemelab-requires: vl_features_extract
// `visemelab observe`: stimulus sets -> what a speechreader can see in every clip, as a features
// folder (docs/formats.md §13) for the visible observer of `simulate`. Glue over
// vl_features_extract (observe_sets.hpp).
#include <charconv>
#include <iostream>
#include <memory>
#include <sstream>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/progress.hpp"
#include "visemelab/features/observe_sets.hpp"

namespace {

struct Options {
  std::vector<std::string> stimuli, rois;
  std::string output;
  int workers = 2;
  bool no_geometry = false;
};

// "x,y,w,h" (pixels) -> a region; the flag is named in the message.
vl::features::MouthRoi parse_roi(const std::string& text) {
  int v[4];
  std::size_t at = 0;
  for (int k = 0; k < 4; ++k) {
    const std::size_t end = k < 3 ? text.find(',', at) : text.size();
    if (end == std::string::npos) throw vl::InputError("--mouth-roi", "'" + text + "': expected x,y,width,height in pixels");
    const auto r = std::from_chars(text.data() + at, text.data() + end, v[k]);
    if (r.ec != std::errc() || r.ptr != text.data() + end)
      throw vl::InputError("--mouth-roi", "'" + text + "': expected x,y,width,height in pixels (whole numbers)");
    at = end + 1;
  }
  return {v[0], v[1], v[2], v[3]};
}

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("--stimuli", o->stimuli, "Stimulus set folder(s), comma-separated or repeated")->required()->delimiter(',');
  cmd.add_option("--mouth-roi", o->rois,
                 "Video talkers: the mouth region in pixels, [NAME=]x,y,width,height (once per talker; without NAME: "
                 "every video talker). Synthetic talkers' regions come from the head's landmarks");
  cmd.add_option("--workers", o->workers, "Decoding threads")->capture_default_str();
  cmd.add_flag("--no-geometry", o->no_geometry, "Synthetic talkers: skip the lip geometry (the ID render)");
  cmd.add_option("-o,--output", o->output, "Features folder to write (features.csv, features.json, mouth_roi_*.png)")
      ->required();
  cmd.footer(
      "Examples:\n"
      "  visemelab observe --stimuli stim/baseline,stim/revised -o features\n"
      "  visemelab observe --stimuli stim/natural --mouth-roi natural=250,300,140,110 -o features-natural\n"
      "Then: visemelab simulate --plan PLAN --all --observer visible:features,features-natural -o trials.csv");
  return [o] {
    vl::features::ObserveOptions opt;
    opt.workers = o->workers;
    opt.geometry = !o->no_geometry;
    for (const auto& r : o->rois) {
      const auto eq = r.find('=');
      if (eq == std::string::npos) {
        opt.default_video_roi = parse_roi(r);
      } else {
        if (eq == 0) throw vl::InputError("--mouth-roi", "'" + r + "': empty talker name before '='");
        opt.video_rois[r.substr(0, eq)] = parse_roi(r.substr(eq + 1));
      }
    }
    const vl::cli::FieldFlags flags = {{"workers", "--workers"}, {"video_rois", "--mouth-roi"}, {"set_dirs", "--stimuli"}};
    vl::cli::validated(opt, flags);
    std::vector<std::filesystem::path> dirs(o->stimuli.begin(), o->stimuli.end());
    const auto obs = vl::cli::with_flags(flags, [&] { return vl::features::observe_sets(dirs, opt); });
    vl::features::write_observation(obs, o->output);
    std::cerr << "observe: " << obs.features.clips.size() << " clips of " << obs.features.talkers.size() << " talker(s), "
              << obs.frames << " frames in " << vl::format_duration(obs.wall_s) << " -> " << o->output << "\n";
    return 0;
  };
}

const vl::cli::Registration reg{"observe", "What a speechreader can see in every clip: stimulus sets -> features", setup};

}  // namespace
