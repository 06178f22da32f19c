// visemelab-requires: vl_stimuli_generator vl_wordlists vl_reshape
// `visemelab stimuli`: word list x talker -> a verified stimulus set (clips + manifest.csv).
// Glue over vl_stimuli_generator (synthetic_set.hpp, video_set.hpp).
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "head_option.hpp"
#include "option_flags.hpp"
#include "talker_option.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/progress.hpp"
#include "visemelab/stimuli/natural_timing.hpp"
#include "visemelab/stimuli/synthetic_set.hpp"
#include "visemelab/stimuli/video_set.hpp"
#include "visemelab/wordlists/word_list.hpp"

namespace {

struct Options {
  std::vector<std::filesystem::path> word_files;
  std::string talker;
  double fps = 30.0;
  std::string size = "640x480";
  std::string view = "front";
  bool no_lips = false;
  std::string epg_layout = vl::SyntheticSetOptions{}.epg_layout;
  int workers = 2;
  bool frames = false;
  bool allow_missing = false;
  bool copy = false;
  std::string timing_from;
  bool audio_from = false;
  double timing_min_confidence = 0.4;
  std::string head;
  std::string output;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("--words", o->word_files, "Word list file(s), one word per line (repeat to combine lists)")->required();
  cmd.add_option("--talker", o->talker, "NAME=synthetic:PARAMS.json or NAME=video:FOLDER")->required();
  cmd.add_option("--fps", o->fps, "Synthetic: frames per second")->capture_default_str();
  cmd.add_option("--size", o->size, "Synthetic: frame size WxH")->capture_default_str();
  cmd.add_option("--view", o->view,
                 "Synthetic: camera view (front, three-quarter, side, cutaway; inside the mouth, as the speech tutor "
                 "shows it: inside-front, inside-side, side-cut, top)")
      ->capture_default_str();
  cmd.add_flag("--no-lips", o->no_lips, "Synthetic, views inside the mouth: leave the lips out");
  cmd.add_option("--epg-layout", o->epg_layout, "Synthetic, top view: the EPG layout whose electrodes it shows")
      ->capture_default_str();
  cmd.add_option("--workers", o->workers, "Synthetic: render threads, one GL context each")->capture_default_str();
  cmd.add_flag("--frames", o->frames, "Synthetic: keep every frame as PNG too");
  cmd.add_flag("--allow-missing", o->allow_missing, "Video: build the set without words that have no recording");
  cmd.add_flag("--copy", o->copy, "Video: copy the recordings into the set instead of referencing them");
  cmd.add_option("--timing-from", o->timing_from,
                 "Synthetic: time each clip to the natural set's recording of the word (a set built with "
                 "--talker NAME=video:DIR): its aligned phoneme durations and its length");
  cmd.add_flag("--audio-from", o->audio_from,
               "Synthetic, with --timing-from: the clip's sound is that recording's (else silence)");
  cmd.add_option("--timing-min-confidence", o->timing_min_confidence,
                 "Synthetic, with --timing-from: refuse alignments whose confidence is below this (0-1)")
      ->capture_default_str();
  vl::cli::add_head_option(cmd, o->head);
  cmd.add_option("-o,--output", o->output, "Stimulus-set folder (manifest.csv and one subfolder per word)")->required();
  cmd.footer(
      "Examples:\n"
      "  visemelab stimuli --words wordlists/test_words.txt --talker baseline=synthetic:data/parameter_sets/baseline.json -o stim/baseline\n"
      "  visemelab stimuli --words wordlists/test_words.txt --talker natural=video:/lab/recordings -o stim/natural\n"
      "  visemelab stimuli --words wordlists/test_words.txt --talker timed=synthetic:data/parameter_sets/baseline.json \\\n"
      "      --timing-from stim/natural --audio-from -o stim/timed     # the natural talker's durations and sound\n"
      "Running the same command again renders only clips whose inputs changed; an interrupted run resumes.");
  return [o] {
    const std::vector<std::string> words = vl::load_word_lists(o->word_files);
    const vl::TalkerSpec talker = vl::cli::parse_talker(o->talker);
    if (talker.kind == vl::TalkerKind::Video) {
      if (!o->head.empty()) throw vl::OptionError("--head", "is for a synthetic talker; '" + talker.name + "' is a video talker");
      if (!o->timing_from.empty() || o->audio_from)
        throw vl::OptionError(o->audio_from ? "--audio-from" : "--timing-from",
                              "is for a synthetic talker; '" + talker.name + "' is a video talker");
      vl::VideoSetOptions vo;
      vo.allow_missing = o->allow_missing;
      vo.copy = o->copy;
      auto r = vl::cli::with_flags({{"allow_missing", "--allow-missing"}},
                                   [&] { return vl::build_video_set(words, talker, vo, o->output); });
      std::cerr << "stimuli: " << r.clips << " recordings of " << talker.name << " indexed in " << o->output
                << "/manifest.csv";
      if (!r.missing_words.empty()) std::cerr << "; " << r.missing_words.size() << " word(s) without a recording";
      std::cerr << "\n";
      return 0;
    }
    vl::SyntheticSetOptions so;
    const auto size = vl::cli::parse_frame_size(o->size);
    so.width_px = size.width_px;
    so.height_px = size.height_px;
    so.fps = o->fps;
    so.view = o->view;
    so.lips = !o->no_lips;
    so.epg_layout = o->epg_layout;
    so.workers = o->workers;
    so.write_frames = o->frames;
    so.timing_from = o->timing_from;
    so.audio_from_recording = o->audio_from;
    so.timing_min_confidence = o->timing_min_confidence;
    so.head_shape = vl::cli::load_head_option(o->head);
    const vl::cli::FieldFlags flags = {{"width_px", "--size"},        {"height_px", "--size"},
                                       {"fps", "--fps"},              {"view", "--view"},
                                       {"workers", "--workers"},      {"audio_from_recording", "--audio-from"},
                                       {"timing_from", "--timing-from"},
                                       {"timing_min_confidence", "--timing-min-confidence"}};
    vl::cli::validated(so, flags);
    vl::SyntheticSetReport r;
    try {
      r = vl::cli::with_flags(flags, [&] { return vl::build_synthetic_set(words, talker, so, o->output); });
    } catch (const vl::LowTimingConfidenceError& e) {
      throw vl::InputError(e.where(), e.problem() +
                                          "\n  (listen to those recordings first; --timing-min-confidence C accepts "
                                          "alignments down to confidence C, and clip.json records each one's)");
    }
    std::cerr << "stimuli: " << talker.name << ": " << r.rendered << " rendered (" << r.frames << " frames), "
              << r.reused << " unchanged; wall " << vl::format_duration(r.wall_s) << " for "
              << vl::format_duration(r.clips_duration_s) << " of clips";
    if (!so.timing_from.empty())
      std::cerr << "; timed from " << so.timing_from.string() << " (aligning " << vl::format_duration(r.timing_wall_s) << ")";
    std::cerr << " -> " << o->output << "/manifest.csv\n";
    return 0;
  };
}

const vl::cli::Registration reg{"stimuli", "Build a verified stimulus set: every word of a list for one talker", setup};

}  // namespace
