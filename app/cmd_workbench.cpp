// visemelab-requires: vl_workbench vl_workbench_window vl_training vl_head vl_epg_synthetic
// `visemelab workbench`: the articulation workbench (seed section 9, Figure 5), a window of
// sliders over a parameter set with the head live in the views inside the mouth, natural tongue
// data shown over it and fitted from the panel. Thin glue over vl_workbench.
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "layout_option.hpp"
#include "option_flags.hpp"
#include "parameter_set_option.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/workbench/natural_data.hpp"
#include "visemelab/workbench/workbench_window.hpp"

namespace {

struct Options {
  std::string params_path, output, phoneme, word = "tea", window = "1480x940", size = "480x320", audio_device, events;
  std::string contours, surfaces, epg, segments, landmarks, layout = vl::epg::kDefaultLayout;
  bool no_audio = false;
};

/// The natural data named on the command line, read before the window opens (InputError naming
/// the file and line), or null.
std::shared_ptr<const vl::workbench::NaturalData> natural_data(const Options& o) {
  std::optional<std::filesystem::path> landmarks;
  if (!o.landmarks.empty()) landmarks = o.landmarks;
  if (!o.contours.empty() || !o.surfaces.empty()) {
    const vl::head::Head head(vl::cli::load_parameter_set_option(o.params_path));
    return std::make_shared<const vl::workbench::NaturalData>(o.contours.empty() ? vl::workbench::NaturalData::surfaces(o.surfaces, head, landmarks)
                                                                                 : vl::workbench::NaturalData::contours(o.contours, head, landmarks));
  }
  if (!o.epg.empty()) {
    if (o.segments.empty()) throw vl::InputError("--segments", "--epg needs --segments S (CSV or TextGrid) saying which frames are which phoneme");
    return std::make_shared<const vl::workbench::NaturalData>(
        vl::workbench::NaturalData::epg(o.epg, o.segments, vl::cli::load_layout_option(o.layout)));
  }
  return nullptr;
}

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  vl::cli::add_parameter_set_option(cmd, o->params_path, "Parameter set to edit");
  cmd.add_option("-o,--output", o->output,
                 "Where Save writes (default: the file edited; for a bundled set, <name>-edited.json in the current folder)");
  cmd.add_option("--phoneme", o->phoneme, "ARPAbet phoneme edited first (default: t)");
  cmd.add_option("--word", o->word, "Lexicon word played with Space")->capture_default_str();
  auto* c = cmd.add_option("--contours", o->contours, "Traced mid-sagittal contours CSV to show and fit (as fit-tongue --contours)");
  auto* s = cmd.add_option("--surfaces", o->surfaces, "Folder of 3-D tongue point clouds to show and fit (as fit-tongue --surfaces)");
  auto* e = cmd.add_option("--epg", o->epg, "A natural talker's EPG CSV to show and fit, with --segments (as fit-tongue --epg)");
  c->excludes(s);
  c->excludes(e);
  s->excludes(e);
  cmd.add_option("--segments", o->segments, "Segments CSV or TextGrid of the --epg recording");
  cmd.add_option("--landmarks", o->landmarks, "Landmarks CSV bringing --contours or --surfaces into the head's frame");
  cmd.add_option("--layout", o->layout, "EPG electrode layout: reading62 (default) or palatometer96")->capture_default_str();
  cmd.add_option("--audio-device", o->audio_device, "PortAudio output device (default: the system's)");
  cmd.add_flag("--no-audio", o->no_audio, "No sound");
  cmd.add_option("--window", o->window, "The window's size WIDTHxHEIGHT")->capture_default_str();
  cmd.add_option("--size", o->size, "Each of the four views' size WIDTHxHEIGHT")->capture_default_str();
  cmd.add_option("--events", o->events, "- writes what the window does as JSON lines on stdout (for tests)");
  cmd.footer(
      "Sliders edit the chosen phoneme's targets (grouped jaw, lips, tongue, velum); the panel below the views its\n"
      "dominance (alpha, the rates, c, the peak's offset). Save writes the loaded file with only the edited fields changed.\n"
      "Keys: Ctrl+S save, Ctrl+Z undo, Ctrl+Y redo, Space play the word, F fit the phoneme to the data, O the data shown or not,\nEscape quit"
       " (twice with unsaved edits).\n\n"
      "Examples:\n"
      "  visemelab workbench -o mine.json\n"
      "  visemelab workbench --params mine.json --phoneme k --contours mri/contours.csv\n"
      "  visemelab workbench --epg talker.epg.csv --segments talker.TextGrid --phoneme t -o fitted.json");
  return [o] {
    vl::workbench::WorkbenchOptions w;
    const auto window = vl::cli::parse_frame_size(o->window, "--window");
    w.width_px = window.width_px;
    w.height_px = window.height_px;
    const auto size = vl::cli::parse_frame_size(o->size, "--size");
    w.view_width_px = size.width_px;
    w.view_height_px = size.height_px;
    if (!o->phoneme.empty()) {
      w.phoneme = vl::phoneme_from_arpabet(o->phoneme);
      if (!w.phoneme) throw vl::OptionError("--phoneme", "'" + o->phoneme + "' is not an ARPAbet phoneme (e.g. t, k, s)");
    }
    w.word = o->word;
    w.output = o->output;
    w.epg_layout = o->layout;
    w.audio = !o->no_audio;
    w.audio_device = o->audio_device;
    if (!o->events.empty() && o->events != "-") throw vl::OptionError("--events", "the workbench writes its events to stdout: give -");
    w.events = o->events == "-";
    vl::cli::validated(w, {{"width_px", "--window"}, {"height_px", "--window"}, {"view_width_px", "--size"},
                           {"view_height_px", "--size"}, {"word", "--word"}});
    w.data = natural_data(*o);
    if (w.data && !o->phoneme.empty() && !w.data->observation(*w.phoneme) && !w.data->epg_target(*w.phoneme))
      std::cerr << "workbench: note: the data have no /" << o->phoneme << "/\n";
    return vl::workbench::run_workbench_window(vl::cli::parameter_set_path(o->params_path), w);
  };
}

const vl::cli::Registration reg{"workbench", "The articulation workbench: sliders over a parameter set, the head live, natural data fitted", setup};

}  // namespace
