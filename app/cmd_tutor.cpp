// visemelab-requires: vl_tutor vl_tutor_window vl_render vl_wordlists vl_reshape
// `visemelab tutor`: the speech tutor (seed section 9). Without --pictures or --export, its window
// (vl::tutor::run_tutor_window); --pictures writes every view inside the mouth of chosen phonemes
// at their targets (vl::tutor::write_pictures); --export writes a lesson clip per word
// (vl::tutor::export_lessons). Thin glue over vl_tutor.
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "head_option.hpp"
#include "option_flags.hpp"
#include "parameter_set_option.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/tutor/lesson.hpp"
#include "visemelab/tutor/pictures.hpp"
#include "visemelab/tutor/tutor_window.hpp"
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
  // The window.
  std::string word, phoneme, viseme, views, window = "1440x820", audio_device, events, head;
  std::vector<std::string> compare;
  bool no_lips = false, play = false, pause_at_peaks = false, no_audio = false;
};

/// The window (no --pictures, no --export).
int open_window(const Options& o, const vl::ParameterSet& set, const vl::tutor::SceneOptions& so) {
  vl::tutor::TutorWindowOptions w;
  const auto size = vl::cli::parse_frame_size(o.window, "--window");
  w.width_px = size.width_px;
  w.height_px = size.height_px;
  w.view_width_px = so.view_width_px;
  w.view_height_px = so.view_height_px;
  w.word = o.word;
  if (!o.phoneme.empty()) {
    w.phoneme = vl::phoneme_from_arpabet(o.phoneme);
    if (!w.phoneme) throw vl::OptionError("--phoneme", "'" + o.phoneme + "' is not an ARPAbet phoneme");
  }
  w.viseme = o.viseme;
  w.compare = o.compare;
  for (const std::string& name : vl::cli::split_list(o.views)) {
    vl::tutor::ViewChoice v;
    v.view = vl::cli::with_flags({{"view", "--views"}}, [&] { return vl::render::inside_view_from_name(name); });
    v.lips = !o.no_lips;
    w.views.push_back(v);
  }
  w.speed = o.speed;
  w.play = o.play;
  w.pause_at_peaks = o.pause_at_peaks;
  w.audio = !o.no_audio;
  w.audio_device = o.audio_device;
  if (!o.events.empty() && o.events != "-") throw vl::OptionError("--events", "the tutor writes its events to stdout: give -");
  w.events = o.events == "-";
  w.head_shape = so.head_shape;
  vl::cli::validated(w, {{"width_px", "--window"}, {"height_px", "--window"}, {"view_width_px", "--size"},
                         {"view_height_px", "--size"}, {"speed", "--speed"}, {"word", "--word"}, {"play", "--play"},
                         {"compare", "--compare"}, {"viseme", "--viseme"}});
  return vl::cli::with_flags({{"compare", "--compare"}, {"viseme", "--viseme"}},
                             [&] { return vl::tutor::run_tutor_window(set, w); });
}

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
  cmd.add_option("--speed", o->speed,
                 "Playback speed 1, 0.5, 0.25 or 0.125 (the window's first; --export's clips); slowed, the speech is "
                 "time-stretched to match, its pitch kept")
      ->capture_default_str();
  cmd.add_option("--fps", o->fps, "--export: frames per second of the clips")->capture_default_str();
  cmd.add_option("--word", o->word, "The window: show this lexicon word (play it with Space or --play)");
  cmd.add_option("--phoneme", o->phonemes,
                 "ARPAbet phoneme: --pictures: one to picture (repeatable); the window: show it at its targets");
  cmd.add_option("--viseme", o->viseme, "The window: show this internal viseme (data/tutor/internal_visemes.json)");
  cmd.add_option("--compare", o->compare, "The window: two internal visemes side by side (give it twice)");
  cmd.add_option("--views", o->views, "The window: the views to show, e.g. top,side-cut (front, side, side-cut, top)");
  cmd.add_flag("--no-lips", o->no_lips, "The window, with --views: leave the lips out");
  cmd.add_flag("--play", o->play, "The window: start playing --word at once");
  cmd.add_flag("--pause-at-peaks", o->pause_at_peaks, "The window: stop at each segment's peak while playing");
  cmd.add_option("--audio-device", o->audio_device, "The window: PortAudio output device (default: the system's)");
  cmd.add_flag("--no-audio", o->no_audio, "The window: no sound");
  vl::cli::add_head_option(cmd, o->head);
  cmd.add_option("--window", o->window, "The window's size WIDTHxHEIGHT")->capture_default_str();
  cmd.add_option("--events", o->events, "The window: - writes what it shows as JSON lines on stdout (for tests)");
  cmd.add_option("--size", o->size, "Each view's size WIDTHxHEIGHT")->capture_default_str();
  cmd.footer(
      "Views (skin and eyes removed; tongue-palate contact in yellow): front and side (teeth, gums and palate\n"
      "half transparent), side-cut (the mid-sagittal section), top (down through the palate, with the EPG\n"
      "electrodes, filled where touched). The lips are drawn for the rounded sounds (data/tutor/internal_visemes.json).\n\n"
      "Examples:\n"
      "  visemelab tutor --word sash                       # the window\n"
      "  visemelab tutor --compare 'alveolar fricative' --compare 'postalveolar fricative'\n"
      "  visemelab tutor --pictures out/tutor\n"
      "  visemelab tutor --export out/lessons --words wordlists/practice_words.txt --speed 0.25\n"
      "  visemelab tutor --pictures out/s --phoneme s --phoneme sh --size 640x480");
  return [o] {
    const vl::tutor::InternalVisemes visemes = vl::tutor::InternalVisemes::load(vl::tutor::InternalVisemes::bundled_path());
    const bool window = o->pictures.empty() && o->export_dir.empty();
    if (window && o->phonemes.size() > 1) throw vl::OptionError("--phoneme", "the window shows one phoneme at a time");
    if (window && !o->phonemes.empty()) o->phoneme = o->phonemes.front();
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
    so.head_shape = vl::cli::load_head_option(o->head);
    const vl::ParameterSet set = vl::cli::load_parameter_set_option(o->params_path);
    if (window) return open_window(*o, set, so);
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
