// visemelab-requires: vl_render vl_head vl_speech vl_synthesis vl_epg_synthetic vl_reshape
// `visemelab render`: one word (or a segments file) rendered as PNG frames, speech WAV, H.264+AAC
// MP4 and clip.json (docs/formats.md §5). Thin glue over vl::render::ClipRenderer.
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "head_option.hpp"
#include "option_flags.hpp"
#include "parameter_set_option.hpp"
#include "utterance_options.hpp"
#include "visemelab/epg/synthetic_epg.hpp"
#include "visemelab/render/clip_renderer.hpp"
#include "visemelab/synthesis/coarticulation.hpp"

namespace {

struct Options {
  vl::cli::UtteranceOptions utterance;
  std::string params_path;
  std::string model = "cohen-massaro";
  double fps = 30.0;
  std::string size = "640x480";
  std::string view = "front";
  bool no_lips = false;
  std::string epg_layout = vl::epg::kDefaultLayout;
  std::vector<std::string> stills;
  double midline_blend_mm = vl::head::HeadOptions{}.midline_blend_mm;
  std::string head;
  bool no_frames = false;
  std::string output;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  o->utterance.add_to(cmd, "A word: espeak-ng speech (its timing gives the segments, its audio the sound track)",
                      "Segments file (.csv phoneme,start_s,end_s or .TextGrid) from 0 s; the sound track is silence");
  vl::cli::add_parameter_set_option(cmd, o->params_path);
  cmd.add_option("--model", o->model, "Coarticulation model")
      ->capture_default_str()
      ->check(CLI::IsMember(vl::coarticulation_model_names()));
  cmd.add_option("--fps", o->fps, "Frames per second")->capture_default_str()->check(CLI::Range(1.0, 120.0));
  cmd.add_option("--size", o->size, "Frame size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  cmd.add_option("--view", o->view,
                 "Camera: front, three-quarter, side or cutaway (mid-sagittal section of the mouth and pharynx, cut "
                 "faces filled in section colours); or a view inside the mouth, skin and eyes removed, tongue-palate "
                 "contact in yellow: inside-front and inside-side (teeth, gums and palate half transparent), side-cut "
                 "(the mid-sagittal section), top (down through the palate, with the EPG electrodes)")
      ->capture_default_str();
  cmd.add_flag("--no-lips", o->no_lips, "Views inside the mouth: leave the lips out");
  cmd.add_option("--epg-layout", o->epg_layout, "The top view: the EPG layout whose electrodes it shows")->capture_default_str();
  cmd.add_option("--still", o->stills,
                 "Also write DIR/still-PH.png at the peak of phoneme PH's first segment (or 'neutral'); repeatable");
  cmd.add_option("--midline-blend", o->midline_blend_mm,
                 "For a set that gives lip parameters per side (<name>_left, <name>_right): blend the two sides' "
                 "movements within this many mm of the midline (0: none; the face tears there)")
      ->capture_default_str();
  vl::cli::add_head_option(cmd, o->head);
  cmd.add_flag("--no-frames", o->no_frames, "Skip DIR/frames/*.png (the MP4 is still written)");
  cmd.add_option("-o,--output", o->output, "Clip folder (created; its clip files are replaced)")->required();
  cmd.footer(
      "Writes DIR/frames/NNNNN.png, DIR/speech.wav, DIR/clip.mp4 (H.264 + AAC), DIR/tracks.csv and\n"
      "DIR/clip.json (docs/formats.md). With --segments the sound track is silence as long as\n"
      "the segments (audio_source \"silence\" in clip.json). Runs without a display (EGL surfaceless).\n\n"
      "Examples:\n"
      "  visemelab render --text bin -o out/bin\n"
      "  visemelab render --text father --still aa --view three-quarter --size 1280x960 -o out/father\n"
      "  visemelab render --segments stew.csv --params revised.json --fps 60 -o out/stew\n"
      "  visemelab render --text bin --head ann.json -o out/ann-bin     # a talker from `visemelab reshape`");
  return [o] {
    const vl::cli::Utterance utterance = o->utterance.load("render");
    vl::render::ClipSettings settings;
    const auto size = vl::cli::parse_frame_size(o->size);
    settings.width_px = size.width_px;
    settings.height_px = size.height_px;
    settings.fps = o->fps;
    settings.view = vl::cli::with_flags({{"view", "--view"}}, [&] { return vl::render::view_from_name(o->view); });
    settings.lips = !o->no_lips;
    settings.model = o->model;
    settings.write_frames = !o->no_frames;
    settings.head.midline_blend_mm = o->midline_blend_mm;
    settings.head.shape = vl::cli::load_head_option(o->head);
    vl::cli::with_flags({{"midline_blend_mm", "--midline-blend"}}, [&] { settings.head.validate(); });
    const vl::ParameterSet set = vl::cli::load_parameter_set_option(o->params_path);
    if (settings.view == vl::render::View::Top)
      settings.electrodes_mm = vl::epg::electrode_positions_mm(
          vl::head::Head(set, settings.head), vl::epg::ElectrodeLayout::load(vl::epg::ElectrodeLayout::bundled_path(o->epg_layout)));

    vl::render::ClipRequest request;
    request.word = utterance.word;
    request.segments = utterance.segments;
    request.speech = utterance.speech ? *utterance.speech : vl::render::silent_speech(request.word, request.segments);
    request.audio_source = utterance.speech ? "espeak-ng" : "silence";
    // Check the stills' phonemes before spending time on the clip.
    const auto stills = vl::cli::with_flags({{"stills", "--still"}}, [&] {
      return vl::render::resolve_stills(set, request.segments, o->stills, request.word);
    });

    vl::render::ClipRenderer renderer(set, settings);
    const vl::render::ClipResult r = renderer.render(request, o->output);
    for (const auto& still : stills) {
      const auto path = vl::render::write_still(renderer, request.segments, still, o->output);
      std::cerr << "render: " << path.string()
                << (still.time_s ? " (t = " + std::to_string(*still.time_s) + " s)" : std::string(" (neutral)")) << "\n";
    }
    std::cerr << "render: " << r.frames << " frames, " << r.duration_s << " s of speech, " << r.render_wall_s
              << " s wall (" << r.frames / std::max(r.render_wall_s, 1e-9) << " frames/s), " << renderer.renderer_description()
              << "\n";
    std::cout << (std::filesystem::path(o->output) / "clip.json").string() << "\n";
    return 0;
  };
}

const vl::cli::Registration reg{"render", "Render a word as PNG frames, speech WAV and an H.264+AAC MP4 clip", setup};

}  // namespace
