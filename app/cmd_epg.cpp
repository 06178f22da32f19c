// visemelab-requires: vl_epg_synthetic vl_synthesis vl_speech
// `visemelab epg`: a word (espeak-ng) or a segments file -> coarticulated tracks -> the head's
// tongue against its palate, frame by frame -> synthetic EPG CSV (docs/formats.md §10), and
// optionally a palatogram PNG at each segment's midpoint. Glue over vl_synthesis and
// vl_epg_synthetic.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "layout_option.hpp"
#include "option_flags.hpp"
#include "parameter_set_option.hpp"
#include "utterance_options.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/epg/epg_csv.hpp"
#include "visemelab/epg/palatogram.hpp"
#include "visemelab/epg/synthetic_epg.hpp"
#include "visemelab/synthesis/coarticulation.hpp"

namespace {

struct Options {
  vl::cli::UtteranceOptions utterance;
  std::string params_path, layout = vl::epg::kDefaultLayout, output, palatograms;
  double fps = 100.0;
  vl::epg::SyntheticEpgOptions epg;
};

const vl::cli::FieldFlags kFlags = {{"fps", "--fps"}, {"contact_distance_mm", "--contact-distance"}};

// One palatogram per segment, at its midpoint: "<k>_<phoneme>_<time_s>.png", k from 1.
struct Palatogram {
  std::string file_name;
  std::size_t frame;
};
std::vector<Palatogram> palatograms_at_midpoints(const vl::Segments& segments, const vl::epg::EpgRecording& rec) {
  std::vector<Palatogram> out;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const double mid_s = segments[k].centre_s();
    const auto frame = rec.frame_at(mid_s);
    if (!frame) continue;  // a segment before the first frame (cannot happen: frames start at 0)
    const std::string index = (k + 1 < 10 ? "0" : "") + std::to_string(k + 1);
    out.push_back({index + "_" + std::string(vl::arpabet(segments[k].phoneme)) + "_" +
                       vl::format_number(rec.frames[*frame].time_s) + ".png",
                   *frame});
  }
  return out;
}

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  o->utterance.add_to(cmd, "A word; segments from espeak-ng durations with 0.15 s of sil before and after",
                      "Segments file (.csv phoneme,start_s,end_s or Praat .TextGrid)");
  vl::cli::add_parameter_set_option(cmd, o->params_path);
  cmd.add_option("--layout", o->layout, "Electrode layout: a bundled name (reading62, palatometer96) or a layout JSON file")
      ->capture_default_str();
  cmd.add_option("--fps", o->fps, "Frames per second of the EPG")->capture_default_str();
  cmd.add_option("--contact-distance", o->epg.contact_distance_mm,
                 "An electrode is in contact when the tongue is within this distance (mm)")
      ->capture_default_str();
  cmd.add_option("-o,--output", o->output, "EPG CSV to write: time_s, then one 0/1 column r<row>c<column> per electrode")
      ->required();
  cmd.add_option("--palatograms", o->palatograms, "Folder for a palatogram PNG at each segment's midpoint (created)");
  cmd.footer(
      "Examples:\n"
      "  visemelab epg --text tee -o tee.epg.csv --palatograms tee_pal\n"
      "  visemelab epg --segments stew.TextGrid --layout palatometer96 --fps 200 -o stew.epg.csv\n"
      "  visemelab epg-indices tee.epg.csv -o tee.indices.csv");
  return [o] {
    // Everything is read and checked, then computed; only then is anything written.
    const vl::epg::ElectrodeLayout layout = vl::cli::load_layout_option(o->layout);
    const vl::ParameterSet set = vl::cli::load_parameter_set_option(o->params_path);
    const vl::cli::Utterance utterance = o->utterance.load("epg");
    const auto model = vl::make_coarticulation_model("cohen-massaro");
    const vl::Tracks tracks = vl::cli::with_flags(
        kFlags, [&] { return model->evaluate(set, utterance.segments, vl::frame_times(utterance.segments.back().end_s, o->fps)); });
    const vl::epg::SyntheticEpg epg = vl::cli::with_flags(kFlags, [&] { return vl::epg::SyntheticEpg(set, layout, o->epg); });
    const vl::epg::EpgRecording rec = epg.record(tracks);
    const std::vector<Palatogram> pictures =
        o->palatograms.empty() ? std::vector<Palatogram>{} : palatograms_at_midpoints(utterance.segments, rec);

    vl::epg::write_epg_csv(o->output, rec);
    if (!o->palatograms.empty()) {
      const std::filesystem::path dir(o->palatograms);
      std::filesystem::create_directories(dir);
      for (const Palatogram& p : pictures) vl::epg::write_palatogram_png(dir / p.file_name, rec.electrodes, rec.frames[p.frame].contact);
    }
    std::size_t touched_frames = 0;
    for (const auto& f : rec.frames) touched_frames += std::find(f.contact.begin(), f.contact.end(), true) != f.contact.end();
    std::cerr << "wrote " << o->output << " (" << rec.frames.size() << " frames, " << rec.electrodes.size() << " electrodes of "
              << layout.name << ", contact in " << touched_frames << " frames, set " << set.name() << ")"
              << (pictures.empty() ? std::string{} : "; " + std::to_string(pictures.size()) + " palatograms in " + o->palatograms)
              << "\n";
    return 0;
  };
}

const vl::cli::Registration reg{"epg", "Synthetic electropalatography (EPG CSV, palatograms) of a word or a segments file", setup};

}  // namespace
