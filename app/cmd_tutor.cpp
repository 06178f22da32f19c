// visemelab-requires: vl_tutor vl_render vl_wordlists
// `visemelab tutor`: the speech tutor (seed section 9). --pictures writes every view inside the
// mouth of chosen phonemes at their targets (vl::tutor::write_pictures); --export writes a lesson
// clip per word (vl::tutor::write_lesson_clip). Thin glue over vl_tutor.
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "parameter_set_option.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/tutor/lesson.hpp"
#include "visemelab/tutor/pictures.hpp"
#include "visemelab/wordlists/word_list.hpp"

namespace {

struct Options {
  std::string params_path;
  std::string pictures;
  std::vector<std::string> phonemes;
  std::string size = "480x360";
  std::string export_dir;
  std::vector<std::filesystem::path> word_files;
  double speed = 1.0;
  double fps = 30.0;
};

/// --export: a lesson clip per word, and lessons.csv listing them (written last; vl::tutor::export_lessons).
int export_lessons(const Options& o, const vl::tutor::InternalVisemes& visemes, const vl::ParameterSet& set,
                   const vl::tutor::SceneOptions& so) {
  if (o.word_files.empty()) throw vl::OptionError("--words", "--export needs the word list(s) to make lessons of");
  const std::vector<std::string> words = vl::load_word_lists(o.word_files);
  vl::tutor::LessonOptions lo;
  lo.speed = o.speed;
  lo.fps = o.fps;
  vl::cli::validated(lo, {{"speed", "--speed"}, {"fps", "--fps"}});
  // Every word checked (espeak-ng, the lexicon) before the first clip is written.
  std::vector<vl::tutor::Lesson> lessons;
  for (const std::string& w : words) lessons.push_back(vl::tutor::Lesson::of_word(w, set, visemes, lo));
  vl::render::OffscreenContext gl;
  vl::tutor::Scene scene(set, so);
  for (const auto& clip : vl::tutor::export_lessons(scene, lessons, o.export_dir)) std::cerr << "tutor: " << clip.string() << "\n";
  std::cerr << "tutor: " << lessons.size() << " lesson clip(s), listed in " << (std::filesystem::path(o.export_dir) / "lessons.csv").string() << "\n";
  return 0;
}

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  vl::cli::add_parameter_set_option(cmd, o->params_path);
  auto* pictures = cmd.add_option("--pictures", o->pictures,
                 "Write the pictures of --phoneme (default: every internal viseme's representative) into DIR: "
                 "each view inside the mouth at the phoneme's targets, the four in one, and the phases of /ch/");
  auto* lessons = cmd.add_option("--export", o->export_dir,
                                 "Write a lesson clip per word of --words into DIR (MP4, H.264 + AAC): the views that "
                                 "show the word's sounds side by side, each segment's instruction as a caption");
  pictures->excludes(lessons);
  cmd.add_option("--words", o->word_files, "--export: word list file(s), lexicon words, one per line");
  cmd.add_option("--speed", o->speed, "--export: playback speed 1, 0.5, 0.25 or 0.125 (slowed clips are silent)")
      ->capture_default_str();
  cmd.add_option("--fps", o->fps, "--export: frames per second of the clips")->capture_default_str();
  cmd.add_option("--phoneme", o->phonemes, "ARPAbet phoneme to picture (repeatable)");
  cmd.add_option("--size", o->size, "Each view's size WIDTHxHEIGHT")->capture_default_str();
  cmd.footer(
      "Views (skin and eyes removed; tongue-palate contact in yellow): front and side (teeth, gums and palate\n"
      "half transparent), side-cut (the mid-sagittal section), top (down through the palate, with the EPG\n"
      "electrodes, filled where touched). The lips are drawn for the rounded sounds (data/tutor/internal_visemes.json).\n\n"
      "Examples:\n"
      "  visemelab tutor --pictures out/tutor\n"
      "  visemelab tutor --export out/lessons --words wordlists/practice_words.txt --speed 0.25\n"
      "  visemelab tutor --pictures out/s --phoneme s --phoneme sh --size 640x480");
  return [o] {
    if (o->pictures.empty() && o->export_dir.empty())
      throw vl::OptionError("--pictures", "say what to make: --pictures DIR or --export DIR --words F");
    const vl::tutor::InternalVisemes visemes = vl::tutor::InternalVisemes::load(vl::tutor::InternalVisemes::bundled_path());
    std::vector<vl::Phoneme> phonemes;
    for (const std::string& name : o->phonemes) {
      const auto p = vl::phoneme_from_arpabet(name);
      if (!p) throw vl::OptionError("--phoneme", "'" + name + "' is not an ARPAbet phoneme (e.g. s, sh, t, l)");
      phonemes.push_back(*p);
    }
    if (phonemes.empty())
      for (const vl::tutor::InternalViseme& v : visemes.visemes()) phonemes.push_back(v.representative);
    const auto size = vl::cli::parse_frame_size(o->size);
    vl::tutor::SceneOptions so;
    so.view_width_px = size.width_px;
    so.view_height_px = size.height_px;
    vl::cli::validated(so, {{"view_width_px", "--size"}, {"view_height_px", "--size"}});
    const vl::ParameterSet set = vl::cli::load_parameter_set_option(o->params_path);
    if (!o->export_dir.empty()) return export_lessons(*o, visemes, set, so);
    vl::render::OffscreenContext gl;
    vl::tutor::Scene scene(set, so);
    const auto files = vl::tutor::write_pictures(scene, visemes, phonemes, o->pictures);
    std::cerr << "tutor: " << files.size() << " pictures of " << phonemes.size() << " phoneme(s) -> " << o->pictures << "\n";
    return 0;
  };
}

const vl::cli::Registration reg{"tutor", "The speech tutor: the views inside the mouth, for a therapist and a child", setup};

}  // namespace
