// visemelab-requires: vl_tutor vl_render
// `visemelab tutor`: the speech tutor (seed section 9). --pictures writes every view inside the
// mouth of chosen phonemes at their targets (vl::tutor::write_pictures). Thin glue over vl_tutor.
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "parameter_set_option.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/tutor/pictures.hpp"

namespace {

struct Options {
  std::string params_path;
  std::string pictures;
  std::vector<std::string> phonemes;
  std::string size = "480x360";
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  vl::cli::add_parameter_set_option(cmd, o->params_path);
  cmd.add_option("--pictures", o->pictures,
                 "Write the pictures of --phoneme (default: every internal viseme's representative) into DIR: "
                 "each view inside the mouth at the phoneme's targets, the four in one, and the phases of /ch/")
      ->required();
  cmd.add_option("--phoneme", o->phonemes, "ARPAbet phoneme to picture (repeatable)");
  cmd.add_option("--size", o->size, "Each view's size WIDTHxHEIGHT")->capture_default_str();
  cmd.footer(
      "Views (skin and eyes removed; tongue-palate contact in yellow): front and side (teeth, gums and palate\n"
      "half transparent), side-cut (the mid-sagittal section), top (down through the palate, with the EPG\n"
      "electrodes, filled where touched). The lips are drawn for the rounded sounds (data/tutor/internal_visemes.json).\n\n"
      "Examples:\n"
      "  visemelab tutor --pictures out/tutor\n"
      "  visemelab tutor --pictures out/s --phoneme s --phoneme sh --size 640x480");
  return [o] {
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
    vl::render::OffscreenContext gl;
    vl::tutor::Scene scene(set, so);
    const auto files = vl::tutor::write_pictures(scene, visemes, phonemes, o->pictures);
    std::cerr << "tutor: " << files.size() << " pictures of " << phonemes.size() << " phoneme(s) -> " << o->pictures << "\n";
    return 0;
  };
}

const vl::cli::Registration reg{"tutor", "The speech tutor: the views inside the mouth, for a therapist and a child", setup};

}  // namespace
